// Steady turning (spiral) flight: the full steady spiral equations of the 6-DOF model.
//
// References:
//   Mahmoudian, Geisbert & Woolsey 2010: N. Mahmoudian, J. Geisbert and C. Woolsey,
//     "Approximate analytical turning conditions for underwater gliders: implications for
//     motion control and path planning", IEEE J. Oceanic Eng. 35(1): the steady turn as a
//     relative equilibrium (constant body velocity, constant roll and pitch, constant turn
//     rate about the vertical).
//   Zhang et al. 2013: S. Zhang, J. Yu, A. Zhang and F. Zhang, "Spiraling motion of underwater
//     gliders: modeling, analysis, and experimental results", Ocean Eng. 60 (doi
//     10.1016/j.oceaneng.2012.12.023): the spiral as an equilibrium of the dynamics, with
//     omega_b = psi_dot R^T e_3, solved numerically.
//   Fossen 2021: the equations of motion (dynamics/dynamics.hpp), Euler-angle kinematics
//     (eq. 2.41: omega_b = T^-1(Theta) Theta_dot).
//
// Equations. In still, uniform water a steady spiral is a motion in which the body-frame
// velocity nu = (u, v, w, p, q, r) is constant, roll phi and pitch theta are constant and the
// heading turns at a constant rate psi_dot; yaw psi does not enter (set 0). With
// Theta_dot = (0, 0, psi_dot) the body angular velocity is (Fossen 2021, eq. 2.41)
//   omega_b = psi_dot R(phi, theta, 0)^T e_3 = psi_dot (-sin theta, cos theta sin phi,
//                                                        cos theta cos phi).
// The spiral is the root of the six components of nu_dot = 0 of dynamics::rhs, the very
// right-hand side the simulator integrates, in the unknowns z = (u, v, w, phi, theta, psi_dot)
// for fixed inputs: the engine volume and moving-mass travel of a wings-level steady glide
// (analysis::SteadyGlide, its trim), the rudder and the moving-mass roll angle.
//
// Numerics: Newton's method with a central-difference Jacobian, a step limit and a
// backtracking line search on |F|, started from the wings-level glide; continuation in the
// rudder and roll angles from 0 (halving the continuation step when Newton fails).
//
// Outputs: speed V = |v|, sideslip beta = asin(v / V), angle of attack alpha = atan2(w, u),
// the NED velocity R v: horizontal speed V_h (>= 0), vertical speed (negative diving), glide
// angle xi = atan2(vertical, V_h); turn rate psi_dot (positive turns to starboard) and turn
// radius V_h / |psi_dot| (none when not turning).
#pragma once

#include <optional>
#include <string>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/ocean/profile.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::sim {

struct TurnRequest {
  const vehicle::Vehicle* vehicle = nullptr;
  const hydro::HydroModel* hydro = nullptr;
  double density_kg_m3 = 1025.0;
  /// The water the spiral is flown in: its temperature and salinity set the viscosity, its
  /// pressure and temperature the hull volume (vehicle/hull_volume.hpp); the density is always
  /// density_kg_m3. Default: the vehicle's reference temperature, 35 psu, pressure 0 (the hull
  /// at its reference volume). Give the water of the wings-level glide (study::steady_doc) so
  /// that the spiral at rudder 0 is that glide.
  std::optional<ocean::WaterProperties> water;
  /// The wings-level steady glide (analysis::SteadyGlide) whose engine volume and moving-mass
  /// travel are held; it is also the starting point.
  analysis::GlideSolution glide;
  /// Rudder, actuator sign: positive turns to starboard (actuators/rudder.hpp).
  double rudder_rad = 0;
  /// Moving-mass (battery) roll angle about the hull axis; positive moves it to starboard.
  double roll_rad = 0;
  /// Actuator angle => hydro::Surfaces::rudder_rad (sim::Model::rudder_to_hydro).
  double rudder_to_hydro = -1.0;
};

/// One steady spiral. When `feasible` is false, `reason` says why and every number is NaN.
struct TurnSolution {
  bool feasible = false;
  std::string reason;
  double speed_m_s = 0;
  double horizontal_speed_m_s = 0;
  double vertical_speed_m_s = 0;  // negative diving
  double angle_of_attack_rad = 0;
  double sideslip_rad = 0;  // beta = asin(v / V)
  double roll_rad = 0;      // bank angle phi
  double pitch_rad = 0;
  double glide_angle_rad = 0;
  double turn_rate_rad_s = 0;           // psi_dot, positive to starboard
  std::optional<double> turn_radius_m;  // V_h / |psi_dot|; none when not turning
  double net_mass_kg = 0;
  double engine_volume_m3 = 0;
  std::optional<double> moving_mass_position_m;
  Vector6 nu = Vector6::Zero();  // body-frame velocity (u, v, w, p, q, r)
  double residual = 0;           // |nu_dot| at the solution (m/s^2 and rad/s^2)
  /// The largest real part over the modes of the 6-DOF linearized about the spiral (over nu,
  /// roll and pitch; sim/yaw_dynamics attitude_modes), 1/s; `stable` when negative: an
  /// unstable spiral is an equilibrium the 6-DOF at these inputs departs from (to another
  /// spiral, or none).
  double growth_rate_per_s = 0;
  bool stable = false;
  int iterations = 0;  // Newton iterations in all
};

/// The steady spiral for the request. Throws InputError for a rudder or roll angle the vehicle
/// cannot set (no rudder / no rolling moving mass / beyond its limit).
TurnSolution solve_turn(const TurnRequest& q);

}  // namespace glidekit::sim
