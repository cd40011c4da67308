#include "glidekit/study/propulsion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <iostream>
#include <mutex>
#include <thread>

#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/io/sim_output.hpp"
#include "glidekit/study/evaluate.hpp"

namespace glidekit::study {

namespace {

nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double wrap_360(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360.0;
  return d;
}

}  // namespace

std::vector<std::string> propulsion_sets(double current_speed_m_s, double direction_deg,
                                         double thruster_v) {
  std::vector<std::string> s = {"ocean.current={type: uniform}",
                                fmt::format("ocean.current.speed_m_s={:.17g}", current_speed_m_s),
                                fmt::format("ocean.current.direction_deg={:.17g}", direction_deg)};
  if (thruster_v == 0.0) {
    s.emplace_back("mission.thruster.mode=off");
  } else {
    s.emplace_back("mission.thruster.mode=on");
    s.push_back(fmt::format("mission.thruster.control_v={:.17g}", thruster_v));
  }
  return s;
}

std::string series_name(double current_speed_m_s, double thruster_v) {
  return fmt::format("current_{:.2f}kn_thruster_{:.1f}v", current_speed_m_s / kKnot, thruster_v);
}

PropulsionPoint propulsion_point(const io::RunTree& run, std::int64_t cycles,
                                 double current_speed_m_s, double thruster_v,
                                 const std::optional<std::filesystem::path>& series_dir) {
  PropulsionPoint p;
  p.current_speed_m_s = current_speed_m_s;
  p.thruster_v = thruster_v;
  io::SimOverrides ov;
  ov.cycles = cycles;
  const SimOutcome o = simulate(run, ov, true);
  if (series_dir) {
    io::OutputSettings out;
    out.netcdf = false;
    io::write_sim_outputs(*series_dir / series_name(current_speed_m_s, thruster_v), out,
                          o.run.model, o.data, o.summary, o.end);
  }
  p.endurance = endurance(o.run.model, o.summary);
  p.feasible = !o.summary.failed();
  if (!p.feasible) {
    p.reason = o.end.reason;
    return p;
  }
  const std::optional<CycleTrack> t = cycle_track(o.run.model, o.data);
  if (!t) {
    p.feasible = false;
    p.reason = fmt::format("no completed cycle ({})", o.end.reason);
    return p;
  }
  p.speed_made_good_m_s = t->speed_made_good_m_s;
  p.horizontal_speed_through_water_m_s = p.endurance.horizontal_speed_m_s;
  p.dive_pitch_deg = t->dive_pitch_deg;
  p.climb_pitch_deg = t->climb_pitch_deg;
  p.energy_per_hour_j = p.endurance.energy_per_hour_j;
  const double e_thr =
      actuators::at(o.summary.energy_per_cycle_by_consumer_j, actuators::Consumer::thruster);
  if (p.endurance.cycle_duration_s > 0) {
    p.thruster_power_w = e_thr / p.endurance.cycle_duration_s;
    p.thruster_energy_per_hour_j = 3600.0 * p.thruster_power_w;
  }
  if (p.speed_made_good_m_s > 0)
    p.energy_per_km_made_good_j = p.endurance.mean_power_w / p.speed_made_good_m_s * 1000.0;
  return p;
}

std::optional<double> headway_limit(std::vector<std::pair<double, double>> speed_smg,
                                    double against, bool* extrapolated) {
  if (extrapolated) *extrapolated = false;
  if (speed_smg.empty()) return std::nullopt;
  std::sort(speed_smg.begin(), speed_smg.end());
  for (std::size_t i = 0; i < speed_smg.size(); ++i) {
    if (speed_smg[i].second > 0) continue;
    if (i == 0) {
      // No headway at the slowest current: interpolate towards the still-water speed when the
      // kinematic slope is known, else the limit is at most this speed.
      if (against > 0) {
        if (extrapolated) *extrapolated = true;
        return std::max(0.0, speed_smg[0].first + speed_smg[0].second / against);
      }
      return speed_smg[0].first;
    }
    const auto [c0, s0] = speed_smg[i - 1];
    const auto [c1, s1] = speed_smg[i];
    return c0 + s0 * (c1 - c0) / (s0 - s1);
  }
  // Headway everywhere: extrapolate.
  if (extrapolated) *extrapolated = true;
  if (speed_smg.size() >= 2) {
    const auto [c0, s0] = speed_smg[speed_smg.size() - 2];
    const auto [c1, s1] = speed_smg.back();
    if (c1 > c0 && s1 < s0) return c1 + s1 * (c1 - c0) / (s0 - s1);
  }
  if (against > 0) return speed_smg.back().first + speed_smg.back().second / against;
  return std::nullopt;
}

PropulsionResult run_propulsion(const PropulsionOptions& o) {
  if (o.current_speed_m_s.empty()) throw InputError("propulsion: give at least one current speed");
  for (const double c : o.current_speed_m_s)
    if (!(c >= 0)) throw InputError(fmt::format("propulsion: current speed {} is negative", c));
  std::vector<double> inputs = o.thruster_v;
  for (const double u : inputs)
    if (!(u >= -5 && u <= 5))
      throw InputError(fmt::format("propulsion: thruster input {} V is outside [-5, 5] V", u));
  if (std::find(inputs.begin(), inputs.end(), 0.0) == inputs.end())
    inputs.insert(inputs.begin(), 0.0);  // glide only, for the headway limit

  PropulsionResult r;
  r.cycles = o.cycles;
  {
    const io::SimRun base = io::read_sim_run(io::load_run(o.run_file, o.sets));
    r.heading_deg = wrap_360(base.model.control.heading.heading_rad * kRadToDeg);
    if (!base.model.actuators.thruster)
      throw InputError("propulsion: the run's vehicle has no thruster (vehicle.thruster)");
  }
  r.current_direction_deg = wrap_360(o.current_direction_deg.value_or(r.heading_deg + 180.0));

  struct Job {
    std::size_t ci, ui;
  };
  std::vector<Job> jobs;
  for (std::size_t ci = 0; ci < o.current_speed_m_s.size(); ++ci)
    for (std::size_t ui = 0; ui < inputs.size(); ++ui) jobs.push_back({ci, ui});
  std::vector<PropulsionPoint> points(jobs.size());

  std::atomic<std::size_t> next{0}, done{0};
  std::mutex err_mutex;
  const auto t0 = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= jobs.size()) return;
      const double c = o.current_speed_m_s[jobs[k].ci], u = inputs[jobs[k].ui];
      std::vector<std::string> sets = o.sets;
      for (auto& s : propulsion_sets(c, r.current_direction_deg, u)) sets.push_back(std::move(s));
      PropulsionPoint p;
      p.current_speed_m_s = c;
      p.thruster_v = u;
      try {
        p = propulsion_point(io::load_run(o.run_file, sets), o.cycles, c, u, o.series_dir);
        if (!p.feasible && p.reason.find("broached") != std::string::npos) {
          const std::string first = p.reason;
          for (const double depth : o.retry_climb_depths_m) {
            std::vector<std::string> again = sets;
            again.push_back(fmt::format("mission.yoyo.climb_depth_m={:.17g}", depth));
            PropulsionPoint q =
                propulsion_point(io::load_run(o.run_file, again), o.cycles, c, u, o.series_dir);
            if (q.feasible) {
              p = std::move(q);
              p.climb_depth_m = depth;
              break;
            }
          }
          p.first_reason = first;
        }
      } catch (const RunError& e) {
        p.feasible = false;
        p.reason = e.what();
      } catch (const InputError& e) {
        p.feasible = false;
        p.reason = e.what();
      }
      points[k] = std::move(p);
      const std::size_t n = done.fetch_add(1) + 1;
      if (o.progress) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(err_mutex);
        std::cerr << fmt::format("propulsion: {}/{} cases done ({:.1f} s)\n", n, jobs.size(), el);
      }
    }
  };
  unsigned nthreads = o.jobs != 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  nthreads = static_cast<unsigned>(std::min<std::size_t>(nthreads, jobs.size()));
  if (nthreads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < nthreads; ++i) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }

  std::vector<std::pair<double, double>> glide;
  for (std::size_t ci = 0; ci < o.current_speed_m_s.size(); ++ci) {
    PropulsionCurrent pc;
    pc.current_speed_m_s = o.current_speed_m_s[ci];
    for (std::size_t ui = 0; ui < inputs.size(); ++ui) {
      PropulsionPoint& p = points[ci * inputs.size() + ui];
      if (p.feasible && std::isfinite(p.energy_per_km_made_good_j) &&
          p.energy_per_km_made_good_j < pc.best_energy_per_km_made_good_j) {
        pc.best_energy_per_km_made_good_j = p.energy_per_km_made_good_j;
        pc.best_thruster_v = p.thruster_v;
      }
      if (p.thruster_v == 0.0 && p.feasible)
        glide.emplace_back(pc.current_speed_m_s, p.speed_made_good_m_s);
      pc.points.push_back(std::move(p));
    }
    r.currents.push_back(std::move(pc));
  }
  const double against = -std::cos((r.current_direction_deg - r.heading_deg) * kDegToRad);
  r.headway_limit_m_s = headway_limit(glide, against, &r.headway_limit_extrapolated);
  if (!r.headway_limit_m_s)
    r.headway_note =
        glide.empty() ? "no glide-only case succeeded" : "the current does not oppose the course";
  else if (r.headway_limit_extrapolated)
    r.headway_note = "extrapolated linearly beyond the current speeds given";
  else
    r.headway_note = "interpolated linearly between the bracketing current speeds";
  return r;
}

