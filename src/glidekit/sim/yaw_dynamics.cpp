#include "glidekit/sim/yaw_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::sim {

std::optional<SteadyPoint> steady_point(const analysis::GlideSolution& g, double depth_m) {
  if (!g.feasible || !std::isfinite(g.speed_m_s)) return std::nullopt;
  SteadyPoint s;
  dynamics::set_position(s.x, Vector3(0, 0, depth_m));
  dynamics::set_attitude(s.x, dynamics::quaternion_from_euler(0, g.pitch_rad, 0));
  Vector6 nu = Vector6::Zero();
  nu(0) = g.speed_m_s * std::cos(g.angle_of_attack_rad);  // alpha = atan2(w, u)
  nu(2) = g.speed_m_s * std::sin(g.angle_of_attack_rad);
  dynamics::set_velocity(s.x, nu);
  s.u.engine_volume_m3 = g.engine_volume_m3;
  s.u.moving_mass_x_m = g.moving_mass_position_m.value_or(0.0);
  return s;
}

LateralModel linearize_lateral(const dynamics::Model& dm_in, const SteadyPoint& s,
                               vehicle::Steering steering, double rudder_to_hydro) {
  // In still water: the steady point's velocity is through the water, and a uniform current
  // changes nothing relative to it (Fossen 2021, Property 10.1).
  dynamics::Model dm = dm_in;
  dm.current = nullptr;
  dynamics::Data d;
  const auto lateral_rates = [&](const dynamics::StateVector& x, const dynamics::Inputs& u) {
    dynamics::StateVector xd;
    dynamics::rhs(dm, d, 0.0, x, u, xd);
    return Eigen::Vector3d(xd[dynamics::kNu + 1], xd[dynamics::kNu + 3], xd[dynamics::kNu + 5]);
  };
  const Vector3 e0 = dynamics::euler_from_quaternion(dynamics::attitude(s.x));
  const double theta = e0.y();
  LateralModel lm;
  constexpr double h = 1e-6;  // central differences, O(h^2)
  for (int j = 0; j < 4; ++j) {
    dynamics::StateVector xp = s.x, xm = s.x;
    if (j < 3) {
      const int k = dynamics::kNu + (j == 0 ? 1 : j == 1 ? 3 : 5);  // v, p, r
      xp[k] += h;
      xm[k] -= h;
    } else {
      dynamics::set_attitude(xp, dynamics::quaternion_from_euler(h, theta, 0));
      dynamics::set_attitude(xm, dynamics::quaternion_from_euler(-h, theta, 0));
    }
    lm.A.block<3, 1>(0, j) = (lateral_rates(xp, s.u) - lateral_rates(xm, s.u)) / (2 * h);
  }
  // phi_dot = p + (q sin phi + r cos phi) tan theta (Fossen 2021, eq. 2.29), at q = phi = 0.
  lm.A.row(3) << 0, 1, std::tan(theta), 0;
  dynamics::Inputs up = s.u, um = s.u;
  if (steering == vehicle::Steering::rudder) {
    up.rudder_rad += rudder_to_hydro * h;
    um.rudder_rad -= rudder_to_hydro * h;
  } else if (steering == vehicle::Steering::roll) {
    up.moving_mass_roll_rad += h;
    um.moving_mass_roll_rad -= h;
  }
  lm.b.head<3>() = (lateral_rates(s.x, up) - lateral_rates(s.x, um)) / (2 * h);
  // psi_dot = (q sin phi + r cos phi) / cos theta (eq. 2.29), at q = phi = 0.
  lm.c << 0, 0, 1.0 / std::cos(theta), 0;
  return lm;
}

Eigen::VectorXcd attitude_modes(const dynamics::Model& dm_in, const dynamics::StateVector& x0,
                                const dynamics::Inputs& u) {
  dynamics::Model dm = dm_in;  // in still water, as linearize_lateral
  dm.current = nullptr;
  dynamics::Data d;
  const Vector3 e0 = dynamics::euler_from_quaternion(dynamics::attitude(x0));
  // (nu, phi, theta) => (nu_dot, phi_dot, theta_dot); phi_dot, theta_dot from the Euler-angle
  // kinematics (Fossen 2021, eq. 2.29) at the perturbed state.
  const auto f = [&](const Eigen::Matrix<double, 8, 1>& z) {
    dynamics::StateVector x = x0;
    x.segment<6>(dynamics::kNu) = z.head<6>();
    dynamics::set_attitude(x, dynamics::quaternion_from_euler(z(6), z(7), e0.z()));
    dynamics::StateVector xd;
    dynamics::rhs(dm, d, 0.0, x, u, xd);
    Eigen::Matrix<double, 8, 1> out;
    out.head<6>() = xd.segment<6>(dynamics::kNu);
    const double p = z(3), q = z(4), r = z(5), ph = z(6), th = z(7);
    out(6) = p + (q * std::sin(ph) + r * std::cos(ph)) * std::tan(th);
    out(7) = q * std::cos(ph) - r * std::sin(ph);
    return out;
  };
  Eigen::Matrix<double, 8, 1> z0;
  z0.head<6>() = x0.segment<6>(dynamics::kNu);
  z0(6) = e0.x();
  z0(7) = e0.y();
  Eigen::Matrix<double, 8, 8> J;
  constexpr double h = 1e-6;
  for (int j = 0; j < 8; ++j) {
    Eigen::Matrix<double, 8, 1> zp = z0, zm = z0;
    zp(j) += h;
    zm(j) -= h;
    J.col(j) = (f(zp) - f(zm)) / (2 * h);
  }
  if (!J.allFinite()) return {};
  // Dynamic-size eigen solve: set-up code, and one EigenSolver<MatrixXd> instantiation
  // compiles in a fraction of the time of one per fixed size.
  return Eigen::MatrixXd(J).eigenvalues();
}

