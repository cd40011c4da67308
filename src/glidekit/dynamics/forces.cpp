// Forces stage: hydrodynamic forces from the vehicle's model, and the thruster.
#include <Eigen/Geometry>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/ocean/viscosity.hpp"

namespace glidekit::dynamics {

void forces(const Model& m, Data& d, const Inputs& u) noexcept {
  // Damping, lift and fin forces at nu_r and the local density and viscosity
  // (HydroModel::forces; the added-mass parts are M_A nu_r_dot and C_A(nu_r) nu_r, formed
  // here, not in the model). The viscosity is Sharqawy et al.'s (2010) polynomial at the
  // local T and S: a few multiplications, no table.
  hydro::Surfaces s;
  s.rudder_rad = u.rudder_rad;
  const double nu = ocean::kinematic_viscosity(d.water.salinity_psu, d.water.temperature_c,
                                               d.water.density_kg_m3);
  d.tau_hydro = m.hydro->forces(d.nu_r, d.water.density_kg_m3, nu, s);
  // Thruster: force T along its unit axis a at r_t: tau = [T a; r_t x T a] (Fossen 2021,
  // eq. 3.1 generalized force of a point force about CO).
  const Vector3 f = u.thrust_n * m.thruster_axis;
  d.tau_thrust.head<3>() = f;
  d.tau_thrust.tail<3>() = m.thruster_r_m.cross(f);
  d.tau = d.tau_hydro + d.tau_thrust;
}

}  // namespace glidekit::dynamics
