// Battery: nominal capacity from cells (count x voltage x Ah) or in Wh, and a usable fraction.
// [Seed]'s pack: 400 x 3.7 V x 3.2 Ah = 4736 Wh = 17.05 MJ. Empty ends the run.
#pragma once

#include "glidekit/core/config.hpp"

namespace glidekit::actuators {

struct BatteryParams {
  double capacity_j = 0;       // nominal
  double usable_fraction = 1;  // of the nominal capacity
  // No capacity key given (neither capacity_wh nor cells/cell_voltage_v/cell_capacity_ah):
  // the capacity is the built-in default, [Seed]'s pack, i.e. east-sea-60kg's. The output says
  // so (io::defaults_used): another glider's file without a battery gets that pack.
  bool is_default = false;
  double usable_j() const noexcept { return capacity_j * usable_fraction; }
};

/// Keys: cells + cell_voltage_v + cell_capacity_ah, or capacity_wh; usable_fraction (1).
/// With neither, [Seed]'s pack (400 x 3.7 V x 3.2 Ah), and is_default is set.
BatteryParams read_battery(cfg::Reader& r);
BatteryParams battery_from_cells(double cells, double cell_voltage_v, double cell_capacity_ah,
                                 double usable_fraction = 1) noexcept;

struct BatteryState {
  double used_j = 0;  // energy drawn so far
};

inline double remaining_j(const BatteryParams& p, const BatteryState& s) noexcept {
  return p.usable_j() - s.used_j;
}
inline bool empty(const BatteryParams& p, const BatteryState& s) noexcept {
  return s.used_j >= p.usable_j();
}

}  // namespace glidekit::actuators