double fastest_mode_rate(const dynamics::Model& dm, const SteadyPoint& s) {
  const Eigen::VectorXcd modes = attitude_modes(dm, s.x, s.u);
  return modes.size() ? modes.cwiseAbs().maxCoeff() : 0.0;
}

double closed_loop_growth_rate(const LateralModel& lm, const control::HeadingGains& g) {
  // x' = A x + b delta, psi' = c x, I' = e = -psi (commanded heading 0),
  // delta = Kp e + Ki I - Kd c x.
  Eigen::Matrix<double, 6, 6> Acl = Eigen::Matrix<double, 6, 6>::Zero();
  Acl.topLeftCorner<4, 4>() = lm.A - g.kd_s * lm.b * lm.c;
  Acl.block<4, 1>(0, 4) = -g.kp * lm.b;
  Acl.block<4, 1>(0, 5) = g.ki_per_s * lm.b;
  Acl.block<1, 4>(4, 0) = lm.c;
  Acl(5, 4) = -1.0;
  if (!Acl.allFinite()) return std::numeric_limits<double>::infinity();
  return Eigen::MatrixXd(Acl).eigenvalues().real().maxCoeff();
}

bool heading_step_settles(const LateralModel& lm, const control::HeadingParams& p,
                          const control::HeadingGains& g, double rate_rad_s, double period_s) {
  control::HeadingParams hp = p;
  hp.heading_rad = 0;
  hp.dive = g;
  hp.deadband_rad = 0;
  control::HeadingState hs;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  double psi = 30 * kDegToRad, delta = 0, worst_late = 0, last_cmd = 0, late_travel = 0;
  const int sub = std::max(1, static_cast<int>(std::ceil(period_s / 0.05)));
  const double h = period_s / sub;
  const auto f = [&](const Eigen::Vector4d& z, double d) {
    return Eigen::Vector4d(lm.A * z + lm.b * d);
  };
  for (double t = 0; t < 1800.0; t += period_s) {
    const double psi_dot = lm.c * x;
    const double cmd = control::update(hp, hs, psi, psi_dot, actuators::Phase::dive, t);
    if (t >= 1200.0) late_travel += std::abs(cmd - last_cmd);
    last_cmd = cmd;
    for (int i = 0; i < sub; ++i) {
      // Rate-limited actuator, then RK4 on the lateral states with the deflection held.
      delta += std::clamp(cmd - delta, -rate_rad_s * h, rate_rad_s * h);
      const Eigen::Vector4d k1 = f(x, delta), k2 = f(x + 0.5 * h * k1, delta),
                            k3 = f(x + 0.5 * h * k2, delta), k4 = f(x + h * k3, delta);
      const double r1 = lm.c * x;
      x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      const double r2 = lm.c * x;  // a double first: with Boost.Odeint's Eigen algebra in the
                                   // same TU, scalar + 1x1 product would be an Eigen expression
      psi += 0.5 * h * (r1 + r2);
      if (!x.allFinite() || std::abs(psi) > 10.0) return false;
    }
    if (t >= 1200.0) worst_late = std::max(worst_late, std::abs(psi));
  }
  // Settled means the heading and the actuator: a loop unstable only at the controller's
  // sampling rate (a command alternating in sign every tick, from too much derivative for the
  // period) holds the heading to a few thousandths of a degree while the rudder chatters.
  return worst_late < 1.0 * kDegToRad && late_travel < 0.5 * kDegToRad;
}

