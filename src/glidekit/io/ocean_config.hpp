// The `ocean:` section of a run => ocean::Ocean (docs/ocean-profiles.md has the key table).
//
//   ocean:
//     eos: teos10                 # teos10 | eos80
//     latitude_deg: 37.5533       # origin of the local frame; default: the profile file's
//     longitude_deg: 130.9317     #   position (Argo, Sea-Bird NMEA), else required
//     bottom_depth_m: 1500        # optional, constant; or
//     bathymetry: {file: gebco.nc, outside: error}   # a GEBCO grid (io/bathymetry_reader.hpp)
//     profile:                    # exactly one of builtin, file, uniform
//       builtin: east-sea-summer  #   data/ocean/NAME.csv
//       file: ctd.cnv             #   relative to the YAML that wrote it
//       format: cnv               #   csv | cnv | argo (default: from the extension)
//       cast: down                #   cnv: down | up | all
//       bin_m: 1                  #   cnv: bin averaging, or bin_dbar
//       min_salinity_psu: 10      #   cnv: scans below are in air
//       profile_index: 0          #   argo: index in N_PROF
//       uniform: {temperature_c: 10, salinity_psu: 35, max_depth_m: 1000}
//       interpolation: linear     #   linear | monotone-cubic
//       extrapolate: hold         #   hold | error
//       use_measured_density: false
//     current: {...}              # optional; io::read_current
#pragma once

#include <optional>

#include "glidekit/core/config.hpp"
#include "glidekit/io/current_reader.hpp"
#include "glidekit/ocean/ocean.hpp"

namespace glidekit::io {

/// Reads the section (throws InputError at the offending key) and the profile file it names.
/// `run_start`: the run's UTC start (mission.start_utc), which a gridded current follows.
ocean::Ocean read_ocean(cfg::Reader& ocean_section,
                        const std::optional<RunStart>& run_start = std::nullopt);

}  // namespace glidekit::io
