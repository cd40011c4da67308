// Flight-model calibration (see calibration.hpp for the models and their sources).
#include "glidekit/calibration/calibration.hpp"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "glidekit/core/error.hpp"

namespace glidekit::calibration {

namespace {

constexpr double kPi = std::numbers::pi;

// Internal (scaled) parameter x of each fit key: SI value = x * scale; the scales make every
// x of order 1-100, which keeps the finite differences and the trust region well conditioned.
struct KeySpec {
  FitKey names;
  double scale;
  double lower;  // lower bound of x (physical: positive), -inf for none
};

const std::vector<KeySpec>& specs() {
  static const std::vector<KeySpec> s = {
      {{"hull.displaced_volume_m3", "Vg", "m3"}, 1e-3, 1e-3},
      {{"mass_kg", "mg", "kg"}, 1.0, 1e-3},
      {{"hull.compressibility_per_dbar", "eps", "1/dbar"}, 1e-10, 0.0},
      {{"hydro.K_D0", "Cd0", "kg/m"}, 1.0, 1e-4},
      {{"hydro.K_D", "Cd1", "kg/m/rad2"}, 1.0, 0.0},
      {{"hydro.K_L", "a", "kg/m/rad"}, 1.0, 1e-2},
  };
  return s;
}

double& si_slot(FlightParams& p, std::size_t k) {
  switch (k) {
    case 0:
      return p.volume_m3;
    case 1:
      return p.mass_kg;
    case 2:
      return p.eps_per_pa;
    case 3:
      return p.Cd0;
    case 4:
      return p.Cd1;
    default:
      return p.lift_slope;
  }
}

void set_scaled(FlightParams& p, const std::vector<double>& x,
                const std::vector<std::size_t>& keys) {
  for (std::size_t j = 0; j < keys.size(); ++j) si_slot(p, keys[j]) = x[j] * specs()[keys[j]].scale;
}

// Factor from the SI model value of key k to its vehicle-key value.
double key_factor(const FlightParams& p, std::size_t k, double rho_ref) {
  switch (k) {
    case 2:
      return 1e4;  // per Pa -> per dbar
    case 3:
    case 4:
    case 5:
      return 0.5 * rho_ref * p.area_m2;  // C -> K = 1/2 rho_ref S C
    default:
      return 1.0;
  }
}

// Smallest positive root of f(a) = A a tan(T + a) - (C0 + C1 a^2), T = |pitch| > 0: scan for
// the first sign change, then bisection-safeguarded Newton to machine precision (the fit's
// finite differences need a smooth root).
double attack_angle(double T, double A, double C0, double C1) {
  const auto f = [&](double a) { return A * a * std::tan(T + a) - (C0 + C1 * a * a); };
  const double top = 0.5 * kPi - T;
  double lo = 0.0, hi = 0.0;
  const double step = 0.02;
  for (double a = step;; a += step) {
    if (a >= top) {
      hi = top * (1.0 - 1e-12);
      break;
    }
    if (f(a) > 0.0) {
      hi = a;
      break;
    }
    lo = a;
  }
  double a = 0.5 * (lo + hi);
  for (int it = 0; it < 60; ++it) {
    const double fa = f(a);
    if (fa > 0.0)
      hi = a;
    else
      lo = a;
    const double c = std::cos(T + a);
    const double d = A * std::tan(T + a) + A * a / (c * c) - 2.0 * C1 * a;
    double next = a - fa / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - a) < 1e-15) return next;
    a = next;
  }
  return a;
}

// Net buoyancy, N, up positive [M19 eq. 1].
double net_buoyancy(const FlightParams& p, double bd, double rho, double pressure) {
  return kGravity * (rho * (p.volume_m3 * (1.0 - p.eps_per_pa * pressure) + bd) - p.mass_kg);
}

