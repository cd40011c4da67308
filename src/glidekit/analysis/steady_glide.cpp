#include "glidekit/analysis/steady_glide.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <utility>
#include <vector>

#include "glidekit/core/error.hpp"

namespace glidekit::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAlphaMax = 45.0 * kDegToRad;  // alpha search range +-45 deg
constexpr double kAlphaStep = 0.5 * kDegToRad;
constexpr double kVMin = 1e-6, kVMax = 50.0;  // speed search range, m/s

double wrap_pi(double a) {
  return std::remainder(a, 2.0 * kPi);
}

double deg(double rad) {
  return rad * kRadToDeg;
}

GlideSolution infeasible(std::string reason) {
  GlideSolution g;
  g.feasible = false;
  g.reason = std::move(reason);
  g.speed_m_s = g.horizontal_speed_m_s = g.vertical_speed_m_s = kNaN;
  g.angle_of_attack_rad = g.pitch_rad = g.glide_angle_rad = g.net_mass_kg = kNaN;
  g.engine_volume_m3 = kNaN;
  g.moving_mass_position_m.reset();
  return g;
}

// TOMS 748 (Alefeld, Potra & Shi 1995, via Boost) on a sign-changing bracket, to the last bits.
template <class F>
double refine_root(F f, double a, double b, double fa, double fb) {
  std::uintmax_t iterations = 200;
  const auto tol = [](double x, double y) {
    return std::abs(x - y) <=
           4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), std::abs(y)) +
               1e-300;
  };
  const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iterations);
  return 0.5 * (r.first + r.second);
}

std::vector<double> alpha_grid() {
  std::vector<double> g;
  const int n = static_cast<int>(std::lround(kAlphaMax / kAlphaStep));
  g.reserve(2 * n + 2);
  for (int i = -n; i <= n; ++i) g.push_back(i * kAlphaStep);
  return g;
}

void check_angle(double a, const char* what) {
  if (!std::isfinite(a) || std::abs(a) > 0.5 * kPi + 1e-12)
    throw InputError(
        fmt::format("steady glide: {} must be between -90 and 90 degrees, got {}", what, deg(a)));
}

const char* dir_word(int s) {
  return s > 0 ? "dive" : "climb";
}

}  // namespace

SteadyGlide::SteadyGlide(const vehicle::Vehicle& v, std::shared_ptr<const hydro::HydroModel> model,
                         double rho_kg_m3, double nu_m2_s)
    : v_(v), model_(std::move(model)), rho_(rho_kg_m3), nu_(nu_m2_s) {
  if (!model_) throw InputError("steady glide: no hydrodynamic model");
  if (!(rho_ > 0.0) || !std::isfinite(rho_))
    throw InputError(fmt::format("steady glide: density must be positive, got {}", rho_));
  if (!(nu_ > 0.0) || !std::isfinite(nu_))
    throw InputError(fmt::format("steady glide: viscosity must be positive, got {}", nu_));
  M_A_ = model_->added_mass(rho_);
}

SteadyGlide::Hydro SteadyGlide::hydro_at(double alpha, double V) const {
  // tau_h = forces(nu_r) - C_A(nu_r) nu_r at nu_r = V (cos alpha, 0, sin alpha, 0, 0, 0).
  Vector6 nu = Vector6::Zero();
  nu(0) = V * std::cos(alpha);
  nu(2) = V * std::sin(alpha);
  const Vector6 tau =
      model_->forces(nu, rho_, nu_, hydro::Surfaces{}) - hydro::coriolis_added_mass(M_A_, nu);
  return {tau(0), tau(2), tau(4)};
}

double SteadyGlide::branch_glide_angle(double alpha, double V, int s) const {
  // The hydrodynamic force must point straight up (s = +1, heavy) or down (s = -1, light):
  // theta = atan2(Z, X) + s pi/2, and xi = theta - alpha.
  const Hydro h = hydro_at(alpha, V);
  return wrap_pi(std::atan2(h.Z, h.X) + s * 0.5 * kPi - alpha);
}