nlohmann::json to_json(const PropulsionPoint& p) {
  nlohmann::json j = {{"current_speed_m_s", p.current_speed_m_s},
                      {"current_speed_kn", p.current_speed_m_s / kKnot},
                      {"thruster_v", p.thruster_v},
                      {"feasible", p.feasible}};
  if (p.climb_depth_m) j["climb_depth_m"] = *p.climb_depth_m;
  if (!p.first_reason.empty()) j["first_reason"] = p.first_reason;
  if (!p.feasible) {
    j["reason"] = p.reason;
    return j;
  }
  j["speed_made_good_m_s"] = p.speed_made_good_m_s;
  j["speed_made_good_kn"] = p.speed_made_good_m_s / kKnot;
  j["headway"] = p.speed_made_good_m_s > 0;
  j["horizontal_speed_through_water_m_s"] = p.horizontal_speed_through_water_m_s;
  j["energy_per_km_made_good_j"] = number_or_null(p.energy_per_km_made_good_j);
  j["thruster_power_w"] = p.thruster_power_w;
  j["thruster_energy_per_hour_j"] = p.thruster_energy_per_hour_j;
  j["energy_per_hour_j"] = p.energy_per_hour_j;
  j["dive_pitch_deg"] = p.dive_pitch_deg;
  j["climb_pitch_deg"] = p.climb_pitch_deg;
  j["endurance"] = to_json(p.endurance);
  return j;
}

