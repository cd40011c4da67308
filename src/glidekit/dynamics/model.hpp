// dynamics::Model: everything the right-hand side reads and never writes (MuJoCo's mjModel).
//
// Built once per run (sim::build); the pointed-to vehicle, hydrodynamic model and current
// field must outlive it. Nothing here changes during a run.
#pragma once

#include <cstdint>

#include "glidekit/core/types.hpp"
#include "glidekit/dynamics/water_table.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/ocean/current.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::dynamics {

struct Model {
  const vehicle::Vehicle* vehicle = nullptr;     // mass properties, volumes, CB, engine, thruster
  const hydro::HydroModel* hydro = nullptr;      // D, lift, fins: tau_hydro(nu_r); M_A
  const ocean::CurrentField* current = nullptr;  // v_c^n(p, t); nullptr: still water
  WaterTable water;                              // (depth) => (T, S, p, rho)
  double gravity_m_s2 = kGravity;                // g; 0 switches weight and buoyancy off
  /// M_A per unit density, kg/(kg/m^3) etc.: added mass is proportional to the fluid
  /// density (Fossen 2021, sec. 6.3: every entry is rho times a geometric integral), so
  /// M_A(rho) = rho * M_A_per_rho, computed once by finalize() from hydro->added_mass().
  Matrix6 M_A_per_rho = Matrix6::Zero();
  /// Thruster axis and position (body frame); zero thrust when the vehicle has none.
  Vector3 thruster_axis = Vector3::UnitX();
  Vector3 thruster_r_m = Vector3::Zero();

  /// Set by finalize(), different for every call: with the Model's address, the key of the
  /// mass-matrix cache in dynamics::Data (a re-finalized or another model never reuses it).
  std::uint64_t id = 0;

  /// Fill the derived fields above from vehicle and hydro; throws InputError when a pointer
  /// is missing or M_A is not symmetric.
  void finalize();
};

}  // namespace glidekit::dynamics
