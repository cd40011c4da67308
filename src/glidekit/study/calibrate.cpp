// `glidekit calibrate` (calibrate.hpp).
#include "glidekit/study/calibrate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <string>

#include "glidekit/actuators/buoyancy_engine.hpp"
#include "glidekit/actuators/moving_mass.hpp"
#include "glidekit/actuators/thruster.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/hydro/hydro_schema.hpp"
#include "glidekit/hydro/lift_drag_model.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/study/reports.hpp"
#include "glidekit/vehicle/vehicle_schema.hpp"

namespace glidekit::study {

namespace {

using nlohmann::json;

std::string num(double v) {
  return fmt::format("{:.10g}", v);
}

json null_if_none(int n, double v) {
  return n > 0 ? json(v) : json(nullptr);
}

std::vector<double> range_of(const std::vector<double>& v, const char* opt) {
  if (v.size() != 2 || !(v[0] < v[1]) || v[0] < 0.0)
    throw InputError(
        fmt::format("{}: expected MIN,MAX with 0 <= MIN < MAX, found {} value(s)", opt, v.size()));
  return v;
}

// One dive's residuals, as the fit's and the replay's `dives` give them.
json dive_json(const calibration::DiveResidual& d) {
  return {{"dive", d.dive},
          {"start_time_s", d.start_time_s},
          {"end_time_s", d.end_time_s},
          {"samples_used", d.samples_used},
          {"depth_rate_rms_m_s", d.depth_rate_rms_m_s},
          {"depth_rate_rms_smoothed_m_s", d.depth_rate_rms_smoothed_m_s},
          {"depth_rate_bias_m_s", d.depth_rate_bias_m_s},
          {"speed_samples", d.speed_samples},
          {"speed_rms_m_s", null_if_none(d.speed_samples, d.speed_rms_m_s)},
          {"speed_bias_m_s", null_if_none(d.speed_samples, d.speed_bias_m_s)},
          {"adcp_excess_glide_angle_deg",
           null_if_none(d.speed_samples, d.adcp_excess_glide_rad * kRadToDeg)},
          {"adcp_consistent", d.adcp_consistent}};
}

// The speed figures on the dives that pass the ADCP screen (calibration::kAdcpConsistencyRad),
// and the dives that fail it: added to a report `j` (the fit's or the replay's).
void add_consistent_speed(const calibration::Scores& s, json& j) {
  json out = json::array();
  for (const auto& d : s.dives)
    if (!d.adcp_consistent) out.push_back(d.dive);
  j["speed_samples_consistent"] = s.speed_samples_consistent;
  j["speed_rms_consistent_m_s"] =
      null_if_none(s.speed_samples_consistent, s.speed_rms_consistent_m_s);
  j["speed_bias_consistent_m_s"] =
      null_if_none(s.speed_samples_consistent, s.speed_bias_consistent_m_s);
  j["adcp_inconsistent_dives"] = out;
  j["adcp_screen_deg"] = calibration::kAdcpConsistencyDeg;
}

// The replay (calibration/replay.hpp) with the fitted vehicle `root` (its `vehicle` tree):
// out.replay, out.doc["replay"], out.replay_csv.
void replay_report(const cfg::Node& root, const calibration::FlightRecord& record,
                   const calibration::FitResult& fit, const calibration::ReplayOptions& ro,
                   bool speed_column, CalibrateOutput& out) {
  const io::RunTree fitted(root);
  cfg::Reader vr = fitted.section("vehicle");
  const io::VehicleConfig vc = io::read_vehicle_config(vr, 1025.0);
  out.replay = calibration::replay(*vc.vehicle, vc.hydro, record, fit.used, ro);
  const calibration::ReplayResult& p = *out.replay;
  const calibration::Scores& s = p.scores;
  constexpr double deg = kRadToDeg;
  json dives = json::array();
  for (std::size_t k = 0; k < s.dives.size(); ++k) {
    const auto& d = s.dives[k];
    json j = dive_json(d);
    j["pitch_rms_deg"] = p.dive_pitch_rms_rad[k] * deg;
    dives.push_back(std::move(j));
  }
  out.doc["replay"] = {
      {"model", "dynamics::rhs, RK4"},
      {"step_s", ro.max_step_s},
      {"water", "in-situ density and pressure of the record, by time"},
      {"pitch_gain_m_per_rad", ro.pitch_gain_m_per_rad},
      {"pitch_rate_gain_m_s_per_rad", ro.pitch_rate_gain_m_s_per_rad},
      {"feed_forward", ro.feed_forward ? "steady-glide trim" : "none"},
      {"dives_replayed", p.dives_replayed},
      {"rk4_steps", p.steps},
      {"samples_used", s.samples_used},
      {"depth_rate_rms_m_s", s.depth_rate_rms_m_s},
      {"depth_rate_rms_smoothed_m_s", s.depth_rate_rms_smoothed_m_s},
      {"depth_rate_bias_m_s", s.depth_rate_bias_m_s},
      {"speed_samples", s.speed_samples},
      {"speed_rms_m_s", null_if_none(s.speed_samples, s.speed_rms_m_s)},
      {"speed_bias_m_s", null_if_none(s.speed_samples, s.speed_bias_m_s)},
      {"pitch_rms_deg", p.pitch_rms_rad * deg},
      {"dives", dives},
  };
  add_consistent_speed(s, out.doc["replay"]);
  const std::vector<double> z = calibration::depth_m(record);
  std::string csv =
      "time_s,depth_m,used,replayed,model_depth_m,model_depth_rate_m_s,"
      "smoothed_depth_rate_m_s,model_speed_m_s";
  csv += speed_column ? ",measured_speed_m_s" : "";
  csv += ",model_pitch_deg,recorded_pitch_deg,moving_mass_x_m\n";
  for (std::size_t i = 0; i < record.size(); ++i) {
    csv += fmt::format("{:.3f},{:.4f},{},{}", record.time_s[i], z[i], fit.used[i] ? 1 : 0,
                       p.replayed[i] ? 1 : 0);
    if (p.replayed[i])
      csv += fmt::format(",{:.4f},{:.6f},{:.6f},{:.6f}", p.depth_m[i], p.model.depth_rate_m_s[i],
                         fit.smoothed_depth_rate_m_s[i], p.model.speed_m_s[i]);
    else
      csv += fmt::format(",,,{:.6f},", fit.smoothed_depth_rate_m_s[i]);
    if (speed_column)
      csv += record.has_speed[i] ? fmt::format(",{:.6f}", record.speed_m_s[i]) : ",";
    if (p.replayed[i])
      csv += fmt::format(",{:.4f},{:.4f},{:.5f}\n", p.pitch_rad[i] * deg, record.pitch_rad[i] * deg,
                         p.moving_mass_x_m[i]);
    else
      csv += fmt::format(",,{:.4f},\n", record.pitch_rad[i] * deg);
  }
  out.replay_csv = std::move(csv);
}

}  // namespace

CalibrateOutput calibrate(const io::RunTree& tree, const calibration::FlightRecord& record,
                          const CalibrateRequest& q) {
  calibration::FitOptions fo;
  if (q.model == "dynamic")
    fo.model = calibration::Model::dynamic;
  else if (q.model != "steady")
    throw InputError(fmt::format("--model: expected steady or dynamic, found '{}'", q.model));
  const bool no_fit = q.fit.size() == 1 && q.fit[0] == "none";
  if (!no_fit)
    for (const std::string& k : q.fit) {
      if (k == "none")
        throw InputError("--fit: 'none' (no fit) cannot be combined with keys to fit");
      fo.keys.push_back(calibration::fit_key_index(k));
    }
  if (q.depth_range_m && q.pressure_range_dbar)
    throw InputError("give either --depth-range-m or --pressure-range-dbar, not both");
  double rho_mean = 0.0;
  for (double r : record.density_kg_m3) rho_mean += r;
  rho_mean /= static_cast<double>(record.size());
  if (q.depth_range_m) {
    const auto v = range_of(*q.depth_range_m, "--depth-range-m");
    fo.mask.min_depth_m = v[0];
    fo.mask.max_depth_m = v[1];
  } else if (q.pressure_range_dbar) {  // the same hydrostatic conversion as depth_m()
    const auto v = range_of(*q.pressure_range_dbar, "--pressure-range-dbar");
    fo.mask.min_depth_m = v[0] * 1e4 / (rho_mean * calibration::kGravity);
    fo.mask.max_depth_m = v[1] * 1e4 / (rho_mean * calibration::kGravity);
  }
  if (!(q.min_abs_pitch_deg >= 0.0 && q.min_abs_pitch_deg < 80.0))
    throw InputError(fmt::format("--min-pitch-deg: expected 0-80, found {}", q.min_abs_pitch_deg));
  fo.mask.min_abs_pitch_rad = q.min_abs_pitch_deg * std::acos(-1.0) / 180.0;
  fo.max_iterations = q.max_iterations;
  fo.huber_scale_m_s = q.huber_scale_m_s;

  cfg::Reader vr = tree.section("vehicle");
  const io::VehicleConfig vc = io::read_vehicle_config(vr, 1025.0);
  const vehicle::Vehicle& v = *vc.vehicle;
  const auto& model = vc.hydro;
  tree.check_unknown();
  const auto* ld = dynamic_cast<const hydro::LiftDragModel*>(model.get());
  if (!ld)
    throw InputError(fmt::format(
        "{}: glidekit calibrate fits the lift-drag model (hydro.model: lift-drag); vehicle '{}' "
        "uses '{}'",
        vr.key_path("hydro.model"), v.name, model->name()));
  const double rho_ref = ld->params().rho_ref_kg_m3;
  const calibration::FlightParams initial = calibration::flight_params(v, ld->params());

  CalibrateOutput out;
  out.result = no_fit ? calibration::evaluate(record, initial, fo)
                      : calibration::fit(record, initial, rho_ref, fo);
  const calibration::FitResult& r = out.result;

  // The fitted vehicle: the vehicle's own tree with the fitted keys replaced.
  cfg::Node root = cfg::Node::map({});
  root.set("vehicle", *tree.root().find("vehicle"));
  std::string fitted_list;
  for (const auto& p : r.parameters) {
    fitted_list += fmt::format("{}{} = {} +/- {} {}", fitted_list.empty() ? "" : "; ", p.key,
                               num(p.value), fmt::format("{:.3g}", p.standard_error), p.unit);
    if (p.key == "mass_kg") {
      // Heavier: a "calibration ballast" component at the CB. Lighter: the heaviest component
      // gives up the difference (component masses cannot be negative).
      const double delta = p.value - v.mass_kg();
      cfg::Node* comps = root.find("vehicle")->find("components");
      cfg::Node* heaviest = nullptr;
      double heaviest_kg = 0.0;
      if (comps && comps->is_sequence())
        for (cfg::Node& c : comps->items())
          if (const cfg::Node* m = c.find("mass_kg"); m && m->is_scalar())
            if (const double kg = std::stod(m->text()); kg > heaviest_kg) {
              heaviest_kg = kg;
              heaviest = &c;
            }
      if (delta < 0.0 && heaviest && heaviest_kg + delta >= 0.0) {
        heaviest->set("mass_kg", cfg::Node::scalar(num(heaviest_kg + delta), {}));
      } else if (delta < 0.0) {
        throw RunError(
            fmt::format("the fitted mass {} kg is below what the vehicle's components "
                        "allow to remove",
                        num(p.value)));
      } else {
        const std::string ballast =
            fmt::format("{{name: calibration ballast, mass_kg: {}, position_m: [{}, 0, 0]}}",
                        num(delta), num(v.origin_station_m));
        if (comps && comps->is_sequence())
          comps->push_back(io::parse_yaml(ballast, "glidekit calibrate"));
        else
          io::apply_set(root, "vehicle.components=[" + ballast + "]");
      }
    } else {
      io::apply_set(root, fmt::format("vehicle.{}={}", p.key, num(p.value)));
    }
  }
  out.vehicle_yaml = fmt::format(
      "# {}: fitted by glidekit calibrate to {} ({} model, {} samples, {} dives;\n"
      "# depth-rate RMS {:.4f} m/s raw, {:.4f} m/s against the {}-sample running mean).\n"
      "# {}\n",
      v.name, record.source, no_fit ? q.model + " model, not fitted" : q.model, r.samples_used,
      r.dives.size(), r.depth_rate_rms_m_s, r.depth_rate_rms_smoothed_m_s,
      calibration::kSmoothingSamples, fitted_list);
  out.vehicle_yaml += io::RunTree(*root.find("vehicle")).to_yaml();
  out.vehicle_yaml += "\n";

  json params = json::object();
  for (const auto& p : r.parameters)
    params[p.key] = {{"value", p.value},     {"standard_error", p.standard_error},
                     {"initial", p.initial}, {"unit", p.unit},
                     {"alias", p.alias},     {"at_lower_bound", p.at_lower_bound}};
  json dives = json::array();
  for (const auto& d : r.dives) dives.push_back(dive_json(d));
  const calibration::FlightParams& fp = r.params;
  out.doc = {
      {"record", record.source},
      {"vehicle", v.name},
      {"model", q.model},
      {"parameters", params},
      {"merckelbach",
       {{"Vg_m3", fp.volume_m3},
        {"mg_kg", fp.mass_kg},
        {"eps_per_pa", fp.eps_per_pa},
        {"Cd0", fp.Cd0},
        {"Cd1_per_rad2", fp.Cd1},
        {"lift_slope_per_rad", fp.lift_slope},
        {"area_m2", fp.area_m2}}},
      {"depth_rate_rms_m_s", r.depth_rate_rms_m_s},
      {"depth_rate_rms_smoothed_m_s", r.depth_rate_rms_smoothed_m_s},
      {"depth_rate_bias_m_s", r.depth_rate_bias_m_s},
      {"speed_rms_m_s", null_if_none(r.speed_samples, r.speed_rms_m_s)},
      {"speed_bias_m_s", null_if_none(r.speed_samples, r.speed_bias_m_s)},
      {"speed_samples", r.speed_samples},
      {"samples_used", r.samples_used},
      {"samples_total", record.size()},
      {"dives", dives},
      {"mask",
       {{"min_depth_m", fo.mask.min_depth_m},
        {"max_depth_m", fo.mask.max_depth_m},
        {"min_abs_pitch_rad", fo.mask.min_abs_pitch_rad}}},
      {"loss", {{"type", "huber"}, {"scale_m_s", fo.huber_scale_m_s}}},
      {"smoothing_samples", calibration::kSmoothingSamples},
      {"iterations", r.iterations},
      {"solver", r.solver_report},
  };
  add_consistent_speed(r, out.doc);

  bool speed_column = false;
  for (char h : record.has_speed) speed_column = speed_column || h;
  std::string csv =
      "time_s,pressure_dbar,used,measured_depth_rate_m_s,smoothed_depth_rate_m_s,"
      "model_depth_rate_m_s,model_speed_m_s";
  csv += speed_column ? ",measured_speed_m_s\n" : "\n";
  for (std::size_t i = 0; i < record.size(); ++i) {
    csv +=
        fmt::format("{:.3f},{:.4f},{},{:.6f},{:.6f},{:.6f},{:.6f}", record.time_s[i],
                    record.pressure_pa[i] * 1e-4, r.used[i] ? 1 : 0, r.measured_depth_rate_m_s[i],
                    r.smoothed_depth_rate_m_s[i], r.model.depth_rate_m_s[i], r.model.speed_m_s[i]);
    if (speed_column)
      csv += record.has_speed[i] ? fmt::format(",{:.6f}\n", record.speed_m_s[i]) : ",\n";
    else
      csv += "\n";
  }
  out.fit_csv = std::move(csv);
  if (q.replay) replay_report(root, record, r, q.replay_options, speed_column, out);
  return out;
}

}  // namespace glidekit::study
