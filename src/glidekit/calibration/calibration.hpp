// Flight-model calibration: fit a glider's vertical-plane flight model to a recorded flight
// (`glidekit calibrate`). No file I/O: the record readers are in io/flight_record_csv.
//
// References:
//   Merckelbach 2019: L. Merckelbach, A. Berger, G. Krahmann, M. Dengler and J. Carpenter, "A
//     dynamic flight model for Slocum gliders and implications for turbulence microstructure
//     measurements", J. Atmos. Oceanic Technol. 36(2), 281-296, doi:10.1175/JTECH-D-18-0168.1
//     (sec. 2: the steady-state and the dynamic flight model; the gliderflight package,
//     github.com/smerckel/gliderflight, implements both).
//   Leonard & Graver 2001 (hydro/lift_drag_model.hpp): the same lift and drag, written as
//     L = K_L alpha V^2, D = (K_D0 + K_D alpha^2) V^2 at rho_ref.
//
// The model, in the vertical plane (SI units, g = 9.81 m/s^2):
//   net buoyancy  F_n = g (rho (V_g (1 - eps p) + V_bp) - m_g)   up positive   [M19 eq. 1]
//   lift          L = 1/2 rho S U^2 a alpha,   a = a_w + a_h                   [M19 eq. 3]
//   drag          D = 1/2 rho S U^2 (C_d0 + C_d1 alpha^2)                      [M19 eq. 4]
// with p the gauge pressure (Pa), V_bp the buoyancy drive (m^3), S = 0.1 m^2 the reference
// area. glidekit's lift-drag vehicle keys hold the same products: K_L = 1/2 rho_ref S a,
// K_D0 = 1/2 rho_ref S C_d0, K_D = 1/2 rho_ref S C_d1 (each scales with rho / rho_ref).
#pragma once

#include <string>
#include <vector>

#include "glidekit/core/types.hpp"
#include "glidekit/hydro/lift_drag_model.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::calibration {

inline constexpr double kGravity = 9.81;          // m/s^2 (gliderflight's value)
inline constexpr double kReferenceAreaM2 = 0.1;   // S, Merckelbach 2019 (Slocum wing area)
inline constexpr double kAddedMassAlong = 0.20;   // m_11 / m_g   [M19 sec. 2b]
inline constexpr double kAddedMassAcross = 0.92;  // m_33 / m_g   [M19 sec. 2b]
inline constexpr int kSmoothingSamples = 15;      // centred running mean of the depth rate
inline constexpr double kDynamicMaxStepS = 0.5;   // RK4 sub-step of the dynamic model

/// One recorded flight, SI units, samples in time order. `speed_m_s` holds the measured speed
/// through water where `has_speed` is 1 (elsewhere 0, never read).
struct FlightRecord {
  std::string source;                     // file name, for messages
  std::vector<double> time_s;             // strictly increasing
  std::vector<double> pressure_pa;        // gauge (sea) pressure
  std::vector<double> pitch_rad;          // positive nose up
  std::vector<double> buoyancy_drive_m3;  // positive = more buoyant
  std::vector<double> density_kg_m3;      // in situ
  std::vector<double> speed_m_s;          // speed through water (e.g. an ADCP)
  std::vector<char> has_speed;
  std::vector<int> line;  // source line of each sample (1-based)
  std::size_t size() const { return time_s.size(); }
};

/// The parameters of the vertical-plane model (Merckelbach 2019's names).
struct FlightParams {
  double mass_kg = 70.0;           // m_g
  double volume_m3 = 70.0 / 1004;  // V_g, at zero pressure and neutral buoyancy drive
  double eps_per_pa = 5e-10;       // hull compressibility
  double Cd0 = 0.15;               // parasitic drag coefficient
  double Cd1 = 10.5;               // induced drag, per rad^2
  double lift_slope = 3.7 + 3.8;   // a_w + a_h, per rad
  double area_m2 = kReferenceAreaM2;
};

/// (vehicle, lift-drag hydrodynamics) => the model's parameters: m_g the vehicle's mass, V_g
/// its displaced volume, eps = hull.compressibility_per_dbar / 1e4, C = 2 K / (rho_ref S).
FlightParams flight_params(const vehicle::Vehicle& v, const hydro::LiftDragParams& h);