nlohmann::json to_json(const PropulsionResult& r) {
  nlohmann::json cs = nlohmann::json::array();
  for (const PropulsionCurrent& c : r.currents) {
    nlohmann::json pts = nlohmann::json::array();
    for (const PropulsionPoint& p : c.points) pts.push_back(to_json(p));
    cs.push_back(
        {{"current_speed_m_s", c.current_speed_m_s},
         {"current_speed_kn", c.current_speed_m_s / kKnot},
         {"best_thruster_v",
          c.best_thruster_v ? nlohmann::json(*c.best_thruster_v) : nlohmann::json(nullptr)},
         {"best_energy_per_km_made_good_j", number_or_null(c.best_energy_per_km_made_good_j)},
         {"points", pts}});
  }
  nlohmann::json lim = nullptr;
  if (r.headway_limit_m_s) lim = *r.headway_limit_m_s;
  return {{"heading_deg", r.heading_deg},
          {"current_direction_deg", r.current_direction_deg},
          {"cycles", r.cycles},
          {"currents", cs},
          {"glide_only_headway_limit_m_s", lim},
          {"glide_only_headway_limit_kn",
           r.headway_limit_m_s ? nlohmann::json(*r.headway_limit_m_s / kKnot) : nlohmann::json()},
          {"headway_limit_extrapolated", r.headway_limit_extrapolated},
          {"headway_note", r.headway_note}};
}

}  // namespace glidekit::study