struct Accel {
  double du, dw;
};
// Body-frame accelerations of the dynamic model (calibration.hpp).
inline Accel accel(const FlightParams& p, double u, double w, double Fn, double sth, double cth,
                   double rho, double m1, double m3) {
  const double U2 = u * u + w * w;
  const double al = std::atan2(w, u);
  const double q = 0.5 * rho * p.area_m2 * U2;
  const double L = q * p.lift_slope * al;
  const double D = q * (p.Cd0 + p.Cd1 * al * al);
  const double ca = std::cos(al), sa = std::sin(al);
  return {(Fn * sth - D * ca + L * sa) / m1, (-Fn * cth - D * sa - L * ca) / m3};
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

FlightParams flight_params(const vehicle::Vehicle& v, const hydro::LiftDragParams& h) {
  FlightParams p;
  p.mass_kg = v.mass_kg();
  p.volume_m3 = v.displaced_volume_m3;
  p.eps_per_pa = v.hull_compressibility_per_dbar * 1e-4;  // 1 dbar = 1e4 Pa
  const double k = 0.5 * h.rho_ref_kg_m3 * p.area_m2;
  p.Cd0 = h.K_D0 / k;
  p.Cd1 = h.K_D / k;
  p.lift_slope = h.K_L / k;
  return p;
}

const std::vector<FitKey>& fit_keys() {
  static const std::vector<FitKey> k = [] {
    std::vector<FitKey> out;
    for (const auto& s : specs()) out.push_back(s.names);
    return out;
  }();
  return k;
}

std::size_t fit_key_index(const std::string& name) {
  const auto& k = fit_keys();
  for (std::size_t i = 0; i < k.size(); ++i)
    if (k[i].key == name || k[i].alias == name) return i;
  std::string list;
  for (const auto& x : k)
    list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", x.key, x.alias);
  throw InputError(
      fmt::format("--fit: unknown key '{}'; the keys that can be fitted are {}", name, list));
}

double key_value(const FlightParams& p, std::size_t k, double rho_ref) {
  FlightParams q = p;
  return si_slot(q, k) * key_factor(p, k, rho_ref);
}

SampleFlight steady_sample(const FlightParams& p, double pitch, double bd, double rho,
                           double pressure) {
  const double Fn = net_buoyancy(p, bd, rho, pressure);
  const double T = std::abs(pitch);
  if (!(Fn * pitch > 0.0) || T >= 0.5 * kPi) return {};
  const double a = attack_angle(T, p.lift_slope, p.Cd0, p.Cd1);
  const double gamma = T + a;  // glide angle below/above the horizontal
  const double cd = p.Cd0 + p.Cd1 * a * a;
  const double U = std::sqrt(2.0 * std::abs(Fn) * std::sin(gamma) / (rho * p.area_m2 * cd));
  const double down = pitch < 0.0 ? 1.0 : -1.0;
  return {U, down * U * std::sin(gamma)};
}

ModelSeries simulate(Model m, const FlightParams& p, const FlightRecord& r) {
  const std::size_t n = r.size();
  ModelSeries s;
  s.depth_rate_m_s.resize(n);
  s.speed_m_s.resize(n);
  if (m == Model::steady) {
    for (std::size_t i = 0; i < n; ++i) {
      const SampleFlight f = steady_sample(p, r.pitch_rad[i], r.buoyancy_drive_m3[i],
                                           r.density_kg_m3[i], r.pressure_pa[i]);
      s.depth_rate_m_s[i] = f.depth_rate_m_s;
      s.speed_m_s[i] = f.speed_m_s;
    }
    return s;
  }
  if (n == 0) return s;
  const double m1 = p.mass_kg * (1.0 + kAddedMassAlong);
  const double m3 = p.mass_kg * (1.0 + kAddedMassAcross);
  // Initial state: the steady glide of the first sample (alpha > 0 diving, < 0 climbing).
  double u = 0.0, w = 0.0;
  {
    const SampleFlight f = steady_sample(p, r.pitch_rad[0], r.buoyancy_drive_m3[0],
                                         r.density_kg_m3[0], r.pressure_pa[0]);
    if (f.speed_m_s > 0.0) {
      const double T = std::abs(r.pitch_rad[0]);
      const double gamma = std::asin(std::min(1.0, std::abs(f.depth_rate_m_s) / f.speed_m_s));
      const double al = (r.pitch_rad[0] < 0.0 ? 1.0 : -1.0) * (gamma - T);
      u = f.speed_m_s * std::cos(al);
      w = f.speed_m_s * std::sin(al);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double sth = std::sin(r.pitch_rad[i]), cth = std::cos(r.pitch_rad[i]);
    s.depth_rate_m_s[i] = -u * sth + w * cth;
    s.speed_m_s[i] = std::hypot(u, w);
    if (i + 1 == n) break;
    const double rho = r.density_kg_m3[i];
    const double Fn = net_buoyancy(p, r.buoyancy_drive_m3[i], rho, r.pressure_pa[i]);
    const double dt = r.time_s[i + 1] - r.time_s[i];
    const int k = std::max(1, static_cast<int>(std::ceil(dt / kDynamicMaxStepS)));
    const double h = dt / k;
    for (int j = 0; j < k; ++j) {  // classical RK4
      const Accel a1 = accel(p, u, w, Fn, sth, cth, rho, m1, m3);
      const Accel a2 =
          accel(p, u + 0.5 * h * a1.du, w + 0.5 * h * a1.dw, Fn, sth, cth, rho, m1, m3);
      const Accel a3 =
          accel(p, u + 0.5 * h * a2.du, w + 0.5 * h * a2.dw, Fn, sth, cth, rho, m1, m3);
      const Accel a4 = accel(p, u + h * a3.du, w + h * a3.dw, Fn, sth, cth, rho, m1, m3);
      u += h / 6.0 * (a1.du + 2.0 * a2.du + 2.0 * a3.du + a4.du);
      w += h / 6.0 * (a1.dw + 2.0 * a2.dw + 2.0 * a3.dw + a4.dw);
    }
  }
  return s;
}

std::vector<double> depth_m(const FlightRecord& r) {
  const double rho = mean(r.density_kg_m3);
  std::vector<double> z(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) z[i] = r.pressure_pa[i] / (rho * kGravity);
  return z;
}

std::vector<double> measured_depth_rate(const FlightRecord& r) {
  const std::vector<double> z = depth_m(r);
  const std::size_t n = z.size();
  std::vector<double> w(n, 0.0);
  if (n < 2) return w;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    w[i] = (z[b] - z[a]) / (r.time_s[b] - r.time_s[a]);
  }
  return w;
}

std::vector<double> running_mean(const std::vector<double>& x, int n) {
  const std::ptrdiff_t half = n / 2, size = static_cast<std::ptrdiff_t>(x.size());
  std::vector<double> out(x.size());
  for (std::ptrdiff_t i = 0; i < size; ++i) {
    const std::ptrdiff_t a = std::max<std::ptrdiff_t>(0, i - half);
    const std::ptrdiff_t b = std::min<std::ptrdiff_t>(size - 1, i + half);
    double s = 0.0;
    for (std::ptrdiff_t j = a; j <= b; ++j) s += x[j];
    out[i] = s / static_cast<double>(b - a + 1);
  }
  return out;
}

std::vector<char> mask(const FlightRecord& r, const MaskOptions& o) {
  const std::vector<double> z = depth_m(r);
  std::vector<char> used(r.size(), 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double th = r.pitch_rad[i];
    used[i] = z[i] >= o.min_depth_m && z[i] <= o.max_depth_m &&
              std::abs(th) >= o.min_abs_pitch_rad && th * r.buoyancy_drive_m3[i] > 0.0;
  }
  return used;
}

std::vector<int> dive_index(const FlightRecord& r) {
  std::vector<int> d(r.size(), 0);
  int k = 0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (r.buoyancy_drive_m3[i - 1] >= 0.0 && r.buoyancy_drive_m3[i] < 0.0) ++k;
    d[i] = k;
  }
  return d;
}

