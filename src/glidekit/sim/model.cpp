// sim::Model::finalize(): the derived parts of a run's model (sim/model.hpp).
#include "glidekit/sim/model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/sim/yaw_dynamics.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::sim {

namespace {

/// The steady glides of the two phases at the target pitch with the engine at either end of
/// its range, in the water in the middle of the yo-yo band (analysis/steady_glide, [G05]
/// ch. 5): the pitch feed-forward and the point where the heading gains are placed.
struct PhaseGlides {
  analysis::GlideSolution dive, climb;
  double depth_m = 0;
};

PhaseGlides phase_glides(const vehicle::Vehicle& v,
                         const std::shared_ptr<const hydro::HydroModel>& h,
                         const dynamics::WaterTable& water, const control::YoyoParams& y,
                         std::optional<double> at_depth_m = std::nullopt) {
  PhaseGlides g;
  g.depth_m = at_depth_m.value_or(0.5 * (y.dive_depth_m + y.climb_depth_m));
  const ocean::WaterProperties w = water.at(g.depth_m);
  const double V_hull = vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
  const analysis::SteadyGlide sg(
      v, h, w.density_kg_m3,
      ocean::kinematic_viscosity(w.salinity_psu, w.temperature_c, w.density_kg_m3));
  const auto glide = [&](double dv, double theta) {
    return sg.from_net_mass_and_pitch(v.mass_kg() - w.density_kg_m3 * (V_hull + dv), theta);
  };
  g.dive = glide(-y.engine_volume_m3, -y.pitch_rad);
  g.climb = glide(y.engine_volume_m3, y.pitch_rad);
  return g;
}

/// Pitch feed-forward per phase: the steady-glide moving-mass trim at the target pitch.
control::TrimFeedForward steady_trim(const vehicle::Vehicle& v, const PhaseGlides& g) {
  const double centre = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const auto trim = [&](const analysis::GlideSolution& s) {
    if (!s.feasible || !s.moving_mass_position_m) return centre;
    return std::clamp(*s.moving_mass_position_m, v.moving_mass.x_min_m, v.moving_mass.x_max_m);
  };
  control::TrimFeedForward t;
  t.dive_m = trim(g.dive);
  t.climb_m = trim(g.climb);
  t.surface_m = t.climb_m;
  return t;
}

/// Heading gains per phase placed on the vehicle's own yaw dynamics at the phase's steady
/// glide (control/heading.hpp, sim/yaw_dynamics.hpp). A phase without a steady glide keeps
/// zero gains (its run cannot fly that phase anyway).
void derive_heading_gains(const dynamics::Model& dm, const PhaseGlides& g,
                          vehicle::Steering steering, double rudder_to_hydro, double rate_rad_s,
                          double period_s, control::HeadingParams& hp) {
  const auto one = [&](const analysis::GlideSolution& s, control::Nomoto& yaw,
                       control::HeadingGains& gains) {
    const std::optional<SteadyPoint> p = steady_point(s, g.depth_m);
    if (!p) return;
    const HeadingDesign d = design_heading_gains(
        linearize_lateral(dm, *p, steering, rudder_to_hydro), hp, rate_rad_s, period_s);
    yaw = d.yaw;
    gains = d.gains;
  };
  one(g.dive, hp.dive_yaw, hp.dive);
  one(g.climb, hp.climb_yaw, hp.climb);
}

}  // namespace

void Model::finalize() {
  if (!vehicle || !hydro || !ocean)
    throw InputError(
        "simulation model: a vehicle, a hydrodynamic model and an ocean are required.");
  if (!(settings.step_s > 0) || !(control.rate_hz > 0) || !(settings.output_interval_s > 0))
    throw InputError(
        "simulation model: step_s, controller rate and output interval must be positive.");
  const auto& y = control.yoyo;
  const double start = settings.initial_depth_m.value_or(y.climb_depth_m);
  if (ocean->bottom_depth_m())
    max_depth_m = *ocean->bottom_depth_m() + 1.0;
  else
    max_depth_m = std::max({1.5 * y.dive_depth_m, y.dive_depth_m + 50.0, start + 50.0});
  dyn.vehicle = vehicle.get();
  dyn.hydro = hydro.get();
  dyn.current = ocean->current().get();
  dyn.gravity_m_s2 = kGravity;
  if (water_override) {
    dyn.water = *water_override;
  } else {
    const ocean::Ocean& o = *ocean;
    dyn.water = dynamics::WaterTable::sample([&o](double z) { return o.water_at(z); }, max_depth_m,
                                             settings.water_table_step_m);
  }
  max_depth_m = std::min(max_depth_m, dyn.water.max_depth_m());
  dyn.finalize();
  frame.emplace(ocean->origin());
  // Pitch feed-forward from the water the dynamics will fly in (so that a water override, a
  // test's uniform ocean or the Python module's, trims for the water it actually gets), and
  // the heading gains from the vehicle's yaw dynamics at the same glides.
  const PhaseGlides glides = phase_glides(*vehicle, hydro, dyn.water, control.yoyo);
  control.trim = steady_trim(*vehicle, glides);
  if (control.steering != vehicle::Steering::none && control.heading.derive_gains)
    derive_heading_gains(dyn, glides, control.steering, rudder_to_hydro,
                         control.steering == vehicle::Steering::rudder && actuators.rudder
                             ? actuators.rudder->rate_rad_s
                             : actuators.moving_mass.roll_rate_rad_s,
                         tick_period_s(), control.heading);
  // The RK4 step within its stability region for the vehicle's fastest mode at either glide
  // (|lambda h| <= 2.5 of RK4's ~2.8; sim/yaw_dynamics.hpp): a stiff roll damping, for one,
  // would otherwise grow without bound once the roll is excited. The glides at both ends of
  // the band count as well as the mid-band's: the modes scale with the speed, and a hull
  // stiffer than the water is lightest, and climbs fastest, at the bottom (slocum-like's
  // rigid hull climbs from 1300 m at 1.6 m/s, where a mid-band step diverged).
  if (settings.step_auto && settings.integrator == IntegratorKind::rk4) {
    double rate = 0;
    const PhaseGlides top =
        phase_glides(*vehicle, hydro, dyn.water, control.yoyo, control.yoyo.climb_depth_m);
    const PhaseGlides bottom =
        phase_glides(*vehicle, hydro, dyn.water, control.yoyo, control.yoyo.dive_depth_m);
    for (const PhaseGlides* at : {&top, &glides, &bottom})
      for (const analysis::GlideSolution* gs : {&at->dive, &at->climb})
        if (const std::optional<SteadyPoint> p = steady_point(*gs, at->depth_m))
          rate = std::max(rate, fastest_mode_rate(dyn, *p));
    const double period = tick_period_s();
    if (rate > 0 && 2.5 / rate < settings.step_s)
      settings.step_s = period / std::ceil(period / (2.5 / rate));
  }
}

}  // namespace glidekit::sim
