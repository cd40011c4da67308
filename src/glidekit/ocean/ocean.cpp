#include "glidekit/ocean/ocean.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "glidekit/core/error.hpp"

namespace glidekit::ocean {

Ocean::Ocean(Profile profile, LocalOrigin origin, std::optional<double> bottom_depth_m,
             std::shared_ptr<const CurrentField> current,
             std::shared_ptr<const Bathymetry> bathymetry)
    : profile_(std::move(profile)),
      origin_(origin),
      bottom_depth_m_(bottom_depth_m),
      current_(std::move(current)),
      bathymetry_(std::move(bathymetry)) {
  if (bottom_depth_m_ && !(std::isfinite(*bottom_depth_m_) && *bottom_depth_m_ > 0.0))
    throw InputError(
        fmt::format("ocean: bottom_depth_m must be a positive number, got {}", *bottom_depth_m_));
  if (bathymetry_) {
    if (bottom_depth_m_)
      throw InputError(
          "ocean: give either bottom_depth_m (a constant bottom) or bathymetry (a grid), not "
          "both");
    if (!(bathymetry_->deepest_m() > 0.0))
      throw InputError(
          fmt::format("{}: the bathymetry grid has no water (its deepest point is "
                      "at {} m elevation)",
                      bathymetry_->grid().source, -bathymetry_->deepest_m()));
    bottom_depth_m_ = bathymetry_->deepest_m();
  }
}

Vector3 Ocean::current_ned(const Vector3& pos_ned_m, double t_s) const noexcept {
  if (!current_) return Vector3::Zero();
  return current_->velocity_ned(pos_ned_m, t_s);
}

}  // namespace glidekit::ocean