namespace {

// The modelled depth rate and its derivatives with respect to each scaled parameter, for the
// parameters Ceres has just written into `x` (an EvaluationCallback runs before every
// evaluation of the residuals, with the parameter memory up to date).
class SeriesCache final : public ceres::EvaluationCallback {
 public:
  SeriesCache(const FlightRecord& r, Model m, FlightParams base, std::vector<std::size_t> keys,
              std::vector<double>& x)
      : r_(r), m_(m), base_(base), keys_(std::move(keys)), x_(x), d_(keys_.size()) {}

  void PrepareForEvaluation(bool jacobians, bool new_point) override {
    if (new_point || !have_value_) {
      w_ = series(x_).depth_rate_m_s;
      have_value_ = true;
      have_jacobian_ = false;
    }
    if (jacobians && !have_jacobian_) {
      for (std::size_t k = 0; k < keys_.size(); ++k) {  // central differences
        const double h = 1e-6 * std::max(1.0, std::abs(x_[k]));
        std::vector<double> xp = x_, xm = x_;
        xp[k] += h;
        xm[k] -= h;
        const std::vector<double> wp = series(xp).depth_rate_m_s;
        const std::vector<double> wm = series(xm).depth_rate_m_s;
        d_[k].resize(wp.size());
        for (std::size_t i = 0; i < wp.size(); ++i) d_[k][i] = (wp[i] - wm[i]) / (2.0 * h);
      }
      have_jacobian_ = true;
    }
  }

