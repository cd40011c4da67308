#include "glidekit/sim/steady_turn.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/sim/yaw_dynamics.hpp"

namespace glidekit::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTol = 1e-11;         // |nu_dot| at convergence, m/s^2 and rad/s^2
constexpr double kFloor = 1e-9;        // accepted when roundoff stops the line search below it
constexpr double kContinuation = 2.0;  // deg of rudder or roll per first continuation step
constexpr double kTurning = 1e-9;      // |psi_dot| below this (rad/s) is not turning

double deg(double rad) {
  return rad * kRadToDeg;
}

TurnSolution infeasible(std::string reason) {
  TurnSolution t;
  t.feasible = false;
  t.reason = std::move(reason);
  t.speed_m_s = t.horizontal_speed_m_s = t.vertical_speed_m_s = kNaN;
  t.angle_of_attack_rad = t.sideslip_rad = t.roll_rad = t.pitch_rad = t.glide_angle_rad = kNaN;
  t.turn_rate_rad_s = t.net_mass_kg = t.engine_volume_m3 = t.residual = kNaN;
  t.nu.setConstant(kNaN);
  return t;
}

// z = (u, v, w, phi, theta, psi_dot) => the state of a steady spiral at yaw 0: attitude
// R(phi, theta, 0) and omega_b = psi_dot R^T e_3 (Fossen 2021, eq. 2.41 with
// Theta_dot = (0, 0, psi_dot); Zhang et al. 2013).
dynamics::StateVector spiral_state(const Vector6& z) {
  const double phi = z[3], theta = z[4], psi_dot = z[5];
  dynamics::StateVector x = dynamics::StateVector::Zero();
  dynamics::set_attitude(x, dynamics::quaternion_from_euler(phi, theta, 0.0));
  Vector6 nu;
  nu << z[0], z[1], z[2], -std::sin(theta) * psi_dot, std::cos(theta) * std::sin(phi) * psi_dot,
      std::cos(theta) * std::cos(phi) * psi_dot;
  dynamics::set_velocity(x, nu);
  return x;
}

struct Spiral {
  dynamics::Model model;
  mutable dynamics::Data data;
  dynamics::Inputs inputs;

  // F(z) = nu_dot of the 6-DOF right-hand side at the spiral state (a steady turn is a
  // relative equilibrium, nu_dot = 0: Mahmoudian et al. 2010).
  Vector6 residual(const Vector6& z) const {
    dynamics::StateVector x_dot;
    dynamics::rhs(model, data, 0.0, spiral_state(z), inputs, x_dot);
    return x_dot.segment<6>(dynamics::kNu);
  }
};

struct Newton {
  bool ok = false;
  Vector6 z = Vector6::Zero();
  double norm = kNaN;
  int iterations = 0;
};

// dF/dz by central differences, step 1e-6 of each unknown's scale.
Matrix6 jacobian(const Spiral& s, const Vector6& z, const Vector6& scale) {
  Matrix6 J;
  for (int i = 0; i < 6; ++i) {
    const double h = 1e-6 * scale[i];
    Vector6 zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    J.col(i) = (s.residual(zp) - s.residual(zm)) / (2.0 * h);
  }
  return J;
}

