#include "glidekit/study/reports.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "glidekit/actuators/buoyancy_engine.hpp"
#include "glidekit/actuators/moving_mass.hpp"
#include "glidekit/actuators/thruster.hpp"
#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/hydro/coefficient_model.hpp"
#include "glidekit/hydro/drag_buildup.hpp"
#include "glidekit/hydro/hydro_schema.hpp"
#include "glidekit/io/ocean_config.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/ocean/seawater.hpp"
#include "glidekit/ocean/validity.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/sim/steady_turn.hpp"
#include "glidekit/vehicle/hull_volume.hpp"
#include "glidekit/vehicle/vehicle_schema.hpp"

namespace glidekit::study {

using nlohmann::json;

/// The tree a vehicle command reads: the run's (fresh log), or `--vehicle NAME|FILE` as the
/// only section, with the sets applied (cmd_hydro.cpp / cmd_steady.cpp load_tree()).
io::RunTree vehicle_tree(const io::RunTree* run, const std::string& vehicle,
                         const std::vector<std::string>& sets, const char* command) {
  if (vehicle.empty()) {
    if (run) {
      cfg::Node root = run->root();
      for (const std::string& s : sets) io::apply_set(root, s);
      return io::RunTree(std::move(root));
    }
    return io::load_run(std::nullopt, sets);
  }
  if (run)
    throw InputError(
        fmt::format("glidekit {}: give either a run file or --vehicle, not both", command));
  const std::filesystem::path as_file(vehicle);
  const bool is_file = std::filesystem::exists(as_file) && !std::filesystem::is_directory(as_file);
  const std::filesystem::path p =
      is_file ? as_file : io::builtin_file("vehicles", vehicle, ".yaml");
  cfg::Node root = cfg::Node::map({});
  root.set("vehicle", io::load_yaml_file(p));
  for (const std::string& s : sets) io::apply_set(root, s);
  return io::RunTree(std::move(root));
}

namespace {

/// An option of a report outside its range (the CLI checks the same before it calls us; the
/// Python module does not).
void check_option(const char* flag, double x, double lo, double hi, bool lo_open = false) {
  if (!((lo_open ? x > lo : x >= lo) && x <= hi))
    throw InputError(fmt::format("{}: expected a number {} {} {} {}, got {}", flag,
                                 lo_open ? "above" : "from", lo, lo_open ? "and at most" : "to", hi,
                                 x));
}

json vec(const Vector3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

}  // namespace

json hydro_doc(const io::RunTree& tree, double rho, const DragQuery& q) {
  check_option("--density-kg-m3", rho, 900.0, 1100.0);
  check_option("--speed-m-s", q.speed_m_s, 0.0, 10.0, true);
  check_option("--temperature-c", q.temperature_c, ocean::kTemperatureRange.lo,
               ocean::kTemperatureRange.hi);
  check_option("--salinity-psu", q.salinity_psu, ocean::kSalinityRange.lo,
               ocean::kSalinityRange.hi);
  cfg::Reader vr = tree.section("vehicle");
  const io::VehicleConfig vc = io::read_vehicle_config(vr, rho);
  const vehicle::Vehicle& v = *vc.vehicle;
  const auto& model = vc.hydro;
  tree.check_unknown();

  const vehicle::HullProperties& hp = v.hull_properties;
  const double x_mid = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const Vector3 r_mm = vehicle::moving_mass_position(v.moving_mass, x_mid, 0.0);
  const Vector3 r_g = vehicle::center_of_gravity(v, r_mm);
  const Matrix3 I = vehicle::inertia_about_origin(v, r_mm);
  const auto coefs = model->report(rho);

  json doc;
  doc["vehicle"] = v.name;
  doc["hydro_model"] = std::string(model->name());
  doc["density_kg_m3"] = rho;
  doc["length_m"] = hp.length_m;
  doc["max_diameter_m"] = hp.max_diameter_m;
  doc["volume_m3"] = hp.volume_m3;
  doc["displaced_volume_m3"] = v.displaced_volume_m3;
  doc["wetted_area_m2"] = hp.wetted_area_m2;
  doc["frontal_area_m2"] = hp.frontal_area_m2;
  doc["projected_area_m2"] = hp.projected_area_m2;
  doc["center_of_buoyancy_m"] = v.origin_station_m;
  doc["mass_kg"] = v.mass_kg();
  doc["mass_excess_kg"] = vehicle::mass_excess_kg(v, rho);
  doc["center_of_gravity_m"] = vec(r_g);
  doc["moving_mass_x_m"] = x_mid;
  json inertia = json::array();
  for (int i = 0; i < 3; ++i) inertia.push_back(json::array({I(i, 0), I(i, 1), I(i, 2)}));
  doc["inertia_kg_m2"] = inertia;
  json surfaces = json::array();
  for (const auto& s : v.surfaces)
    surfaces.push_back({{"name", s.name},
                        {"planform_area_m2", s.planform_area_m2},
                        {"aspect_ratio", s.aspect_ratio},
                        {"lift_slope_per_rad", s.lift_slope_per_rad},
                        {"position_m", vec(s.r_m)}});
  doc["surfaces"] = surfaces;
  json c = json::object();
  for (const auto& [name, value] : coefs) c[name] = value;
  doc["coefficients"] = c;
  // Drag breakdown of a straight run: the same DragBuildup::forces() the dynamics applies.
  doc["drag_breakdown"] = nullptr;
  if (const auto* cm = dynamic_cast<const hydro::CoefficientModel*>(model.get());
      cm && !cm->drag().empty()) {
    const double nu = ocean::kinematic_viscosity(q.salinity_psu, q.temperature_c, rho);
    const hydro::DragBreakdown b = hydro::drag_breakdown(cm->drag(), q.speed_m_s, rho, nu);
    json lines = json::array();
    for (const auto& l : b.lines)
      lines.push_back({{"name", l.name},
                       {"drag_n", l.drag_n},
                       {"cd_area_m2", l.cd_area_m2},
                       {"cd_on_frontal_area", l.cd_on_frontal_area},
                       {"share", l.share}});
    doc["drag_breakdown"] = {
        {"speed_m_s", b.speed_m_s},
        {"temperature_c", q.temperature_c},
        {"salinity_psu", q.salinity_psu},
        {"density_kg_m3", rho},
        {"kinematic_viscosity_m2_s", nu},
        {"hull_reynolds", b.hull_reynolds},
        {"frontal_area_m2", b.frontal_area_m2},
        {"span_efficiency", cm->drag().options().span_efficiency},
        {"components", lines},
        {"total_drag_n", b.total_n},
        {"total_cd_area_m2", b.total_n / (0.5 * rho * q.speed_m_s * q.speed_m_s)},
        {"cd_on_frontal_area", b.cd_on_frontal_area}};
  }
  return doc;
}

// ---- steady ------------------------------------------------------------------------------

namespace {

struct Row {
  std::string mode;
  double net_mass_kg = 0;
  double angle_deg = 0;
  double speed_m_s = 0;
  analysis::GlideSolution sol;
  std::optional<double> rudder_deg, roll_deg;  // a turn was requested
  std::optional<sim::TurnSolution> turn;
};

void count_one(int given, const char* what) {
  if (given != 1) throw InputError(fmt::format("glidekit steady: give exactly one of {}", what));
}

json num(double x, bool ok) {
  return ok ? json(x) : json(nullptr);
}

// The engine volume a solution needs against the engine's +-range_m3 (vehicle.buoyancy_engine
// .range_m3): within_engine_range, and by how much it is beyond (0 within), cc. A glide that
// needs more than the engine displaces is a solution of the equations, not one the vehicle can
// set; null when the solution is infeasible. Within 0.01 cc of the range counts as within (a
// glide at the engine's stop, as the 6-DOF flies with the engine fully in or out).
void engine_keys(json& j, bool ok, double engine_volume_m3, double range_m3) {
  constexpr double kAtTheStopM3 = 1e-8;  // 0.01 cc
  double beyond = std::abs(engine_volume_m3) - range_m3;
  if (beyond <= kAtTheStopM3) beyond = 0.0;
  j["within_engine_range"] = ok ? json(beyond == 0.0) : json(nullptr);
  j["engine_beyond_range_cc"] = num(beyond * 1e6, ok);
}

// The keys a steady glide and a steady spiral share (analysis::GlideSolution and
// sim::TurnSolution name their fields alike).
template <class Solution>
void glide_keys(json& j, const Solution& s, double range_m3) {
  const bool ok = s.feasible;
  j["feasible"] = ok;
  if (!ok) j["reason"] = s.reason;
  j["speed_m_s"] = num(s.speed_m_s, ok);
  j["horizontal_speed_m_s"] = num(s.horizontal_speed_m_s, ok);
  j["vertical_speed_m_s"] = num(s.vertical_speed_m_s, ok);
  j["angle_of_attack_deg"] = num(s.angle_of_attack_rad * kRadToDeg, ok);
  j["pitch_deg"] = num(s.pitch_rad * kRadToDeg, ok);
  j["glide_angle_deg"] = num(s.glide_angle_rad * kRadToDeg, ok);
  j["net_mass_kg"] = num(s.net_mass_kg, ok);
  j["moving_mass_position_m"] =
      ok && s.moving_mass_position_m ? json(*s.moving_mass_position_m) : json(nullptr);
  j["engine_volume_cc"] = num(s.engine_volume_m3 * 1e6, ok);
  engine_keys(j, ok, s.engine_volume_m3, range_m3);
}

// A steady spiral's row: the wings-level keys (of the spiral) and the turn's.
json turn_json(const sim::TurnSolution& t, double range_m3) {
  const bool ok = t.feasible;
  json j;
  glide_keys(j, t, range_m3);
  j["turn_rate_deg_s"] = num(t.turn_rate_rad_s * kRadToDeg, ok);
  j["turn_radius_m"] = ok && t.turn_radius_m ? json(*t.turn_radius_m) : json(nullptr);
  j["roll_deg"] = num(t.roll_rad * kRadToDeg, ok);
  j["sideslip_deg"] = num(t.sideslip_rad * kRadToDeg, ok);
  j["spiral_stable"] = ok ? json(t.stable) : json(nullptr);
  j["spiral_growth_rate_per_s"] = num(t.growth_rate_per_s, ok);
  return j;
}

json row_json(const Row& r, double range_m3) {
  json j;
  json req = {{"mode", r.mode}};
  if (r.mode == "inverse") {
    req["speed_m_s"] = r.speed_m_s;
    req["glide_angle_deg"] = r.angle_deg;
  } else {
    req["net_mass_kg"] = r.net_mass_kg;
    if (r.mode == "pitch") req["pitch_deg"] = r.angle_deg;
    if (r.mode == "glide-angle") req["glide_angle_deg"] = r.angle_deg;
  }
  if (r.turn) {
    req["rudder_deg"] = *r.rudder_deg;
    req["battery_roll_deg"] = *r.roll_deg;
    j = turn_json(*r.turn, range_m3);
    j["request"] = req;
    return j;
  }
  j["request"] = req;
  glide_keys(j, r.sol, range_m3);
  return j;
}

}  // namespace

/// The request checks the CLI makes before it loads the run (same first error).
void check_steady_request(const SteadyRequest& o) {
  const bool inverse = !o.speed_m_s.empty();
  const int nets = int(!o.net_mass_kg.empty()) + int(!o.net_buoyancy_pct.empty()) +
                   int(!o.net_volume_cc.empty());
  const int angles =
      int(!o.pitch_deg.empty()) + int(!o.glide_angle_deg.empty()) + int(!o.optimize.empty());
  if (inverse) {
    if (nets != 0 || !o.pitch_deg.empty() || !o.optimize.empty() || o.glide_angle_deg.empty())
      throw InputError(
          "glidekit steady: the inverse takes --speed-m-s with --glide-angle-deg only (it "
          "computes the net mass, the pitch and the moving-mass position)");
  } else {
    count_one(nets,
              "--net-mass-kg, --net-buoyancy-pct, --net-volume-cc (or --speed-m-s with "
              "--glide-angle-deg for the inverse)");
    count_one(angles, "--pitch-deg, --glide-angle-deg, --optimize horizontal-speed");
  }
  if (!o.optimize.empty() && o.optimize != "horizontal-speed")
    throw InputError(fmt::format("--optimize: {} not in {{horizontal-speed}}", o.optimize));
  if (o.density_kg_m3) check_option("--density-kg-m3", *o.density_kg_m3, 900.0, 1100.0);
  if (o.depth_m) check_option("--depth-m", *o.depth_m, 0.0, 11000.0);
}

json steady_doc(const io::RunTree& tree, bool vehicle_only, const SteadyRequest& o) {
  const bool inverse = !o.speed_m_s.empty();
  // The water: the run's ocean (the default run's when the tree is a vehicle alone or has no
  // ocean section), at --depth-m or at the surface. Its temperature and salinity give the
  // viscosity (the drag build-up is Reynolds-dependent); its density is the glide's unless
  // --density-kg-m3 is given; at --depth-m the hull is at its volume there (pressure and
  // temperature, vehicle/hull_volume.hpp [E01]), as in the 6-DOF.
  const bool own_ocean = !vehicle_only && io::section_given(tree, "ocean");
  const io::RunTree default_run = own_ocean ? io::RunTree() : io::load_run(std::nullopt);
  cfg::Reader orr = own_ocean ? tree.section("ocean") : default_run.section("ocean");
  const ocean::Ocean sea = io::read_ocean(orr);
  const std::string ocean_name = own_ocean ? "the run's ocean" : "the default run's ocean";
  const double max_depth = sea.bottom_depth_m()
                               ? std::min(*sea.bottom_depth_m(), sea.profile().max_depth_m())
                               : sea.profile().max_depth_m();
  if (o.depth_m) check_option("--depth-m", *o.depth_m, 0.0, max_depth);
  const double depth = o.depth_m.value_or(0.0);
  const ocean::WaterProperties w = sea.water_at(depth);
  const std::string water_name =
      o.depth_m ? fmt::format("{} at {} m", ocean_name, depth) : ocean_name + " at the surface";
  double rho = w.density_kg_m3;
  std::string rho_source = water_name;
  if (o.density_kg_m3) {
    rho = *o.density_kg_m3;
    rho_source = "--density-kg-m3";
  }
  const std::string nu_source =
      fmt::format("{} ({:.2f} degC, {:.2f} psu)", water_name, w.temperature_c, w.salinity_psu);
  const double nu = ocean::kinematic_viscosity(w.salinity_psu, w.temperature_c, rho);
  cfg::Reader vr = tree.section("vehicle");
  const io::VehicleConfig vc = io::read_vehicle_config(vr, rho);
  const auto& model = vc.hydro;
  tree.check_unknown();
  // The glide's vehicle: its displaced volume the hull's at --depth-m (else the reference
  // volume, as analysis::SteadyGlide assumes), and no hull law left, so that the 6-DOF of a
  // steady turn (in water w) sees that same volume.
  vehicle::Vehicle v = *vc.vehicle;
  const double reference_volume = v.displaced_volume_m3;
  if (o.depth_m)
    v.displaced_volume_m3 = vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
  v.hull_compressibility_per_dbar = 0.0;
  v.thermal_expansion_per_c = 0.0;
  const std::string hull_source =
      o.depth_m
          ? fmt::format("compressed to {:.2f} dbar, {:.2f} degC", w.pressure_dbar, w.temperature_c)
          : std::string("reference volume (surface, reference temperature)");

  const analysis::SteadyGlide glide_solver(v, model, rho, nu);
  const double mass = v.mass_kg();
  std::vector<double> m0s;
  for (const double m : o.net_mass_kg) m0s.push_back(m);
  for (const double p : o.net_buoyancy_pct) m0s.push_back(0.01 * p * mass);
  for (const double cc : o.net_volume_cc) m0s.push_back(rho * cc * 1e-6);

  const bool turning = !o.rudder_deg.empty() || !o.roll_deg.empty();
  const std::vector<double> rudders =
      o.rudder_deg.empty() ? std::vector<double>{0.0} : o.rudder_deg;
  const std::vector<double> rolls = o.roll_deg.empty() ? std::vector<double>{0.0} : o.roll_deg;
  // Spirals are flown by the 6-DOF (sim/steady_turn) in the glide's water and with its hull,
  // so a spiral at rudder 0 and roll 0 is the straight glide.
  ocean::WaterProperties turn_water = w;
  turn_water.density_kg_m3 = rho;
  std::vector<Row> rows;
  const auto add = [&](Row r, double mirror) {
    r.net_mass_kg *= mirror;
    r.angle_deg *= mirror;
    const double a = r.angle_deg * kDegToRad;
    if (r.mode == "inverse")
      r.sol = glide_solver.from_speed_and_glide_angle(r.speed_m_s, a);
    else if (r.mode == "pitch")
      r.sol = glide_solver.from_net_mass_and_pitch(r.net_mass_kg, a);
    else if (r.mode == "glide-angle")
      r.sol = glide_solver.from_net_mass_and_glide_angle(r.net_mass_kg, a);
    else
      r.sol = glide_solver.max_horizontal_speed(r.net_mass_kg);
    if (!turning) {
      rows.push_back(std::move(r));
      return;
    }
    // Steady spirals from this glide: its engine volume and moving-mass trim held, each
    // rudder and roll angle (sim/steady_turn).
    for (const double rudder : rudders)
      for (const double roll : rolls) {
        Row t = r;
        t.rudder_deg = rudder;
        t.roll_deg = roll;
        sim::TurnRequest tq;
        tq.vehicle = &v;
        tq.hydro = model.get();
        tq.density_kg_m3 = rho;
        tq.water = turn_water;
        tq.glide = r.sol;
        tq.rudder_rad = rudder * kDegToRad;
        tq.roll_rad = roll * kDegToRad;
        t.turn = sim::solve_turn(tq);
        rows.push_back(std::move(t));
      }
  };
  const auto add_both = [&](const Row& r) {
    add(r, 1.0);
    if (o.both) add(r, -1.0);
  };
  if (inverse) {
    for (const double V : o.speed_m_s)
      for (const double xi : o.glide_angle_deg) add_both({"inverse", 0, xi, V, {}, {}, {}, {}});
  } else {
    for (const double m0 : m0s) {
      if (!o.optimize.empty()) add_both({"horizontal-speed", m0, 0, 0, {}, {}, {}, {}});
      for (const double th : o.pitch_deg) add_both({"pitch", m0, th, 0, {}, {}, {}, {}});
      for (const double xi : o.glide_angle_deg)
        add_both({"glide-angle", m0, xi, 0, {}, {}, {}, {}});
    }
  }
  const analysis::ShallowestGlide dive = glide_solver.shallowest_glide(analysis::Direction::Dive);
  const analysis::ShallowestGlide climb = glide_solver.shallowest_glide(analysis::Direction::Climb);

  json doc;
  doc["vehicle"] = v.name;
  doc["hydro_model"] = std::string(model->name());
  doc["mass_kg"] = mass;
  doc["density_kg_m3"] = rho;
  doc["density_source"] = rho_source;
  doc["depth_m"] = o.depth_m ? json(*o.depth_m) : json(nullptr);
  doc["water"] = {{"source", water_name},
                  {"temperature_c", w.temperature_c},
                  {"salinity_psu", w.salinity_psu},
                  {"pressure_dbar", w.pressure_dbar},
                  {"density_kg_m3", w.density_kg_m3}};
  doc["turning"] = turning;
  doc["kinematic_viscosity_m2_s"] = nu;
  doc["viscosity_source"] = nu_source;
  doc["hull_volume_m3"] = v.displaced_volume_m3;
  doc["hull_reference_volume_m3"] = reference_volume;
  doc["hull_source"] = hull_source;
  doc["engine_range_cc"] = v.buoyancy_engine.range_m3 * 1e6;
  doc["shallowest_dive_deg"] = num(dive.glide_angle_rad * kRadToDeg, dive.feasible);
  doc["shallowest_climb_deg"] = num(climb.glide_angle_rad * kRadToDeg, climb.feasible);
  json arr = json::array();
  for (const Row& r : rows) arr.push_back(row_json(r, v.buoyancy_engine.range_m3));
  doc["rows"] = arr;
  return doc;
}

// ---- ocean -------------------------------------------------------------------------------

json ocean_doc(const io::RunTree& tree, const OceanRequest& q) {
  const std::optional<double> mass_kg_opt = q.vehicle_mass_kg, volume_m3_opt = q.vehicle_volume_m3,
                              step_m = q.step_m;
  const bool rigid_hull = q.rigid_hull;
  if (mass_kg_opt && volume_m3_opt)
    throw InputError("--vehicle-mass-kg excludes --vehicle-volume-m3");
  const auto positive = [](const std::optional<double>& x, const char* flag) {
    if (x && !(*x > 0.0 && std::isfinite(*x)))
      throw InputError(fmt::format("{}: expected a positive number, got {}", flag, *x));
  };
  positive(mass_kg_opt, "--vehicle-mass-kg");
  positive(volume_m3_opt, "--vehicle-volume-m3");
  positive(step_m, "--step-m");

  cfg::Reader orr = tree.section("ocean");
  const ocean::Ocean sea = io::read_ocean(orr);
  tree.check_unknown();

  std::optional<vehicle::Vehicle> veh;
  const cfg::Node* vnode = tree.root().find("vehicle");
  // A run file without a vehicle section flies the default run's vehicle (README, "A run"),
  // so the table uses it too.
  if (vnode && vnode->is_map() && !vnode->entries().empty()) {
    cfg::Reader vr(*vnode, "vehicle", std::make_shared<cfg::ReadLog>());
    veh = vehicle::read_vehicle(vr);
  }

  const ocean::WaterProperties w0 = sea.water_at(0.0);
  const double rho0 = w0.density_kg_m3;
  double mass_kg = 60.0;
  std::string mass_source = "default (the seed paper's 60 kg glider)";
  if (mass_kg_opt) {
    mass_kg = *mass_kg_opt;
    mass_source = "--vehicle-mass-kg";
  } else if (volume_m3_opt) {
    mass_kg = *volume_m3_opt * rho0;
    mass_source = "--vehicle-volume-m3";
  } else if (veh) {
    mass_kg = veh->mass_kg();
    mass_source = fmt::format("vehicle '{}' of the run", veh->name);
  }
  const double volume0_m3 = volume_m3_opt ? *volume_m3_opt : mass_kg / rho0;
  double kappa = 0.0, alpha_t = 0.0;
  std::string hull_source = "rigid (the run has no vehicle)";
  if (rigid_hull) {
    hull_source = "rigid (--rigid-hull)";
  } else if (veh) {
    kappa = veh->hull_compressibility_per_dbar;
    alpha_t = veh->thermal_expansion_per_c;
    hull_source = fmt::format("vehicle '{}' of the run", veh->name);
  }

  const ocean::Profile& prof = sea.profile();
  std::vector<double> depths{0.0};
  if (step_m) {
    // A table a reader can use: at most kMaxOceanRows rows (a step of 1e-6 m over a 1000 m
    // profile would be 10^9 rows, gigabytes and minutes).
    constexpr double kMaxOceanRows = 100000;
    if (prof.max_depth_m() / *step_m > kMaxOceanRows)
      throw InputError(fmt::format(
          "--step-m: {} m gives {:.3g} rows over the profile's {} m; at most {:.0f} (a step of at "
          "least {:.3g} m)",
          *step_m, prof.max_depth_m() / *step_m, prof.max_depth_m(), kMaxOceanRows,
          prof.max_depth_m() / kMaxOceanRows));
    for (int k = 1;; ++k) {
      const double z = k * *step_m;
      if (z > prof.max_depth_m() + 1e-9) break;
      depths.push_back(z);
    }
    if (depths.back() < prof.max_depth_m() - 1e-9) depths.push_back(prof.max_depth_m());
  } else {
    for (double z : prof.depth_m())
      if (z > 0.0) depths.push_back(z);
  }

  json doc;
  doc["ocean"] = {{"eos", ocean::eos_name(sea.eos())},
                  {"latitude_deg", sea.origin().latitude_deg},
                  {"longitude_deg", sea.origin().longitude_deg},
                  {"profile",
                   {{"source", prof.source()},
                    {"note", prof.note()},
                    {"levels", prof.size()},
                    {"min_depth_m", prof.min_depth_m()},
                    {"max_depth_m", prof.max_depth_m()},
                    {"interpolation", ocean::to_string(prof.options().interpolation)},
                    {"extrapolate", ocean::to_string(prof.options().extrapolate)}}}};
  if (sea.bottom_depth_m()) doc["ocean"]["bottom_depth_m"] = *sea.bottom_depth_m();
  doc["vehicle"] = {{"mass_kg", mass_kg},
                    {"mass_source", mass_source},
                    {"volume_at_surface_m3", volume0_m3},
                    {"hull", hull_source},
                    {"hull_compressibility_per_dbar", kappa},
                    {"thermal_expansion_per_c", alpha_t}};
  json arr = json::array();
  for (double z : depths) {
    const ocean::WaterProperties w = sea.water_at(z);
    const double v =
        volume0_m3 * vehicle::hull_volume_ratio(kappa, alpha_t, w.pressure_dbar - w0.pressure_dbar,
                                                w.temperature_c - w0.temperature_c);
    arr.push_back({{"depth_m", z},
                   {"pressure_dbar", w.pressure_dbar},
                   {"temperature_c", w.temperature_c},
                   {"salinity_psu", w.salinity_psu},
                   {"density_kg_m3", w.density_kg_m3},
                   {"buoyancy_change_g", 1000.0 * (w.density_kg_m3 * v - rho0 * volume0_m3)}});
  }
  doc["rows"] = std::move(arr);
  return doc;
}

}  // namespace glidekit::study