  ModelSeries series(const std::vector<double>& x) const {
    FlightParams p = base_;
    set_scaled(p, x, keys_);
    return simulate(m_, p, r_);
  }
  double value(std::size_t i) const { return w_[i]; }
  double derivative(std::size_t k, std::size_t i) const { return d_[k][i]; }

 private:
  const FlightRecord& r_;
  Model m_;
  FlightParams base_;
  std::vector<std::size_t> keys_;
  std::vector<double>& x_;
  std::vector<double> w_;
  std::vector<std::vector<double>> d_;
  bool have_value_ = false, have_jacobian_ = false;
};

class SampleResidual final : public ceres::CostFunction {
 public:
  SampleResidual(const SeriesCache& c, std::size_t i, double target, std::size_t n_params)
      : c_(c), i_(i), target_(target) {
    set_num_residuals(1);
    for (std::size_t k = 0; k < n_params; ++k) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** jacobians) const override {
    residuals[0] = c_.value(i_) - target_;
    if (!std::isfinite(residuals[0])) return false;
    if (jacobians)
      for (std::size_t k = 0; k < parameter_block_sizes().size(); ++k)
        if (jacobians[k]) jacobians[k][0] = c_.derivative(k, i_);
    return true;
  }

 private:
  const SeriesCache& c_;
  std::size_t i_;
  double target_;
};

}  // namespace

namespace {

// Too few dives with at least 10 used samples: InputError (fit() and evaluate()).
void check_dives(const FlightRecord& r, const std::vector<char>& used, const FitOptions& o) {
  const std::vector<int> dive = dive_index(r);
  std::vector<int> per_dive(static_cast<std::size_t>(dive.empty() ? 0 : dive.back() + 1), 0);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (used[i]) ++per_dive[static_cast<std::size_t>(dive[i])];
  const int n_dives = static_cast<int>(
      std::count_if(per_dive.begin(), per_dive.end(), [](int c) { return c >= 10; }));
  if (n_dives < o.min_dives)
    throw InputError(fmt::format(
        "{}: too few dives to calibrate: {} dive(s) with at least 10 usable samples (depth "
        "{:g}-{:g} m, |pitch| >= {:.3g} rad, pitch and buoyancy drive of one sign), {} needed",
        r.source, n_dives, o.mask.min_depth_m, o.mask.max_depth_m, o.mask.min_abs_pitch_rad,
        o.min_dives));
}

}  // namespace