// Newton's method, central-difference Jacobian, step limit and backtracking line search on |F|.
Newton newton(const Spiral& s, const Vector6& z0, const Vector6& scale, const Vector6& max_step) {
  Newton r;
  r.z = z0;
  Vector6 F = s.residual(r.z);
  r.norm = F.norm();
  for (int it = 0; it < 60; ++it) {
    if (!std::isfinite(r.norm)) return r;
    if (r.norm < kTol) {
      r.ok = true;
      return r;
    }
    ++r.iterations;
    const Matrix6 J = jacobian(s, r.z, scale);
    const Eigen::FullPivLU<Matrix6> lu(J);
    if (!lu.isInvertible() || !J.allFinite()) return r;
    Vector6 dz = -lu.solve(F);
    const double over = (dz.cwiseAbs().array() / max_step.array()).maxCoeff();
    if (!std::isfinite(over)) return r;
    if (over > 1.0) dz /= over;
    double lambda = 1.0;
    bool accepted = false;
    for (int k = 0; k < 40; ++k, lambda *= 0.5) {
      const Vector6 zt = r.z + lambda * dz;
      const Vector6 Ft = s.residual(zt);
      const double nt = Ft.norm();
      if (std::isfinite(nt) && nt < (1.0 - 1e-4 * lambda) * r.norm) {
        r.z = zt, F = Ft, r.norm = nt;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      r.ok = r.norm < kFloor;  // roundoff: no descent left below the floor
      return r;
    }
  }
  r.ok = r.norm < kTol;
  return r;
}

void check_request(const TurnRequest& q) {
  if (q.vehicle == nullptr || q.hydro == nullptr)
    throw InputError("steady turn: a vehicle and a hydrodynamic model are required");
  if (!(q.density_kg_m3 > 0.0) || !std::isfinite(q.density_kg_m3))
    throw InputError(fmt::format("steady turn: density must be positive, got {}", q.density_kg_m3));
  const vehicle::Vehicle& v = *q.vehicle;
  if (!std::isfinite(q.rudder_rad) || !std::isfinite(q.roll_rad))
    throw InputError("steady turn: the rudder and roll angles must be finite");
  if (q.rudder_rad != 0.0) {
    double max_rudder = 0;
    bool has_rudder = false;
    for (const auto& s : v.surfaces)
      if (s.movable && s.vertical)
        has_rudder = true, max_rudder = std::max(max_rudder, s.max_deflection_rad);
    if (!has_rudder)
      throw InputError(
          fmt::format("--rudder-deg: vehicle '{}' has no rudder (a movable vertical fin)", v.name));
    if (std::abs(q.rudder_rad) > max_rudder + 1e-12)
      throw InputError(
          fmt::format("--rudder-deg: {} deg is beyond the rudder's limit of +-{} deg "
                      "(vehicle '{}', fins: max_deflection_deg)",
                      deg(q.rudder_rad), deg(max_rudder), v.name));
  }
  if (q.roll_rad != 0.0) {
    const vehicle::MovingMass& mm = v.moving_mass;
    if (!(mm.mass_kg > 0.0) || !(mm.roll_radius_m > 0.0) || !(mm.max_roll_rad > 0.0))
      throw InputError(fmt::format(
          "--roll-deg: vehicle '{}' has no rolling moving mass (moving_mass: roll_radius_m and "
          "max_roll_deg must be positive)",
          v.name));
    if (std::abs(q.roll_rad) > mm.max_roll_rad + 1e-12)
      throw InputError(fmt::format(
          "--roll-deg: {} deg is beyond the moving mass's roll limit of +-{} deg (vehicle '{}', "
          "moving_mass: max_roll_deg)",
          deg(q.roll_rad), deg(mm.max_roll_rad), v.name));
  }
}

}  // namespace

