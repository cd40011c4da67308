// Stage: the actuators (sim/stages.hpp), and the dynamics inputs they give at any time.
#include "glidekit/sim/simulator.hpp"
#include "glidekit/sim/stages.hpp"

namespace glidekit::sim {

void command_actuators(const Model& m, Data& d, double t0_s, double pressure_dbar) {
  actuators::command(m.actuators.engine, m.vehicle->buoyancy_engine.range_m3, d.act.engine, t0_s,
                     d.cmd.engine_volume_m3, pressure_dbar);
  actuators::command(m.actuators.moving_mass, d.act.moving_mass, t0_s, d.cmd.moving_mass_x_m,
                     d.cmd.battery_roll_rad);
  if (m.actuators.rudder)
    actuators::command(*m.actuators.rudder, d.act.rudder, t0_s, d.cmd.rudder_rad);
  if (m.actuators.thruster)
    actuators::command(*m.actuators.thruster, d.act.thruster, d.cmd.thruster_u_v);
  d.act.phase = d.cmd.phase;
}

dynamics::Inputs inputs_at(const Model& m, const Data& d, double t_s) noexcept {
  dynamics::Inputs u;
  u.engine_volume_m3 = actuators::volume_at(d.act.engine, t_s);
  u.moving_mass_x_m = actuators::x_at(d.act.moving_mass, t_s);
  u.moving_mass_roll_rad = actuators::roll_at(d.act.moving_mass, t_s);
  u.rudder_rad = m.rudder_to_hydro * actuators::angle_at(d.act.rudder, t_s);
  u.thrust_n =
      m.actuators.thruster ? actuators::thrust_n(*m.actuators.thruster, d.act.thruster) : 0;
  return u;
}

}  // namespace glidekit::sim