HeadingDesign design_heading_gains(const LateralModel& lm, const control::HeadingParams& hp,
                                   double rate_rad_s, double period_s) {
  control::Nomoto yaw;
  control::HeadingGains gains;
  // The first-order Nomoto model leaves out the roll and sideslip modes, and pole placement
  // knows no saturation or rate limit: check the gains on the whole lateral model, linear and
  // then with the actuator as it is, and lower the design frequency (by 0.7 at a time) until
  // the loop is stable with a margin (every mode decays at least 5 % as fast as w_n) and a
  // 30 deg heading step settles.
  double w = hp.bandwidth_rad_s;
  std::optional<HeadingDesign> linear_ok;
  for (int k = 0; k < 12; ++k, w *= 0.7) {
    yaw = fit_nomoto(lm, w);
    gains = control::place_poles(yaw, w, hp.damping_ratio);
    // For a craft stable in yaw (T > 0) the derivative never undoes its own damping (a
    // negative Kd K would, where the design asks for less damping than it has). An
    // unstable one (T < 0) needs K Kd < -1 to be stabilized, and keeps the placed value.
    if (yaw.T_s > 0 && gains.kd_s * yaw.K_per_s < 0) gains.kd_s = 0;
    if (closed_loop_growth_rate(lm, gains) < -0.05 * w) {
      if (heading_step_settles(lm, hp, gains, rate_rad_s, period_s)) return {yaw, gains};
      if (!linear_ok) linear_ok = HeadingDesign{yaw, gains};
    }
  }
  // No Nomoto design settles (e.g. a rudder whose roll moment reverses the turn at low
  // frequency in a climb, where the lift banks the other way: the first-order model cannot
  // hold both signs). Search the gains directly on the lateral model: the (Kp, Kd) on a
  // logarithmic grid of both signs that make its slowest closed-loop mode decay fastest,
  // Ki = w_n Kp / 10 as above, then the same step check.
  std::vector<std::pair<double, control::HeadingGains>> stable;
  for (int i = 0; i < 2 * 25; ++i) {
    const double kp = (i < 25 ? 1.0 : -1.0) * std::pow(10.0, -4.0 + 4.0 * (i % 25) / 24.0);
    for (int j = 0; j < 2 * 20 + 1; ++j) {
      const double kd =
          j == 0 ? 0.0
                 : (j <= 20 ? 1.0 : -1.0) * std::pow(10.0, -3.0 + 4.0 * ((j - 1) % 20) / 19.0);
      const control::HeadingGains c{kp, hp.bandwidth_rad_s * kp / 10.0, kd};
      const double rate = closed_loop_growth_rate(lm, c);
      if (rate < 0) stable.emplace_back(rate, c);
    }
  }
  // The fastest continuous-time decay tends to the grid's largest Kd, which the sampled loop
  // may not bear: try the candidates from the fastest down until one settles as flown.
  std::sort(stable.begin(), stable.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < std::min<std::size_t>(stable.size(), 40); ++i)
    if (heading_step_settles(lm, hp, stable[i].second, rate_rad_s, period_s))
      return {control::Nomoto{}, stable[i].second};  // not placed on a Nomoto model
  // Else the first Nomoto design that is stable on the linear model, if any (it converges,
  // slowly); else this phase does not steer rather than steer into a limit cycle (the
  // summary shows zero gains, "steers": false).
  if (linear_ok) return *linear_ok;
  return {yaw, control::HeadingGains{}};
}

control::Nomoto fit_nomoto(const LateralModel& lm, double omega_n) {
  // Least squares on G(jw)(1 + jw T) = K (header), each frequency weighted by 1/|G|:
  //   Re: K + (w Im G) T = Re G,   Im: -(w Re G) T = Im G.
  using C = std::complex<double>;
  constexpr int n = 13;
  Eigen::MatrixXd M(2 * n, 2);
  Eigen::VectorXd y(2 * n);
  const Eigen::MatrixXcd A = lm.A.cast<C>();
  const Eigen::VectorXcd b = lm.b.cast<C>();
  const Eigen::RowVectorXcd c = lm.c.cast<C>();
  for (int k = 0; k < n; ++k) {
    const double w = omega_n * std::pow(10.0, -0.6 + 1.2 * k / (n - 1));
    const Eigen::MatrixXcd S = C(0, w) * Eigen::MatrixXcd::Identity(4, 4) - A;
    const C G = (c * S.partialPivLu().solve(b))(0);
    const double s = std::abs(G) > 0 ? 1.0 / std::abs(G) : 0.0;
    M.row(2 * k) << s, s * w * G.imag();
    y(2 * k) = s * G.real();
    M.row(2 * k + 1) << 0, -s * w * G.real();
    y(2 * k + 1) = s * G.imag();
  }
  const Eigen::Vector2d kt = M.colPivHouseholderQr().solve(y);
  control::Nomoto out;
  if (kt.allFinite()) {
    out.K_per_s = kt(0);
    out.T_s = kt(1);
  }
  return out;
}

}  // namespace glidekit::sim