TurnSolution solve_turn(const TurnRequest& q) {
  check_request(q);
  const analysis::GlideSolution& g = q.glide;
  if (!g.feasible) return infeasible("no wings-level steady glide to turn from: " + g.reason);
  const vehicle::Vehicle& v = *q.vehicle;

  // The 6-DOF model in still, uniform water at the request's density: the request's water, by
  // default the hull at its reference volume (pressure 0, reference temperature).
  Spiral s;
  s.model.vehicle = q.vehicle;
  s.model.hydro = q.hydro;
  s.model.current = nullptr;
  ocean::WaterProperties w;
  w.temperature_c = v.reference_temperature_c;
  w.salinity_psu = 35.0;
  w.pressure_dbar = 0.0;
  if (q.water) w = *q.water;
  w.density_kg_m3 = q.density_kg_m3;
  s.model.water = dynamics::WaterTable::uniform(w);
  s.model.finalize();
  const vehicle::MovingMass& mm = v.moving_mass;
  const bool has_mm = mm.mass_kg > 0.0;
  // A glide that nothing trims in pitch (no moving mass) is not an equilibrium of the 6-DOF:
  // released, such a vehicle pitches to where its moments balance (for a torpedo AUV without
  // thrust: nearly level, sinking at an angle of attack far outside any hydro model's range).
  if (!has_mm || !g.moving_mass_position_m)
    return infeasible(fmt::format(
        "vehicle '{}' has no moving mass to trim the glide in pitch, so the glide is not an "
        "equilibrium to turn from",
        v.name));
  s.inputs.engine_volume_m3 = g.engine_volume_m3;
  s.inputs.moving_mass_x_m = *g.moving_mass_position_m;

  // Start: the wings-level glide, z = (V cos alpha, 0, V sin alpha, 0, theta, 0).
  const double V0 = g.speed_m_s;
  Vector6 z;
  z << V0 * std::cos(g.angle_of_attack_rad), 0.0, V0 * std::sin(g.angle_of_attack_rad), 0.0,
      g.pitch_rad, 0.0;
  // Difference steps and Newton step limits per unknown (speeds scale with V0; a turn rate
  // of V0 / 1 m is a tight circle).
  Vector6 scale, max_step;
  scale << V0, V0, V0, 1.0, 1.0, V0 / 1.0;
  max_step << 0.5 * V0, 0.5 * V0, 0.5 * V0, 0.2, 0.2, 0.2 * V0;

  const auto set_controls = [&](double f) {
    s.inputs.rudder_rad = q.rudder_to_hydro * f * q.rudder_rad;
    s.inputs.moving_mass_roll_rad = f * q.roll_rad;
  };
  int iterations = 0;
  set_controls(0.0);
  Newton n = newton(s, z, scale, max_step);
  iterations += n.iterations;
  if (!n.ok)
    return infeasible(fmt::format(
        "the wings-level glide is not an equilibrium of the 6-DOF model (|nu_dot| = {:.3g})",
        n.norm));
  z = n.z;
  // Continuation in the rudder and roll angles from 0 to the request.
  const double span = std::max(std::abs(deg(q.rudder_rad)), std::abs(deg(q.roll_rad)));
  double f = 0.0;
  double df = span > 0.0 ? std::min(1.0, kContinuation / span) : 1.0;
  while (f < 1.0) {
    const double ft = std::min(1.0, f + df);
    set_controls(ft);
    n = newton(s, z, scale, max_step);
    iterations += n.iterations;
    if (n.ok) {
      f = ft;
      z = n.z;
      df = std::min(2.0 * df, 0.25);
    } else {
      df *= 0.5;
      if (df < 1e-4)
        return infeasible(fmt::format(
            "no steady turn found beyond {:.3g} % of the way to rudder {:.2f} deg, roll {:.2f} "
            "deg (Newton did not converge: |nu_dot| = {:.3g}); the turn branch may end there "
            "(a fold), or the hydrodynamic model may have no lateral forces",
            100.0 * f, deg(q.rudder_rad), deg(q.roll_rad), n.norm));
    }
  }

  // Outputs from the converged spiral.
  const dynamics::StateVector x = spiral_state(z);
  const Vector6 F = s.residual(z);  // also leaves data at the solution
  const Vector3 vb = z.head<3>();
  const double V = vb.norm();
  if (!(z[0] > 0.0) || std::abs(z[3]) >= 85.0 * kDegToRad || std::abs(z[4]) >= 89.0 * kDegToRad)
    return infeasible(fmt::format(
        "the steady turn found is not a glide (surge {:.3g} m/s, roll {:.1f} deg, pitch {:.1f} "
        "deg)",
        z[0], deg(z[3]), deg(z[4])));
  // An isolated equilibrium has a regular Jacobian; a singular one means some lateral force or
  // moment does not depend on the unknowns (a model without lateral coefficients), and then
  // any turn (or none) would satisfy the equations.
  const Eigen::FullPivLU<Matrix6> lu(jacobian(s, z, scale));
  if (!lu.isInvertible())
    return infeasible(fmt::format(
        "hydrodynamic model '{}' gives no isolated steady turn (the spiral equations are "
        "singular: it has no lateral forces or moments)",
        q.hydro->name()));
  if ((q.rudder_rad != 0.0 || q.roll_rad != 0.0) && std::abs(z[5]) <= kTurning)
    return infeasible(
        fmt::format("rudder {:.2f} deg and roll {:.2f} deg give no turn in "
                    "hydrodynamic model '{}'",
                    deg(q.rudder_rad), deg(q.roll_rad), q.hydro->name()));
  s.residual(z);  // data at the solution
  const Vector3 vn = s.data.R * vb;
  TurnSolution t;
  t.feasible = true;
  t.nu = dynamics::velocity(x);
  t.speed_m_s = V;
  t.horizontal_speed_m_s = std::hypot(vn.x(), vn.y());
  t.vertical_speed_m_s = -vn.z();
  t.angle_of_attack_rad = std::atan2(z[2], z[0]);
  t.sideslip_rad = std::asin(std::clamp(z[1] / V, -1.0, 1.0));
  t.roll_rad = z[3];
  t.pitch_rad = z[4];
  t.glide_angle_rad = std::atan2(t.vertical_speed_m_s, t.horizontal_speed_m_s);
  t.turn_rate_rad_s = z[5];
  if (std::abs(z[5]) > kTurning) t.turn_radius_m = t.horizontal_speed_m_s / std::abs(z[5]);
  const double gravity = s.model.gravity_m_s2;
  t.net_mass_kg = s.data.m - s.data.B_n / gravity;
  t.engine_volume_m3 = g.engine_volume_m3;
  t.moving_mass_position_m = s.inputs.moving_mass_x_m;
  t.residual = F.norm();
  t.iterations = iterations;
  const Eigen::VectorXcd modes = attitude_modes(s.model, x, s.inputs);
  t.growth_rate_per_s = modes.size() ? modes.real().maxCoeff() : kNaN;
  t.stable = modes.size() && t.growth_rate_per_s < 0.0;
  return t;
}

}  // namespace glidekit::sim