/// The keys `--fit` accepts: vehicle keys, each with the Merckelbach alias in brackets.
///   hull.displaced_volume_m3 (Vg)   mass_kg (mg)   hull.compressibility_per_dbar (eps)
///   hydro.K_D0 (Cd0)   hydro.K_D (Cd1)   hydro.K_L (a, the lift slope a_w + a_h)
/// Unknown names throw InputError listing these.
struct FitKey {
  std::string key;    // vehicle key
  std::string alias;  // Merckelbach's name
  std::string unit;   // of the vehicle key
};
const std::vector<FitKey>& fit_keys();
/// A name (key or alias) => its index in fit_keys(); InputError when unknown.
std::size_t fit_key_index(const std::string& name);
/// Value of fit key `k` in vehicle-key units (rho_ref for the K's).
double key_value(const FlightParams& p, std::size_t k, double rho_ref_kg_m3);

/// Steady glide of one sample [M19 sec. 2a]: |alpha| solves a alpha tan(|theta| + alpha) =
/// C_d0 + C_d1 alpha^2 (lift/drag balance, glide angle |theta| + alpha), then
/// U^2 = 2 |F_n| sin(|theta| + alpha) / (rho S (C_d0 + C_d1 alpha^2)). No steady glide (U = 0)
/// where F_n does not push the glider the way it points (F_n theta <= 0).
struct SampleFlight {
  double speed_m_s = 0;       // U
  double depth_rate_m_s = 0;  // positive down
};
SampleFlight steady_sample(const FlightParams& p, double pitch_rad, double buoyancy_drive_m3,
                           double rho_kg_m3, double pressure_pa);

/// The modelled series of a whole record.
struct ModelSeries {
  std::vector<double> depth_rate_m_s, speed_m_s;
};
enum class Model { steady, dynamic };
/// steady: steady_sample at each sample. dynamic [M19 sec. 2b]: the body-frame velocities
/// (u along, w across the hull) marched in time with RK4 (sub-steps <= 0.5 s) under the same
/// forces, driven by the recorded pitch, buoyancy drive, density and pressure (held over each
/// sample interval), with added mass m_11 = 0.20 m_g, m_33 = 0.92 m_g:
///   (m_g + m_11) du/dt =  F_n sin(theta) - D cos(alpha) + L sin(alpha)
///   (m_g + m_33) dw/dt = -F_n cos(theta) - D sin(alpha) - L cos(alpha),  alpha = atan2(w, u)
/// depth rate = -u sin(theta) + w cos(theta). Departure: the pitch-rate (q u, q w) terms are
/// left out (the recorded pitch is noisy and nearly constant away from the masked inflections).
/// Starts from the steady glide of the first sample.
ModelSeries simulate(Model m, const FlightParams& p, const FlightRecord& r);

/// Which samples the fit uses.
struct MaskOptions {
  double min_depth_m = 10.0;  // below the surface layer (waves, the surfacing)
  double max_depth_m = 1e9;
  double min_abs_pitch_rad = 0.1;  // ~6 deg: inflections, stalls
};
/// Depth from pressure, hydrostatic with the record's mean density: z = p / (rho_mean g).
std::vector<double> depth_m(const FlightRecord& r);
/// Measured depth rate (positive down): centred differences of depth_m(r) in time.
std::vector<double> measured_depth_rate(const FlightRecord& r);
/// Centred running mean over `n` samples (truncated at the ends).
std::vector<double> running_mean(const std::vector<double>& x, int n);
/// A sample is used where the depth is inside the band, |pitch| >= min_abs_pitch_rad, and the
/// pitch and the buoyancy drive agree in sign (not an inflection: the pump has changed sides
/// but the glider has not pitched over yet, or the other way round).
std::vector<char> mask(const FlightRecord& r, const MaskOptions& o);
/// Dive number of each sample: increments when the buoyancy drive turns from >= 0 to < 0 (a
/// new dive starts); the first sample is dive 0.
std::vector<int> dive_index(const FlightRecord& r);

struct FitOptions {
  Model model = Model::steady;
  std::vector<std::size_t> keys;  // indices into fit_keys(); default {Vg, Cd0, eps}
  MaskOptions mask;
  double huber_scale_m_s = 0.01;  // Huber loss scale on the depth-rate residual
  int min_dives = 2;
  int max_iterations = 100;
};