Scores score(const FlightRecord& r, const std::vector<char>& used, const ModelSeries& model,
             const std::vector<double>& measured, const std::vector<double>& smoothed) {
  Scores out;
  const std::vector<int> dive = dive_index(r);
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (used[i]) idx.push_back(i);
  std::vector<int> per_dive(static_cast<std::size_t>(dive.empty() ? 0 : dive.back() + 1), 0);
  for (std::size_t i : idx) ++per_dive[static_cast<std::size_t>(dive[i])];
  out.samples_used = static_cast<int>(idx.size());
  if (idx.empty()) return out;
  double s_raw = 0, s_sm = 0, b_raw = 0, s_u = 0, b_u = 0;
  for (std::size_t i : idx) {
    const double e = model.depth_rate_m_s[i] - measured[i];
    const double es = model.depth_rate_m_s[i] - smoothed[i];
    s_raw += e * e;
    b_raw += e;
    s_sm += es * es;
    if (r.has_speed[i]) {
      const double eu = model.speed_m_s[i] - r.speed_m_s[i];
      s_u += eu * eu;
      b_u += eu;
      ++out.speed_samples;
    }
  }
  const double n = static_cast<double>(idx.size());
  out.depth_rate_rms_m_s = std::sqrt(s_raw / n);
  out.depth_rate_bias_m_s = b_raw / n;
  out.depth_rate_rms_smoothed_m_s = std::sqrt(s_sm / n);
  if (out.speed_samples > 0) {
    out.speed_rms_m_s = std::sqrt(s_u / out.speed_samples);
    out.speed_bias_m_s = b_u / out.speed_samples;
  }
  for (std::size_t d = 0; d < per_dive.size(); ++d) {
    if (per_dive[d] == 0) continue;
    DiveResidual dr;
    dr.dive = static_cast<int>(d);
    double s = 0, b = 0, ss = 0;
    bool first = true;
    for (std::size_t i : idx) {
      if (dive[i] != static_cast<int>(d)) continue;
      if (first) dr.start_time_s = r.time_s[i];
      first = false;
      dr.end_time_s = r.time_s[i];
      const double e = model.depth_rate_m_s[i] - measured[i];
      const double es = model.depth_rate_m_s[i] - smoothed[i];
      s += e * e;
      b += e;
      ss += es * es;
      ++dr.samples_used;
      if (r.has_speed[i]) {
        const double eu = model.speed_m_s[i] - r.speed_m_s[i];
        dr.speed_rms_m_s += eu * eu;
        dr.speed_bias_m_s += eu;
        ++dr.speed_samples;
      }
    }
    if (dr.speed_samples > 0) {
      // The screen: sums of squares and of residuals before they become RMS and bias.
      std::vector<double> excess;
      excess.reserve(static_cast<std::size_t>(dr.speed_samples));
      for (std::size_t i : idx)
        if (dive[i] == static_cast<int>(d) && r.has_speed[i] && r.speed_m_s[i] > 0)
          excess.push_back(std::asin(std::min(1.0, std::abs(smoothed[i]) / r.speed_m_s[i])) -
                           std::abs(r.pitch_rad[i]));
      if (!excess.empty()) {
        const auto mid = excess.begin() + static_cast<std::ptrdiff_t>(excess.size() / 2);
        std::nth_element(excess.begin(), mid, excess.end());
        dr.adcp_excess_glide_rad = *mid;
        dr.adcp_consistent = *mid <= kAdcpConsistencyRad;
      }
      if (dr.adcp_consistent) {
        out.speed_samples_consistent += dr.speed_samples;
        out.speed_rms_consistent_m_s += dr.speed_rms_m_s;  // a sum of squares until the end
        out.speed_bias_consistent_m_s += dr.speed_bias_m_s;
      }
      dr.speed_rms_m_s = std::sqrt(dr.speed_rms_m_s / dr.speed_samples);
      dr.speed_bias_m_s /= dr.speed_samples;
    }
    dr.depth_rate_rms_m_s = std::sqrt(s / dr.samples_used);
    dr.depth_rate_bias_m_s = b / dr.samples_used;
    dr.depth_rate_rms_smoothed_m_s = std::sqrt(ss / dr.samples_used);
    out.dives.push_back(dr);
  }
  if (out.speed_samples_consistent > 0) {
    out.speed_rms_consistent_m_s =
        std::sqrt(out.speed_rms_consistent_m_s / out.speed_samples_consistent);
    out.speed_bias_consistent_m_s /= out.speed_samples_consistent;
  }
  return out;
}

FitResult evaluate(const FlightRecord& r, const FlightParams& p, const FitOptions& o) {
  FitResult out;
  out.used = mask(r, o.mask);
  out.measured_depth_rate_m_s = measured_depth_rate(r);
  out.smoothed_depth_rate_m_s = running_mean(out.measured_depth_rate_m_s, kSmoothingSamples);
  check_dives(r, out.used, o);
  out.params = p;
  out.model = simulate(o.model, p, r);
  static_cast<Scores&>(out) =
      score(r, out.used, out.model, out.measured_depth_rate_m_s, out.smoothed_depth_rate_m_s);
  out.solver_report = "no fit (--fit none)";
  return out;
}