std::optional<double> SteadyGlide::alpha_of_shallowest(double V, int s) const {
  // Minimize |xi(alpha)| over the alphas whose glide has the right direction.
  const auto objective = [&](double a) {
    const double xi = branch_glide_angle(a, V, s);
    return (s > 0 ? xi < 0.0 : xi > 0.0) ? std::abs(xi) : 10.0;
  };
  const std::vector<double> grid = alpha_grid();
  std::size_t best = 0;
  double best_value = 10.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double value = objective(grid[i]);
    if (value < best_value) best_value = value, best = i;
  }
  if (best_value >= 10.0) return std::nullopt;
  const double lo = grid[best == 0 ? 0 : best - 1];
  const double hi = grid[std::min(best + 1, grid.size() - 1)];
  const auto r = boost::math::tools::brent_find_minima(objective, lo, hi, 40);
  return r.second <= best_value ? r.first : grid[best];
}

template <class ThetaOf>
std::optional<SteadyGlide::Trim> SteadyGlide::solve_alpha(double V, int s, ThetaOf theta_of,
                                                          std::optional<double> extra,
                                                          std::optional<double> hint) const {
  // Horizontal force balance r(alpha) = X cos(theta) + Z sin(theta) = 0, bracketed on a grid.
  const auto residual = [&](double a) {
    const Hydro h = hydro_at(a, V);
    const double th = theta_of(a);
    return h.X * std::cos(th) + h.Z * std::sin(th);
  };
  const auto trim_at = [&](double a) {
    const Hydro h = hydro_at(a, V);
    const double th = theta_of(a);
    return Trim{a, th, (h.X * std::sin(th) - h.Z * std::cos(th)) / kGravity};
  };
  // Continuation: within one speed iteration the root moves little (not at all when the
  // forces scale with V^2), so a narrow bracket around the previous root is tried first.
  if (hint) {
    for (const double h : {1e-9, 1e-6, 1e-3}) {
      const double a = *hint - h, b = *hint + h;
      const double ra = residual(a), rb = residual(b);
      if ((ra < 0.0) != (rb < 0.0)) {
        const Trim t = trim_at(ra == 0.0 ? a : rb == 0.0 ? b : refine_root(residual, a, b, ra, rb));
        if (s * t.m0 > 0.0) return t;
        break;
      }
    }
  }
  std::vector<double> grid = alpha_grid();
  if (extra && std::abs(*extra) < kAlphaMax) {
    grid.push_back(*extra);
    std::sort(grid.begin(), grid.end());
  }
  std::optional<Trim> best;
  const auto consider = [&](double a) {
    const Trim t = trim_at(a);
    if (s * t.m0 > 0.0 && (!best || std::abs(a) < std::abs(best->alpha))) best = t;
  };
  double ra = residual(grid[0]);
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const double rb = residual(grid[i + 1]);
    if (ra == 0.0) {
      consider(grid[i]);
    } else if ((ra < 0.0) != (rb < 0.0) && rb != 0.0) {
      consider(refine_root(residual, grid[i], grid[i + 1], ra, rb));
    }
    ra = rb;
  }
  if (ra == 0.0) consider(grid.back());
  return best;
}

std::optional<SteadyGlide::Trim> SteadyGlide::trim_fixed_xi(double V, double xi, int s,
                                                            std::optional<double> hint) const {
  const auto theta_of = [xi](double a) { return xi + a; };
  if (auto t = solve_alpha(V, s, theta_of, std::nullopt, hint)) return t;
  // Near the shallowest glide both roots lie within one grid cell around its alpha.
  const std::optional<double> a_star = alpha_of_shallowest(V, s);
  if (!a_star) return std::nullopt;
  return solve_alpha(V, s, theta_of, a_star, std::nullopt);
}

