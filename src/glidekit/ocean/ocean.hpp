// The ocean a run takes place in: equation of state, water column, origin, bottom, current.
// The bottom is either one constant depth or a bathymetry grid (ocean/bathymetry.hpp).
//
// Immutable; built by io::read_ocean from the `ocean:` section. Every query is
// allocation-free and noexcept, so the dynamics may call them per step.
#pragma once

#include <memory>
#include <optional>

#include "glidekit/core/types.hpp"
#include "glidekit/ocean/bathymetry.hpp"
#include "glidekit/ocean/current.hpp"
#include "glidekit/ocean/origin.hpp"
#include "glidekit/ocean/profile.hpp"

namespace glidekit::ocean {

class Ocean {
 public:
  /// `current` nullptr means still water; `bottom_depth_m` nullopt and `bathymetry` nullptr
  /// mean no bottom modelled (giving both is an InputError: one owner of the bottom).
  explicit Ocean(Profile profile, LocalOrigin origin = {},
                 std::optional<double> bottom_depth_m = std::nullopt,
                 std::shared_ptr<const CurrentField> current = nullptr,
                 std::shared_ptr<const Bathymetry> bathymetry = nullptr);

  /// (depth) => (T, S, p, rho) from the profile.
  WaterProperties water_at(double depth_m) const noexcept { return profile_.at(depth_m); }
  /// In-situ density at depth_m, kg/m^3.
  double density(double depth_m) const noexcept { return profile_.at(depth_m).density_kg_m3; }
  /// (position NED, t) => current velocity NED, m/s; zero without a current field.
  Vector3 current_ned(const Vector3& pos_ned_m, double t_s) const noexcept;
  /// False only when the profile's policy is extrapolate: error and depth_m is outside it.
  bool covers_depth(double depth_m) const noexcept { return profile_.covers(depth_m); }

  Eos eos() const noexcept { return profile_.eos(); }
  const Profile& profile() const noexcept { return profile_; }
  const LocalOrigin& origin() const noexcept { return origin_; }
  /// The deepest bottom anywhere: the constant bottom depth, or the bathymetry grid's deepest
  /// point (the water column a run must sample); nullopt without a bottom.
  const std::optional<double>& bottom_depth_m() const noexcept { return bottom_depth_m_; }
  /// The bottom depth under a position (local NED; its depth is ignored): the bathymetry's
  /// bilinear depth there (clamped to the grid's edge outside it), else the constant.
  std::optional<double> bottom_depth_at(const Vector3& pos_ned_m) const noexcept {
    if (bathymetry_) return bathymetry_->at(pos_ned_m).depth_m;
    return bottom_depth_m_;
  }
  /// False when the position is outside a bathymetry grid whose policy is error.
  bool covers_bottom(const Vector3& pos_ned_m) const noexcept {
    return !bathymetry_ || bathymetry_->covers(pos_ned_m);
  }
  const std::shared_ptr<const Bathymetry>& bathymetry() const noexcept { return bathymetry_; }
  const std::shared_ptr<const CurrentField>& current() const noexcept { return current_; }
  /// The UTC time of the run's t = 0 (seconds since 1970), when the current ties the run to
  /// calendar time (a gridded current with a time axis: its start_time, else its first time).
  std::optional<double> start_time_unix_s() const noexcept {
    return current_ ? current_->start_time_unix_s() : std::nullopt;
  }

 private:
  Profile profile_;
  LocalOrigin origin_;
  std::optional<double> bottom_depth_m_;
  std::shared_ptr<const CurrentField> current_;
  std::shared_ptr<const Bathymetry> bathymetry_;
};

}  // namespace glidekit::ocean