FitResult fit(const FlightRecord& r, const FlightParams& initial, double rho_ref,
              const FitOptions& o) {
  std::vector<std::size_t> keys = o.keys;
  if (keys.empty()) keys = {0, 3, 2};  // V_g, C_d0, eps: gliderflight's default set
  for (std::size_t a = 0; a < keys.size(); ++a)
    for (std::size_t b = a + 1; b < keys.size(); ++b)
      if (keys[a] == keys[b])
        throw InputError(fmt::format("--fit: '{}' is named twice", fit_keys()[keys[a]].key));
  if (std::find(keys.begin(), keys.end(), 0) != keys.end() &&
      std::find(keys.begin(), keys.end(), 1) != keys.end())
    throw InputError(
        "--fit: fit either the volume (Vg) or the mass (mg), not both: only the net buoyancy "
        "g (rho V_g - m_g) enters the depth rate, so the two cannot be told apart");

  FitResult out;
  out.used = mask(r, o.mask);
  out.measured_depth_rate_m_s = measured_depth_rate(r);
  out.smoothed_depth_rate_m_s = running_mean(out.measured_depth_rate_m_s, kSmoothingSamples);
  check_dives(r, out.used, o);
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (out.used[i]) idx.push_back(i);
  if (idx.size() < 10 * keys.size())
    throw InputError(fmt::format("{}: {} usable samples are too few to fit {} parameters", r.source,
                                 idx.size(), keys.size()));

  std::vector<double> x(keys.size());
  for (std::size_t j = 0; j < keys.size(); ++j) {
    FlightParams q = initial;
    x[j] = si_slot(q, keys[j]) / specs()[keys[j]].scale;
  }
  SeriesCache cache(r, o.model, initial, keys, x);
  ceres::Problem::Options po;
  po.evaluation_callback = &cache;
  ceres::Problem problem(po);
  std::vector<double*> blocks;
  for (double& v : x) blocks.push_back(&v);
  for (std::size_t i : idx)
    problem.AddResidualBlock(
        new SampleResidual(cache, i, out.smoothed_depth_rate_m_s[i], keys.size()),
        new ceres::HuberLoss(o.huber_scale_m_s), blocks);
  for (std::size_t j = 0; j < keys.size(); ++j)
    if (std::isfinite(specs()[keys[j]].lower))
      problem.SetParameterLowerBound(&x[j], 0, specs()[keys[j]].lower);

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.iterations = summary.iterations.empty() ? 0 : static_cast<int>(summary.iterations.size()) - 1;
  out.solver_report = summary.BriefReport();
  if (summary.termination_type != ceres::CONVERGENCE)
    throw RunError(fmt::format(
        "{}: the {} fit did not converge after {} iterations: {} (try fewer --fit keys, a "
        "vehicle closer to the glider, or a different --depth-range-m)",
        r.source, o.model == Model::steady ? "steady" : "dynamic", out.iterations,
        summary.message));

  // Covariance at the solution: refresh the cache there first (the last evaluation may have
  // been a rejected step).
  cache.PrepareForEvaluation(true, true);
  const std::size_t nk = keys.size();
  std::vector<double> var(nk, 0.0);
  {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    co.num_threads = 1;
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (double* b : blocks) pairs.emplace_back(b, b);
    if (!cov.Compute(pairs, &problem))
      throw RunError(fmt::format(
          "{}: the fit converged but its covariance is singular: the fitted keys cannot be "
          "told apart by this record",
          r.source));
    double ss = 0.0;
    for (std::size_t i : idx) {
      const double e = cache.value(i) - out.smoothed_depth_rate_m_s[i];
      ss += e * e;
    }
    const double s2 = ss / static_cast<double>(idx.size() - nk);
    for (std::size_t j = 0; j < nk; ++j) {
      double c = 0.0;
      cov.GetCovarianceBlock(blocks[j], blocks[j], &c);
      var[j] = c * s2;
    }
  }

  out.params = initial;
  set_scaled(out.params, x, keys);
  for (std::size_t j = 0; j < nk; ++j) {
    const std::size_t k = keys[j];
    FittedParameter fp;
    fp.key = specs()[k].names.key;
    fp.alias = specs()[k].names.alias;
    fp.unit = specs()[k].names.unit;
    fp.value = key_value(out.params, k, rho_ref);
    fp.initial = key_value(initial, k, rho_ref);
    fp.standard_error =
        std::sqrt(std::max(0.0, var[j])) * specs()[k].scale * key_factor(out.params, k, rho_ref);
    const double lower = specs()[k].lower;
    fp.at_lower_bound =
        std::isfinite(lower) && x[j] - lower <= 1e-9 * std::max(1.0, std::abs(lower));
    if (!std::isfinite(fp.value) || !std::isfinite(fp.standard_error))
      throw RunError(fmt::format("{}: the fit gave a non-finite {}", r.source, fp.key));
    out.parameters.push_back(fp);
  }

  out.model = simulate(o.model, out.params, r);
  static_cast<Scores&>(out) =
      score(r, out.used, out.model, out.measured_depth_rate_m_s, out.smoothed_depth_rate_m_s);
  return out;
}

}  // namespace glidekit::calibration
