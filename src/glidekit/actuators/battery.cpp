#include "glidekit/actuators/battery.hpp"

#include <cstdint>

namespace glidekit::actuators {

namespace {
// [Seed]'s pack: 400 cells of 3.7 V, 3200 mAh ("17 MJ").
constexpr std::int64_t kCells = 400;
constexpr double kCellVoltageV = 3.7;
constexpr double kCellCapacityAh = 3.2;
constexpr double kJPerWh = 3600.0;
}  // namespace

BatteryParams battery_from_cells(double cells, double cell_voltage_v, double cell_capacity_ah,
                                 double usable_fraction) noexcept {
  BatteryParams p;
  p.capacity_j = cells * cell_voltage_v * cell_capacity_ah * kJPerWh;
  p.usable_fraction = usable_fraction;
  return p;
}

BatteryParams read_battery(cfg::Reader& r) {
  const double usable = r.number_or("usable_fraction", 1.0, cfg::range_open_low(0, 1));
  const bool by_cells = r.has("cells") || r.has("cell_voltage_v") || r.has("cell_capacity_ah");
  if (by_cells && r.has("capacity_wh"))
    r.fail("capacity_wh",
           "give either capacity_wh or cells/cell_voltage_v/cell_capacity_ah, "
           "not both");
  if (r.has("capacity_wh")) {
    BatteryParams p;
    // A glider carries 0.1-10 kWh; 1 MWh bounds any vehicle (and keeps joules finite).
    p.capacity_j = r.number("capacity_wh", cfg::range_open_low(0, 1e6)) * kJPerWh;
    p.usable_fraction = usable;
    return p;
  }
  const double cells = static_cast<double>(r.integer_or("cells", kCells, 1, 100000));
  // Cells: up to 5 V (lithium chemistries are 1.2-4.2 V) and 1 kAh each.
  const double v = r.number_or("cell_voltage_v", kCellVoltageV, cfg::range_open_low(0, 5));
  const double ah = r.number_or("cell_capacity_ah", kCellCapacityAh, cfg::range_open_low(0, 1000));
  BatteryParams p = battery_from_cells(cells, v, ah, usable);
  p.is_default = !by_cells;
  return p;
}

}  // namespace glidekit::actuators
