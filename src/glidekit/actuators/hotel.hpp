// Hotel load: constant electrical power of sensors, computer and communications, per phase.
#pragma once

#include <string_view>

#include "glidekit/core/config.hpp"

namespace glidekit::actuators {

/// Mission phase, set by the yo-yo controller; selects the hotel load.
enum class Phase { dive, climb, surface };
std::string_view phase_name(Phase p) noexcept;  // "dive", "climb", "surface"

struct HotelParams {
  double dive_w = 0, climb_w = 0, surface_w = 0;
  // No power key given: the built-in 0.5 W (east-sea-60kg's, from [Seed]'s endurance) in every
  // phase. The output says so (io::defaults_used).
  bool is_default = false;
};

/// Keys: power_w (all phases), or dive_w / climb_w / surface_w (each defaulting to power_w,
/// which defaults to 0.5 W; docs/actuators-control.md).
HotelParams read_hotel(cfg::Reader& r);

double hotel_power_w(const HotelParams& p, Phase phase) noexcept;

}  // namespace glidekit::actuators