std::optional<SteadyGlide::Trim> SteadyGlide::trim_fixed_theta(double V, double theta, int s,
                                                               std::optional<double> hint) const {
  return solve_alpha(
      V, s, [theta](double) { return theta; }, std::nullopt, hint);
}

template <class Inner>
std::optional<std::pair<double, SteadyGlide::Trim>> SteadyGlide::solve_speed(double m0,
                                                                             Inner inner) const {
  // k(V) = |m0(V)| - |m0| increases with V; bracket from the V^2 estimate, then TOMS 748.
  const int s = m0 > 0.0 ? 1 : -1;
  std::optional<double> hint;  // the last root found, for continuation
  const auto trim = [&](double V) {
    const std::optional<Trim> t = inner(V, hint);
    if (t) hint = t->alpha;
    return t;
  };
  const auto k = [&](double V) -> std::optional<double> {
    const std::optional<Trim> t = trim(V);
    if (!t) return std::nullopt;
    return s * (t->m0 - m0);
  };
  double V0 = 0.0;
  for (const double Vt : {1.0, 0.3, 3.0, 0.1, 10.0}) {
    if (const std::optional<Trim> t = trim(Vt)) {
      V0 = Vt * std::sqrt(m0 / t->m0);
      break;
    }
  }
  if (!(V0 > 0.0) || !std::isfinite(V0)) return std::nullopt;
  V0 = std::clamp(V0, kVMin, kVMax);
  double lo = V0 / 1.2, hi = V0 * 1.2;
  std::optional<double> klo = k(lo), khi = k(hi);
  for (int i = 0; i < 200 && klo && *klo > 0.0 && lo > kVMin; ++i) {
    hi = lo, khi = klo;
    lo = std::max(lo / 1.5, kVMin);
    klo = k(lo);
  }
  for (int i = 0; i < 200 && khi && *khi < 0.0 && hi < kVMax; ++i) {
    lo = hi, klo = khi;
    hi = std::min(hi * 1.5, kVMax);
    khi = k(hi);
  }
  if (!klo || !khi || *klo > 0.0 || *khi < 0.0) return std::nullopt;
  double V = lo;
  if (*klo == 0.0) {
    V = lo;
  } else if (*khi == 0.0) {
    V = hi;
  } else {
    const auto f = [&](double x) {
      const std::optional<double> kx = k(x);
      return kx ? *kx : std::numeric_limits<double>::quiet_NaN();
    };
    try {
      V = refine_root(f, lo, hi, *klo, *khi);
    } catch (const std::exception&) {  // an inner solve failed inside the bracket
      return std::nullopt;
    }
  }
  const std::optional<Trim> t = trim(V);
  if (!t) return std::nullopt;
  return std::make_pair(V, *t);
}