struct FittedParameter {
  std::string key, alias, unit;
  double value = 0, standard_error = 0;  // vehicle-key units
  double initial = 0;
  // The fit ended on the key's lower bound (e.g. a hull compressibility of 0): the record
  // pushes it past what is physical, and its standard error, from the unconstrained
  // covariance, does not describe it.
  bool at_lower_bound = false;
};
struct DiveResidual {
  int dive = 0;
  double start_time_s = 0, end_time_s = 0;
  int samples_used = 0;
  double depth_rate_rms_m_s = 0, depth_rate_bias_m_s = 0;  // model - measured (raw)
  double depth_rate_rms_smoothed_m_s = 0;
  int speed_samples = 0;  // with a measured speed; the two below are 0 without
  double speed_rms_m_s = 0, speed_bias_m_s = 0;
  // The ADCP screen (kAdcpConsistency below), on the measurements alone: the median over the
  // dive's used samples of asin(|smoothed depth rate| / measured speed) - |pitch|, the glide
  // angle the speed log implies beyond the pitch, and whether it passes. 0 / true without a
  // measured speed.
  double adcp_excess_glide_rad = 0;
  bool adcp_consistent = true;
};

/// The ADCP screen: a dive's speed through the water is consistent with its own depth rate
/// and pitch when the glide angle they imply, asin(|w| / U), is at most this much steeper
/// than the pitch (median over the dive). A Slocum flies at 2-5 deg angle of attack
/// (glider-facts.md; Merckelbach et al. 2019 fit 3-4 deg), so 15 deg is three times the
/// largest flight's; it uses no model, and removes only measurement faults (on the Baltic
/// Slocum record the excess is 2.9-4.4 deg on dives 1-17 and 16.8 deg on dive 18, where about
/// 0.2 m/s is logged at 0.15 m/s depth rate and 22 deg pitch; docs/calibration.md).
inline constexpr double kAdcpConsistencyDeg = 15.0;
inline constexpr double kAdcpConsistencyRad = kAdcpConsistencyDeg * kDegToRad;
/// Residuals (model - measured) of a modelled series on the used samples, in all and per dive.
struct Scores {
  int samples_used = 0;
  double depth_rate_rms_m_s = 0, depth_rate_bias_m_s = 0, depth_rate_rms_smoothed_m_s = 0;
  int speed_samples = 0;  // used samples with a measured speed
  double speed_rms_m_s = 0, speed_bias_m_s = 0;
  // The same on the dives that pass the ADCP screen (DiveResidual::adcp_consistent).
  int speed_samples_consistent = 0;
  double speed_rms_consistent_m_s = 0, speed_bias_consistent_m_s = 0;
  std::vector<DiveResidual> dives;  // the dives with at least one used sample
};
/// The scores of `model` against the measured (raw) and smoothed depth rate and the measured
/// speed, on the samples where `used` is set.
Scores score(const FlightRecord& r, const std::vector<char>& used, const ModelSeries& model,
             const std::vector<double>& measured_depth_rate_m_s,
             const std::vector<double>& smoothed_depth_rate_m_s);

struct FitResult : Scores {
  FlightParams params;
  std::vector<FittedParameter> parameters;
  std::vector<char> used;
  std::vector<double> measured_depth_rate_m_s, smoothed_depth_rate_m_s;
  ModelSeries model;
  int iterations = 0;
  std::string solver_report;  // Ceres' one-line summary
};

/// Fit the keys by robust (Huber) nonlinear least squares with Ceres Solver: one residual per
/// used sample, model - smoothed measured depth rate; central-difference derivatives of the
/// whole series (the dynamic model couples the samples). Standard errors from
/// ceres::Covariance scaled by the residual variance s^2 = sum r^2 / (n - k) (the samples are
/// treated as independent; the smoothing correlates neighbours, so they are lower bounds).
/// InputError: too few samples or dives; RunError: no convergence or a non-physical result.
FitResult fit(const FlightRecord& r, const FlightParams& initial, double rho_ref_kg_m3,
              const FitOptions& o);

/// No fit (`--fit none`): the mask, the measured depth rates, the model series of `p` and
/// its scores, as fit() reports them at its solution; `parameters` is empty. InputError: too
/// few dives (as fit()).
FitResult evaluate(const FlightRecord& r, const FlightParams& p, const FitOptions& o);

}  // namespace glidekit::calibration
