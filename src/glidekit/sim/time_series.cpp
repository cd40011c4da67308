// The time series: one table of {name, unit, value} (time_series_table below), from which the
// column names, their units and every recorded row come, so a value cannot drift from its
// name by position. Recording a row allocates nothing beyond the rows' reserve.
#include "glidekit/sim/time_series.hpp"

#include <cmath>
#include <utility>

#include "glidekit/sim/simulator.hpp"
#include "glidekit/sim/stages.hpp"

namespace glidekit::sim {

namespace {

using actuators::ConsumerArray;

/// What one time-series row is taken from: the run, its state at d.t_s after an evaluation of
/// the right-hand side, and the quantities several columns share.
struct Sample {
  Sample(const Model& model, const Data& data) : m(model), d(data), dd(data.dyn) {}
  const Model& m;
  const Data& d;
  const dynamics::Data& dd;
  Vector3 p, euler, v_w,
      v_g;  // position NED, (roll, pitch, yaw), velocity through water, over ground
  dynamics::Inputs u;
  ocean::Geodetic geo;
  ConsumerArray power{};
  double horizontal_speed_m_s = 0;  // through the water
  double gravity_m_s2 = kGravity;
};

using Getter = double (*)(const Sample&);

/// A time-series column: its name (with its unit's suffix), its CF unit, and its value.
struct Column {
  std::string name;
  std::string unit;
  Getter value;
};

template <std::size_t I>
double power_of(const Sample& s) {
  return s.power[static_cast<std::size_t>(actuators::kConsumers[I])];
}
template <std::size_t I>
double energy_of(const Sample& s) {
  return s.d.energy.energy_j[static_cast<std::size_t>(actuators::kConsumers[I])];
}
template <std::size_t... I>
void add_consumer_columns(std::vector<Column>& c, std::index_sequence<I...>) {
  (c.push_back({std::string(actuators::power_column(actuators::kConsumers[I])), "W", &power_of<I>}),
   ...);
  (c.push_back(
       {std::string(actuators::energy_column(actuators::kConsumers[I])), "J", &energy_of<I>}),
   ...);
}

/// The time series: one table of {name, unit, value}, in row order. Built once (before the
/// first row), so recording a row allocates only what the rows' reserve does not cover.
const std::vector<Column>& time_series_table() {
  static const std::vector<Column> table = [] {
    std::vector<Column> c = {
        {"time_s", "s", [](const Sample& s) { return s.d.t_s; }},
        {"north_m", "m", [](const Sample& s) { return s.p.x(); }},
        {"east_m", "m", [](const Sample& s) { return s.p.y(); }},
        {"depth_m", "m", [](const Sample& s) { return s.p.z(); }},
        {"latitude_deg", "degrees_north", [](const Sample& s) { return s.geo.latitude_deg; }},
        {"longitude_deg", "degrees_east", [](const Sample& s) { return s.geo.longitude_deg; }},
        {"roll_deg", "degree", [](const Sample& s) { return s.euler[0] * kRadToDeg; }},
        {"pitch_deg", "degree", [](const Sample& s) { return s.euler[1] * kRadToDeg; }},
        {"yaw_deg", "degree", [](const Sample& s) { return s.euler[2] * kRadToDeg; }},
        {"u_m_s", "m s-1", [](const Sample& s) { return s.dd.nu[0]; }},
        {"v_m_s", "m s-1", [](const Sample& s) { return s.dd.nu[1]; }},
        {"w_m_s", "m s-1", [](const Sample& s) { return s.dd.nu[2]; }},
        {"p_deg_s", "degree s-1", [](const Sample& s) { return s.dd.nu[3] * kRadToDeg; }},
        {"q_deg_s", "degree s-1", [](const Sample& s) { return s.dd.nu[4] * kRadToDeg; }},
        {"r_deg_s", "degree s-1", [](const Sample& s) { return s.dd.nu[5] * kRadToDeg; }},
        {"speed_through_water_m_s", "m s-1",
         [](const Sample& s) { return s.dd.nu_r.head<3>().norm(); }},
        {"horizontal_speed_through_water_m_s", "m s-1",
         [](const Sample& s) { return s.horizontal_speed_m_s; }},
        {"speed_over_ground_m_s", "m s-1",
         [](const Sample& s) { return std::hypot(s.v_g.x(), s.v_g.y()); }},
        {"vertical_speed_m_s", "m s-1", [](const Sample& s) { return -s.v_g.z(); }},
        {"angle_of_attack_deg", "degree",
         [](const Sample& s) { return std::atan2(s.dd.nu_r[2], s.dd.nu_r[0]) * kRadToDeg; }},
        {"sideslip_deg", "degree",
         [](const Sample& s) {
           return std::atan2(s.dd.nu_r[1], std::hypot(s.dd.nu_r[0], s.dd.nu_r[2])) * kRadToDeg;
         }},
        {"glide_angle_deg", "degree",
         [](const Sample& s) {
           return std::atan2(-s.v_w.z(), s.horizontal_speed_m_s) * kRadToDeg;
         }},
        {"net_mass_kg", "kg", [](const Sample& s) { return s.dd.m - s.dd.B_n / s.gravity_m_s2; }},
        {"engine_volume_m3", "m3", [](const Sample& s) { return s.u.engine_volume_m3; }},
        {"moving_mass_position_m", "m", [](const Sample& s) { return s.u.moving_mass_x_m; }},
        {"rudder_deg", "degree",
         [](const Sample& s) {
           return actuators::position_at(s.d.act.rudder.angle, s.d.t_s) * kRadToDeg;
         }},
        {"battery_roll_deg", "degree",
         [](const Sample& s) { return s.u.moving_mass_roll_rad * kRadToDeg; }},
        {"thruster_input_v", "V", [](const Sample& s) { return s.d.act.thruster.u_v; }},
        {"thrust_n", "N", [](const Sample& s) { return s.u.thrust_n; }},
    };
    add_consumer_columns(c, std::make_index_sequence<actuators::kConsumerCount>{});
    const std::vector<Column> tail = {
        {"battery_remaining_j", "J",
         [](const Sample& s) {
           return actuators::remaining_j(s.m.actuators.battery, s.d.battery);
         }},
        {"temperature_c", "degree_C", [](const Sample& s) { return s.dd.water.temperature_c; }},
        {"salinity_psu", "1", [](const Sample& s) { return s.dd.water.salinity_psu; }},
        {"density_kg_m3", "kg m-3", [](const Sample& s) { return s.dd.water.density_kg_m3; }},
        {"current_north_m_s", "m s-1", [](const Sample& s) { return s.dd.v_c_n.x(); }},
        {"current_east_m_s", "m s-1", [](const Sample& s) { return s.dd.v_c_n.y(); }},
        {"phase", "1",
         [](const Sample& s) { return static_cast<double>(static_cast<int>(s.d.act.phase)); }},
        {"cycles_completed", "1",
         [](const Sample& s) { return static_cast<double>(s.d.cycles.size()); }},
    };
    c.insert(c.end(), tail.begin(), tail.end());
    return c;
  }();
  return table;
}

}  // namespace

void append_time_series_row(const Model& m, Data& d) {
  const dynamics::Data& dd = d.dyn;
  Sample s(m, d);
  s.p = dynamics::position(d.x);
  s.euler = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
  s.v_w = dd.R * dd.nu_r.head<3>();  // velocity through the water, NED
  s.v_g = dd.p_dot;
  s.u = inputs_at(m, d, d.t_s);
  s.geo = {m.ocean->origin().latitude_deg, m.ocean->origin().longitude_deg, s.p.z()};
  if (m.frame) s.geo = m.frame->to_geodetic(s.p);
  s.gravity_m_s2 = m.dyn.gravity_m_s2 > 0 ? m.dyn.gravity_m_s2 : kGravity;
  actuators::power_at(m.actuators, d.act, d.t_s, s.power);
  s.horizontal_speed_m_s = std::hypot(s.v_w.x(), s.v_w.y());
  for (const Column& c : time_series_table()) d.rows.push_back(c.value(s));
}

void record_if_due(const Model& m, Data& d) {
  const double interval = m.settings.output_interval_s;
  if (!m.settings.record || d.t_s + 1e-9 < d.next_record_s) return;
  append_time_series_row(m, d);
  d.next_record_s += interval;
  if (d.next_record_s <= d.t_s) d.next_record_s = d.t_s + interval;
}

std::vector<std::string> time_series_columns() {
  std::vector<std::string> names;
  for (const Column& c : time_series_table()) names.push_back(c.name);
  return names;
}

std::vector<std::string> time_series_units() {
  std::vector<std::string> units;
  for (const Column& c : time_series_table()) units.push_back(c.unit);
  return units;
}

}  // namespace glidekit::sim
