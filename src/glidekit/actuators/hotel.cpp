#include "glidekit/actuators/hotel.hpp"

namespace glidekit::actuators {

namespace {
// Default hotel load (docs/actuators-control.md, "Hotel load"): 0.5 W, close to the 0.46 W
// [Seed]'s 23.2 days imply beside 3935 J per 490.5 s cycle, and below a Slocum's
// measured 1.0-1.3 W (glider-facts.md) for a larger sensor suite.
constexpr double kPowerW = 0.5;
}  // namespace

std::string_view phase_name(Phase p) noexcept {
  switch (p) {
    case Phase::dive:
      return "dive";
    case Phase::climb:
      return "climb";
    case Phase::surface:
      return "surface";
  }
  return "?";
}

HotelParams read_hotel(cfg::Reader& r) {
  // A glider's hotel load is 0.1-5 W (glider-facts.md); 10 kW bounds any vehicle's.
  const cfg::Num watts = cfg::range(0, 1e4);
  const double all = r.number_or("power_w", kPowerW, watts);
  HotelParams p;
  p.dive_w = r.number_or("dive_w", all, watts);
  p.climb_w = r.number_or("climb_w", all, watts);
  p.surface_w = r.number_or("surface_w", all, watts);
  p.is_default = !r.has("power_w") && !r.has("dive_w") && !r.has("climb_w") && !r.has("surface_w");
  return p;
}

double hotel_power_w(const HotelParams& p, Phase phase) noexcept {
  switch (phase) {
    case Phase::dive:
      return p.dive_w;
    case Phase::climb:
      return p.climb_w;
    case Phase::surface:
      return p.surface_w;
  }
  return 0.0;
}

}  // namespace glidekit::actuators