GlideSolution SteadyGlide::finish(double V, const Trim& t) const {
  GlideSolution g;
  g.feasible = true;
  g.speed_m_s = V;
  g.angle_of_attack_rad = t.alpha;
  g.pitch_rad = t.theta;
  g.glide_angle_rad = t.theta - t.alpha;
  g.net_mass_kg = t.m0;
  g.horizontal_speed_m_s = V * std::cos(g.glide_angle_rad);
  g.vertical_speed_m_s = V * std::sin(g.glide_angle_rad);
  const double m = v_.mass_kg();
  const double dV = (m - t.m0) / rho_ - v_.displaced_volume_m3;
  g.engine_volume_m3 = dV;
  const vehicle::MovingMass& mm = v_.moving_mass;
  if (!(mm.mass_kg > 0.0)) return g;
  // Pitch trim (header): M + M_gb(theta, x) = 0, linear in the moving-mass position x.
  const double M_h = hydro_at(t.alpha, V).M;
  const double ct = std::cos(t.theta), st = std::sin(t.theta);
  const Vector3& r_b = v_.r_b_m;
  const Vector3& r_e = v_.buoyancy_engine.r_m;
  const double M_b =
      rho_ * kGravity *
      (v_.displaced_volume_m3 * (r_b.x() * ct + r_b.z() * st) + dV * (r_e.x() * ct + r_e.z() * st));
  const auto moment = [&](double x) {
    const Vector3 r_g = vehicle::center_of_gravity(v_, vehicle::moving_mass_position(mm, x, 0.0));
    return M_h + M_b - m * kGravity * (r_g.x() * ct + r_g.z() * st);
  };
  const double M0 = moment(0.0);
  const double slope = moment(1.0) - M0;
  if (std::abs(slope) <= 1e-12 * m * kGravity)
    return infeasible(fmt::format(
        "the moving mass cannot trim the pitching moment at pitch {:.2f} deg", deg(t.theta)));
  const double x = -M0 / slope;
  const double tol = 1e-12 * std::max(1.0, std::abs(x));
  if (x < mm.x_min_m - tol || x > mm.x_max_m + tol)
    return infeasible(fmt::format(
        "the glide (speed {:.4g} m/s, glide angle {:.2f} deg, pitch {:.2f} deg) needs the moving "
        "mass at x = {:.4f} m, outside its travel [{:.4f}, {:.4f}] m",
        V, deg(g.glide_angle_rad), deg(t.theta), x, mm.x_min_m, mm.x_max_m));
  g.moving_mass_position_m = x;
  return g;
}

GlideSolution SteadyGlide::from_speed_and_glide_angle(double V, double xi) const {
  if (!(V > 0.0) || !std::isfinite(V))
    throw InputError(fmt::format("steady glide: speed must be a positive number, got {}", V));
  check_angle(xi, "the glide angle");
  if (xi == 0.0) return infeasible("a level glide (glide angle 0) needs thrust");
  const int s = xi < 0.0 ? 1 : -1;
  if (const std::optional<Trim> t = trim_fixed_xi(V, xi, s, std::nullopt)) return finish(V, *t);
  const ShallowestGlide sh = shallowest_glide(s > 0 ? Direction::Dive : Direction::Climb, V);
  if (sh.feasible)
    return infeasible(fmt::format(
        "no steady {} at glide angle {:.2f} deg: the shallowest steady {} is {:.2f} deg",
        dir_word(s), deg(xi), dir_word(s), deg(sh.glide_angle_rad)));
  return infeasible(
      fmt::format("no steady {} at glide angle {:.2f} deg: {}", dir_word(s), deg(xi), sh.reason));
}

GlideSolution SteadyGlide::from_net_mass_and_glide_angle(double m0, double xi) const {
  check_angle(xi, "the glide angle");
  if (!std::isfinite(m0)) throw InputError("steady glide: the net mass must be finite");
  if (m0 == 0.0) return infeasible("a neutrally buoyant glider (net mass 0) has no steady glide");
  if (xi == 0.0) return infeasible("a level glide (glide angle 0) needs thrust");
  const int s = m0 > 0.0 ? 1 : -1;
  if ((xi < 0.0) != (s > 0))
    return infeasible(
        fmt::format("a {} glider (net mass {:.4g} kg) cannot {} (glide angle {:.2f} deg)",
                    s > 0 ? "heavy" : "light", m0, s > 0 ? "climb" : "dive", deg(xi)));
  const auto sol = solve_speed(
      m0, [&](double V, std::optional<double> h) { return trim_fixed_xi(V, xi, s, h); });
  if (sol) return finish(sol->first, sol->second);
  const ShallowestGlide sh = shallowest_glide(s > 0 ? Direction::Dive : Direction::Climb);
  if (sh.feasible && std::abs(xi) < std::abs(sh.glide_angle_rad))
    return infeasible(fmt::format(
        "no steady {} at glide angle {:.2f} deg: the shallowest steady {} is {:.2f} deg",
        dir_word(s), deg(xi), dir_word(s), deg(sh.glide_angle_rad)));
  return infeasible(
      fmt::format("no steady {} with net mass {:.4g} kg at glide angle {:.2f} deg "
                  "for speeds up to {} m/s",
                  dir_word(s), m0, deg(xi), kVMax));
}

