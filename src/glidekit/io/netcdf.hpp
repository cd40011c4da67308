// The one NetCDF reading wrapper: a small RAII handle over NetCDF-C used by the current grid
// reader (io/current_reader.cpp), the Argo profile reader (io/profile_argo.cpp) and the
// glider trajectory flight-record reader (io/flight_record_nc.cpp).
//
// Every failure is an InputError "FILE: what: NetCDF-C's message". check_not_truncated()
// checks classic files (CDF-1, CDF-2, CDF-5) against truncation: cut short, NetCDF-C reads
// them back as zeros without an error, so their size is compared with a lower bound, the
// header (its exact size for CDF-1/2, from the NetCDF Users Guide "File Format
// Specifications") plus every variable's unpadded data. A reader that reads every variable
// (the current grid) calls it; one that reads a few hyperslabs (Argo) need not: NetCDF-C fails
// on the hyperslabs that are missing.
#pragma once

#include <netcdf.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glidekit::io {

class NcFile {
 public:
  /// Opens read-only; throws InputError when the file is not NetCDF.
  explicit NcFile(const std::filesystem::path& path);
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  ~NcFile();

  int id() const { return id_; }
  /// The path, as errors name it.
  const std::string& name() const { return name_; }

  /// Throws InputError when a classic-format file is shorter than its header and data need.
  void check_not_truncated() const;

  /// Throws InputError "FILE: what".
  [[noreturn]] void fail(std::string_view what) const;
  /// Throws InputError "FILE: what: NetCDF-C's message" unless status is NC_NOERR.
  void check(int status, std::string_view what) const;

  // Dimensions.
  std::string dim_name(int dim) const;
  std::size_t dim_len(int dim) const;
  /// Length of the dimension of that name; nullopt when there is none.
  std::optional<std::size_t> find_dim(const std::string& name) const;

  // Variables.
  std::vector<int> variables() const;
  std::string var_name(int var) const;
  std::optional<int> find_var(const std::string& name) const;
  std::vector<int> dims(int var) const;
  nc_type var_type(int var) const;

  // Attributes (var = NC_GLOBAL for the file's).
  /// A text attribute (NC_CHAR or NC_STRING); nullopt when absent or not text.
  std::optional<std::string> text_att(int var, const char* att) const;
  /// A numeric attribute as doubles; empty when absent or text.
  std::vector<double> num_att(int var, const char* att) const;

  // Data: a hyperslab (start, count per dimension of the variable) or the whole variable.
  std::vector<double> get_doubles(int var, const std::vector<std::size_t>& start,
                                  const std::vector<std::size_t>& count) const;
  std::vector<float> get_floats(int var, const std::vector<std::size_t>& start,
                                const std::vector<std::size_t>& count) const;
  std::string get_text(int var, const std::vector<std::size_t>& start,
                       const std::vector<std::size_t>& count) const;

  /// The values of a numeric variable (`count` of them, all of it), CF-unpacked: raw values
  /// equal to _FillValue or any missing_value (or the NetCDF default fill of the type when
  /// there is no _FillValue), outside valid_min/valid_max/valid_range, or not finite are NaN;
  /// the others are raw * scale_factor + add_offset (CF conventions sec. 2.5.1, 8.1).
  std::vector<double> read_cf_values(int var, std::size_t count) const;

 private:
  std::string name_;
  int id_ = -1;
};

}  // namespace glidekit::io
