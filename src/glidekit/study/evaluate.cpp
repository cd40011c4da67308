#include "glidekit/study/evaluate.hpp"

#include <algorithm>
#include <cmath>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/io/sim_output.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/study/end_text.hpp"

namespace glidekit::study {

SimOutcome simulate(const io::RunTree& run, const io::SimOverrides& overrides,
                    std::optional<bool> record, const Progress& progress, const RowSink& sink) {
  SimOutcome o{io::read_sim_run(run, overrides), {}, {}, {}};
  if (record)
    o.run.model.settings.record = *record;
  else
    o.run.model.settings.record =
        o.run.output.dir && (o.run.output.time_series_csv || o.run.output.netcdf);
  sim::init(o.run.model, o.data);
  const bool streamed = sink.drain && o.run.model.settings.record;
  const std::size_t limit = (std::max<std::size_t>(sink.block_rows, 1) + 1) * o.data.columns.size();
  if (streamed) {
    // Streamed: the buffer holds one block, not the whole run that sim::init reserved for.
    o.data.rows.shrink_to_fit();
    o.data.rows.reserve(limit + o.data.columns.size());
  }
  while (sim::tick(o.run.model, o.data)) {
    if (progress && (o.data.ticks & 1023) == 0) progress(o.data);
    if (streamed && o.data.rows.size() >= limit) sink.drain(o.run, o.data);
  }
  sim::finish(o.run.model, o.data);
  o.summary = sim::summarize(o.run.model, o.data);
  o.end = end_text(o.run.model, o.summary.end);
  return o;
}

CaseResult simulation_case(const io::RunTree& run, const io::SimOverrides& overrides) {
  const SimOutcome o = simulate(run, overrides, false);
  CaseResult r;
  r.metrics = io::summary_json(o.run.model, o.summary, o.end);
  r.feasible = !o.summary.failed();
  if (!r.feasible) r.reason = o.end.reason;
  return r;
}

CaseResult steady_case(const io::RunTree& run) {
  const io::SimRun s = io::read_sim_run(run);
  const sim::Model& m = s.model;
  const ocean::WaterProperties w0 = m.ocean->water_at(0.0);
  const double rho = w0.density_kg_m3;
  const analysis::SteadyGlide glide(
      *m.vehicle, m.hydro, rho, ocean::kinematic_viscosity(w0.salinity_psu, w0.temperature_c, rho));
  const double m0 = rho * m.control.yoyo.engine_volume_m3;  // heavy by the commanded volume
  const analysis::GlideSolution dive = glide.from_net_mass_and_pitch(m0, -m.control.yoyo.pitch_rad);
  const analysis::GlideSolution best = glide.max_horizontal_speed(m0);
  CaseResult r;
  r.feasible = dive.feasible;
  if (!dive.feasible) {
    r.reason = dive.reason;
    return r;
  }
  r.metrics = {{"net_mass_kg", m0},
               {"pitch_deg", dive.pitch_rad * kRadToDeg},
               {"speed_m_s", dive.speed_m_s},
               {"horizontal_speed_m_s", dive.horizontal_speed_m_s},
               {"vertical_speed_m_s", dive.vertical_speed_m_s},
               {"glide_angle_deg", dive.glide_angle_rad * kRadToDeg},
               {"angle_of_attack_deg", dive.angle_of_attack_rad * kRadToDeg}};
  if (dive.moving_mass_position_m)
    r.metrics["moving_mass_position_m"] = *dive.moving_mass_position_m;
  if (best.feasible) {
    r.metrics["best_glide_angle_deg"] = best.glide_angle_rad * kRadToDeg;
    r.metrics["best_pitch_deg"] = best.pitch_rad * kRadToDeg;
    r.metrics["best_horizontal_speed_m_s"] = best.horizontal_speed_m_s;
  }
  return r;
}

}  // namespace glidekit::study