GlideSolution SteadyGlide::from_net_mass_and_pitch(double m0, double theta) const {
  check_angle(theta, "the pitch");
  if (!std::isfinite(m0)) throw InputError("steady glide: the net mass must be finite");
  if (m0 == 0.0) return infeasible("a neutrally buoyant glider (net mass 0) has no steady glide");
  const int s = m0 > 0.0 ? 1 : -1;
  const auto sol = solve_speed(
      m0, [&](double V, std::optional<double> h) { return trim_fixed_theta(V, theta, s, h); });
  if (sol) return finish(sol->first, sol->second);
  return infeasible(
      fmt::format("no steady {} with net mass {:.4g} kg at pitch {:.2f} deg "
                  "(angle of attack within +-{:.0f} deg, speed up to {} m/s)",
                  dir_word(s), m0, deg(theta), deg(kAlphaMax), kVMax));
}

ShallowestGlide SteadyGlide::shallowest_glide(Direction dir, double V) const {
  const int s = dir == Direction::Dive ? 1 : -1;
  ShallowestGlide r;
  const std::optional<double> a = alpha_of_shallowest(V, s);
  if (!a) {
    r.reason = fmt::format("no angle of attack within +-{:.0f} deg gives a steady {}",
                           deg(kAlphaMax), dir_word(s));
    r.glide_angle_rad = r.angle_of_attack_rad = kNaN;
    return r;
  }
  r.feasible = true;
  r.angle_of_attack_rad = *a;
  r.glide_angle_rad = branch_glide_angle(*a, V, s);
  return r;
}

GlideSolution SteadyGlide::max_horizontal_speed(double m0) const {
  if (!std::isfinite(m0)) throw InputError("steady glide: the net mass must be finite");
  if (m0 == 0.0) return infeasible("a neutrally buoyant glider (net mass 0) has no steady glide");
  const int s = m0 > 0.0 ? 1 : -1;
  const ShallowestGlide sh = shallowest_glide(s > 0 ? Direction::Dive : Direction::Climb);
  if (!sh.feasible) return infeasible(sh.reason);
  // Glide angles from the shallowest to 89.5 deg, signed by direction (s = +1: xi < 0).
  const double xi_lo = std::abs(sh.glide_angle_rad) + 1e-9, xi_hi = 89.5 * kDegToRad;
  const auto speed_h = [&](double abs_xi) -> double {
    const auto sol = solve_speed(
        m0, [&](double V, std::optional<double> h) { return trim_fixed_xi(V, -s * abs_xi, s, h); });
    return sol ? sol->first * std::cos(abs_xi) : 0.0;
  };
  std::vector<double> grid;
  for (double x = xi_lo; x < xi_hi; x += 2.0 * kDegToRad) grid.push_back(x);
  grid.push_back(xi_hi);
  std::size_t best = 0;
  double best_value = -1.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double value = speed_h(grid[i]);
    if (value > best_value) best_value = value, best = i;
  }
  if (!(best_value > 0.0))
    return infeasible(fmt::format("no steady {} with net mass {:.4g} kg", dir_word(s), m0));
  const double lo = grid[best == 0 ? 0 : best - 1];
  const double hi = grid[std::min(best + 1, grid.size() - 1)];
  const auto r =
      boost::math::tools::brent_find_minima([&](double x) { return -speed_h(x); }, lo, hi, 40);
  const double abs_xi = -r.second >= best_value ? r.first : grid[best];
  return from_net_mass_and_glide_angle(m0, -s * abs_xi);
}

}  // namespace glidekit::analysis
