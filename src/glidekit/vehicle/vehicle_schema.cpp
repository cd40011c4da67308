// The `vehicle:` section: description => Vehicle (geometry and mass properties), validated.
#include "glidekit/vehicle/vehicle_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "glidekit/core/error.hpp"

namespace glidekit::vehicle {

namespace {

// Physical bounds of the keys: lengths on a vehicle (a glider is 1-3 m long, the largest AUVs
// about 20 m), masses (a glider 50-100 kg, the largest AUVs tens of tonnes), inertias.
const cfg::Num kLength = cfg::range_open_low(0.0, 100.0);
const cfg::Num kLength0 = cfg::range(0.0, 100.0);
const cfg::Num kOffset = cfg::range(-100.0, 100.0);
const cfg::Num kMass = cfg::range(0.0, 1e5);
const cfg::Num kInertia = cfg::range(0.0, 1e7);

struct HullRead {
  HullProfile profile;
  std::optional<double> volume_override, cb_override;
  double compressibility = 0, thermal = 0, t_ref = 10;
};

HullRead read_hull(cfg::Reader& h) {
  HullRead out;
  const std::string type = h.choice("type", {"myring", "table", "cylinder"});
  try {
    if (type == "myring") {
      MyringParams p;
      p.a_m = h.number("a_m", kLength);
      p.a_offset_m = h.number_or("a_offset_m", 0.0, kLength0);
      p.b_m = h.number("b_m", kLength0);
      p.c_m = h.number("c_m", kLength);
      p.c_offset_m = h.number_or("c_offset_m", 0.0, kLength0);
      p.n = h.number_or("n", 2.0, cfg::range_open_low(0.0, 10.0));
      p.theta_rad = h.number("tail_angle_deg", cfg::range(0.0, 80.0)) * kDegToRad;
      p.d_m = h.number("diameter_m", kLength);
      if (p.a_offset_m >= p.a_m) h.fail("a_offset_m", "must be shorter than the nose length a_m");
      if (p.c_offset_m >= p.c_m) h.fail("c_offset_m", "must be shorter than the tail length c_m");
      out.profile = HullProfile::myring(p);
      // The tail cubic must stay inside [0, d/2]: a steep tail angle on a short tail makes
      // it bulge or cross the axis.
      for (int i = 0; i <= 200; ++i) {
        const double s = p.a_m + p.b_m - p.a_offset_m + (p.c_m - p.c_offset_m) * i / 200.0;
        const double r = out.profile.radius(s);
        if (r < -1e-12 || r > 0.5 * p.d_m + 1e-12)
          h.fail("tail_angle_deg",
                 fmt::format("the Myring tail of length c_m = {} m and this angle leaves the "
                             "range 0..d/2 (radius {:.4f} m at station {:.3f} m); use a smaller "
                             "tail angle or a longer tail",
                             p.c_m, r, s));
      }
    } else if (type == "table") {
      std::vector<double> s = h.numbers("station_m", kLength0);
      std::vector<double> r = h.numbers("radius_m", kLength0, s.size());
      if (s.front() != 0.0) h.fail("station_m", "the first station must be 0 (the nose tip)");
      for (std::size_t i = 1; i < s.size(); ++i)
        if (!(s[i] > s[i - 1]))
          h.fail("station_m", fmt::format("stations must increase strictly; entry {} ({}) does "
                                          "not exceed entry {} ({})",
                                          i, s[i], i - 1, s[i - 1]));
      out.profile = HullProfile::table(std::move(s), std::move(r));
    } else {
      const double L = h.number("length_m", kLength);
      const double d = h.number("diameter_m", kLength);
      out.profile = HullProfile::table({0.0, L}, {0.5 * d, 0.5 * d});
    }
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.find(h.path()) != std::string::npos) throw;
    h.fail_here(msg);
  }
  out.compressibility = h.number_or("compressibility_per_dbar", 0.0, cfg::range(0.0, 1e-3));
  out.thermal = h.number_or("thermal_expansion_per_c", 0.0, cfg::range(-1e-3, 1e-3));
  out.t_ref = h.number_or("reference_temperature_c", 10.0, cfg::range(-5.0, 40.0));
  out.volume_override = h.optional_number("displaced_volume_m3", cfg::range_open_low(0.0, 1e4));
  out.cb_override = h.optional_number("center_of_buoyancy_station_m", kLength);
  if (out.cb_override && *out.cb_override >= out.profile.length())
    h.fail("center_of_buoyancy_station_m",
           fmt::format("must lie within the hull (length {:.4f} m)", out.profile.length()));
  return out;
}

SurfaceSpec read_surface(cfg::Reader& s, bool is_wing) {
  SurfaceSpec out;
  out.is_wing = is_wing;
  out.name = s.string("name");
  out.vertical = s.boolean_or("vertical", false);
  out.panels = static_cast<int>(s.integer_or("panels", 2, 1, 2));
  out.span_m = s.number("span_m", kLength);
  out.root_chord_m = s.number("root_chord_m", kLength);
  out.tip_chord_m = s.number_or("tip_chord_m", out.root_chord_m, kLength);
  out.sweep_rad = s.number_or("sweep_deg", 0.0, cfg::range(-60.0, 70.0)) * kDegToRad;
  out.station_le_m = s.number("station_m", kLength0);
  out.z_m = s.number_or("z_m", 0.0, kOffset);
  if (auto a = s.optional_number("lift_slope_per_rad", cfg::range_open_low(0.0, 12.6)))
    out.lift_slope_per_rad = *a;
  out.movable = s.boolean_or("movable", false);
  out.max_deflection_rad =
      s.number_or("max_deflection_deg", out.movable ? 30.0 : 0.0, cfg::range(0.0, 60.0)) *
      kDegToRad;
  return out;
}

Vector3 read_position(cfg::Reader& r, const char* what, double origin_station,
                      std::optional<Vector3> fallback) {
  if (r.has("position_m")) {
    std::vector<double> p = r.numbers("position_m", kOffset, 3);
    if (p[0] < 0)
      r.fail("position_m", fmt::format("the station (first value) of {} must be >= 0, "
                                       "got {}",
                                       what, p[0]));
    return Vector3(origin_station - p[0], p[1], p[2]);
  }
  if (r.has("station_m") || !fallback) {
    const double s = r.number("station_m", kLength0);
    return Vector3(origin_station - s, 0.0, 0.0);
  }
  r.optional_numbers("position_m", kOffset, 3);  // record the keys for the docs
  r.optional_number("station_m", kLength0);
  return *fallback;
}

}  // namespace

Vehicle read_vehicle(cfg::Reader& r) {
  Vehicle v;
  v.name = r.string("name");

  // --- hull: profile, integrated properties, body origin at the CB.
  cfg::Reader hr = r.section("hull");
  HullRead hull = read_hull(hr);
  v.hull = hull.profile;
  v.hull_properties = hull_properties(v.hull);
  v.hull_compressibility_per_dbar = hull.compressibility;
  v.thermal_expansion_per_c = hull.thermal;
  v.reference_temperature_c = hull.t_ref;
  v.origin_station_m = hull.cb_override.value_or(v.hull_properties.center_of_buoyancy_station_m);
  v.displaced_volume_m3 = hull.volume_override.value_or(v.hull_properties.volume_m3);
  v.r_b_m = Vector3::Zero();
  const double L = v.hull.length();

  // --- lifting surfaces.
  for (const char* key : {"wings", "fins"}) {
    std::vector<cfg::Reader> list = r.list(key);
    for (cfg::Reader& s : list) {
      SurfaceSpec spec = read_surface(s, std::string_view(key) == "wings");
      if (spec.station_le_m + spec.root_chord_m > L + 1e-9)
        s.fail("station_m", fmt::format("the root chord ({} m from station {} m) runs past the "
                                        "tail of the hull (length {:.4f} m)",
                                        spec.root_chord_m, spec.station_le_m, L));
      LiftingSurface surf = make_lifting_surface(spec, v.hull, v.origin_station_m);
      if (!(surf.exposed_span_m > 0))
        s.fail("span_m", fmt::format("the surface does not reach out of the hull (hull radius "
                                     "{:.4f} m at its root, semispan {:.4f} m)",
                                     surf.root_radius_m, surf.semispan_m));
      v.surfaces.push_back(std::move(surf));
    }
  }

  // --- drag-only appendages (hydro/drag_buildup.hpp): C_D A and where the drag acts.
  std::vector<cfg::Reader> apps = r.list("appendages");
  for (cfg::Reader& a : apps) {
    Appendage ap;
    ap.name = a.string("name");
    ap.cd_area_m2 = a.number("cd_area_m2", cfg::range_open_low(0.0, 100.0));
    ap.r_m = read_position(a, "an appendage", v.origin_station_m, std::nullopt);
    if (v.origin_station_m - ap.r_m.x() > L + 0.5)
      a.fail("position_m", fmt::format("the station {:.3f} m lies more than 0.5 m aft of the tail "
                                       "(hull length {:.4f} m)",
                                       v.origin_station_m - ap.r_m.x(), L));
    v.appendages.push_back(std::move(ap));
  }

  // --- fixed masses.
  double m_fixed = 0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 inertia = Matrix3::Zero();
  const auto add_component = [&](MassComponent mc) {
    m_fixed += mc.mass_kg;
    first_moment += mc.mass_kg * mc.r_m;
    // Parallel-axis theorem (Fossen 2021, eq. 3.37): I_O = I_C + m (|r|^2 I - r r^T).
    inertia += mc.inertia_kg_m2 + mc.mass_kg * (mc.r_m.squaredNorm() * Matrix3::Identity() -
                                                mc.r_m * mc.r_m.transpose());
    v.components.push_back(std::move(mc));
  };
  std::vector<cfg::Reader> comps = r.list("components");
  for (cfg::Reader& c : comps) {
    MassComponent mc;
    mc.name = c.string("name");
    mc.mass_kg = c.number("mass_kg", kMass);
    mc.r_m = read_position(c, "a component", v.origin_station_m, std::nullopt);
    if (auto box = c.optional_numbers("box_m", kLength0, 3))
      mc.inertia_kg_m2 = box_inertia(mc.mass_kg, Vector3((*box)[0], (*box)[1], (*box)[2]));
    if (auto I = c.optional_numbers("inertia_kg_m2", kInertia, 3)) {
      if (c.has("box_m")) c.fail("inertia_kg_m2", "give either box_m or inertia_kg_m2, not both");
      mc.inertia_kg_m2 = Vector3((*I)[0], (*I)[1], (*I)[2]).asDiagonal();
    }
    add_component(std::move(mc));
  }

  // --- a battery made of cells (`battery:` with cell_mass_kg and packs): each fixed pack is a
  // mass component of (cells x cell mass) at its position; the moving pack is the moving mass.
  // Energy (cells x V x Ah) is read by actuators::read_battery from the same map.
  double moving_pack_kg = -1;  // < 0: no moving pack
  if (auto br = r.optional_section("battery"); br && br->has("cell_mass_kg") && !br->has("packs"))
    br->fail("cell_mass_kg", "cells that weigh need packs: (where the cells are)");
  if (auto br = r.optional_section("battery"); br && br->has("packs")) {
    if (br->has("capacity_wh"))
      br->fail("packs",
               "packs of cells need the battery given as cells (cells, cell_voltage_v, "
               "cell_capacity_ah, cell_mass_kg), not capacity_wh");
    BatteryLayout b;
    // The same default and range as actuators::read_battery (the [Seed]'s 400 cells).
    b.cells = br->integer_or("cells", 400, 1, 100000);
    // A cell: an 18650 weighs 45-50 g, the largest pouch and prismatic cells ~1-2 kg.
    b.cell_mass_kg = br->number("cell_mass_kg", cfg::range_open_low(0.0, 10.0));
    std::vector<cfg::Reader> packs = br->list("packs");
    std::int64_t counted = 0;
    std::optional<std::size_t> rest;  // the one pack without `cells`: what the others leave
    std::vector<std::int64_t> counts(packs.size(), 0);
    for (std::size_t i = 0; i < packs.size(); ++i) {
      if (packs[i].has("cells")) {
        counts[i] = packs[i].integer("cells", 0, 100000);
        counted += counts[i];
      } else if (rest) {
        packs[i].fail_here(
            "only one pack may leave out `cells` (it takes the cells the others "
            "leave of battery.cells)");
      } else {
        rest = i;
      }
    }
    if (rest) {
      if (counted > b.cells)
        br->fail("cells", fmt::format("the packs with `cells` hold {} cells, more than "
                                      "battery.cells ({}), and one pack takes the rest",
                                      counted, b.cells));
      counts[*rest] = b.cells - counted;
    } else if (counted != b.cells) {
      if (br->has("cells"))
        br->fail("cells", fmt::format("the packs hold {} cells in all, not battery.cells ({})",
                                      counted, b.cells));
      b.cells = counted;  // no total given: the packs' sum
    }
    for (std::size_t i = 0; i < packs.size(); ++i) {
      cfg::Reader& pr = packs[i];
      const std::string name = pr.string("name");
      const double mass = static_cast<double>(counts[i]) * b.cell_mass_kg;
      if (pr.boolean_or("moving", false)) {
        if (moving_pack_kg >= 0) pr.fail("moving", "only one pack can be the moving pack");
        if (!r.has("moving_mass"))
          pr.fail("moving", "a moving pack needs a moving_mass: section (its travel)");
        moving_pack_kg = mass;
        b.moving_cells = counts[i];
        continue;
      }
      MassComponent mc;
      mc.name = "battery: " + name;
      mc.mass_kg = mass;
      mc.r_m = read_position(pr, "a battery pack", v.origin_station_m, std::nullopt);
      if (auto box = pr.optional_numbers("box_m", kLength0, 3))
        mc.inertia_kg_m2 = box_inertia(mc.mass_kg, Vector3((*box)[0], (*box)[1], (*box)[2]));
      add_component(std::move(mc));
    }
    v.battery = b;
  }

  // --- the trim ballast (`ballast:`): a fixed mass `glidekit trim` sizes and places.
  if (auto bl = r.optional_section("ballast")) {
    MassComponent mc;
    mc.name = bl->string_or("name", "trim ballast");
    mc.mass_kg = bl->number("mass_kg", kMass);
    mc.r_m = read_position(*bl, "the ballast", v.origin_station_m, std::nullopt);
    v.ballast = mc;
    add_component(std::move(mc));
  }
  v.fixed_mass_kg = m_fixed;
  v.r_g_fixed_m = m_fixed > 0 ? Vector3(first_moment / m_fixed) : Vector3::Zero();
  v.inertia_fixed_kg_m2 = inertia;

  // --- moving mass.
  if (auto mr = r.optional_section("moving_mass")) {
    MovingMass& mm = v.moving_mass;
    if (moving_pack_kg >= 0) {
      if (mr->has("mass_kg"))
        mr->fail(
            "mass_kg",
            "the battery's moving pack is the moving mass (its cells times "
            "battery.cell_mass_kg); give either moving_mass.mass_kg or a moving pack, not both");
      mm.mass_kg = moving_pack_kg;
    } else {
      mm.mass_kg = mr->number("mass_kg", kMass);
    }
    double s_min = 0, s_max = 0;
    if (mr->has("travel_m")) {
      const double travel = mr->number("travel_m", kLength0);
      const double centre = mr->number("station_m", kLength0);
      s_min = centre - 0.5 * travel;
      s_max = centre + 0.5 * travel;
    } else {
      s_min = mr->number("station_min_m", kLength0);
      s_max = mr->number("station_max_m", kLength0);
      if (s_max < s_min)
        mr->fail("station_max_m", fmt::format("must not be less than station_min_m ({})", s_min));
    }
    // Body x decreases aft: the forward limit (smallest station) is x_max.
    mm.x_max_m = v.origin_station_m - s_min;
    mm.x_min_m = v.origin_station_m - s_max;
    mm.y_m = mr->number_or("y_m", 0.0, kOffset);
    mm.z_m = mr->number_or("z_m", 0.0, kOffset);
    mm.roll_radius_m = mr->number_or("roll_radius_m", 0.0, kLength0);
    mm.max_roll_rad = mr->number_or("max_roll_deg", 0.0, cfg::range(0.0, 180.0)) * kDegToRad;
    // The travel must stay inside the hull, at both ends and at full roll.
    for (double s : {s_min, s_max}) {
      const double r_hull = v.hull.radius(s);
      double radial = 0;
      for (double roll : {-mm.max_roll_rad, 0.0, mm.max_roll_rad}) {
        const Vector3 p = moving_mass_position(mm, v.origin_station_m - s, roll);
        radial = std::max(radial, std::hypot(p.y(), p.z()));
      }
      if (s <= 0 || s >= L || radial >= r_hull)
        mr->fail_here(
            fmt::format("the moving-mass travel leaves the hull: at station {:.4f} m its "
                        "CG is {:.4f} m from the axis, where the hull (length {:.4f} m) "
                        "has radius {:.4f} m",
                        s, radial, L, r_hull));
    }
  }

  // --- buoyancy engine and thruster.
  if (auto br = r.optional_section("buoyancy_engine")) {
    v.buoyancy_engine.range_m3 = br->number("range_m3", cfg::range(0.0, 1e4));
    v.buoyancy_engine.r_m =
        read_position(*br, "the buoyancy engine", v.origin_station_m, Vector3::Zero());
    if (v.buoyancy_engine.range_m3 >= v.displaced_volume_m3)
      br->fail("range_m3", fmt::format("the half-range {} m3 is not smaller than the displaced "
                                       "volume {:.5f} m3",
                                       v.buoyancy_engine.range_m3, v.displaced_volume_m3));
  }
  if (auto tr = r.optional_section("thruster")) {
    Thruster t;
    t.r_m = read_position(*tr, "the thruster", v.origin_station_m, std::nullopt);
    std::vector<double> axis = tr->optional_numbers("axis", cfg::range(-1.0, 1.0), 3)
                                   .value_or(std::vector<double>{1.0, 0.0, 0.0});
    Vector3 a(axis[0], axis[1], axis[2]);
    if (!(a.norm() > 1e-9)) tr->fail("axis", "must be a non-zero direction");
    t.axis = a.normalized();
    v.thruster = t;
  }

  // --- steering: a rudder (a movable vertical fin) or the battery's roll; default: the rudder
  // when there is one, else the roll when the moving mass can roll, else none.
  {
    const bool has_rudder = std::any_of(v.surfaces.begin(), v.surfaces.end(), [](const auto& s) {
      return s.movable && s.vertical && s.max_deflection_rad > 0;
    });
    const bool can_roll = v.moving_mass.mass_kg > 0 && v.moving_mass.max_roll_rad > 0 &&
                          v.moving_mass.roll_radius_m > 0;
    const std::string fallback = has_rudder ? "rudder" : can_roll ? "roll" : "none";
    const std::string s = r.choice_or("steering", {"rudder", "roll", "none"}, fallback);
    if (s == "rudder" && !has_rudder)
      r.fail("steering",
             "steering by rudder needs a movable vertical fin (fins: [{vertical: true, movable: "
             "true, max_deflection_deg: ...}])");
    if (s == "roll" && !can_roll)
      r.fail("steering",
             "steering by roll needs a moving mass that rolls (moving_mass: roll_radius_m > 0 "
             "and max_roll_deg > 0)");
    v.steering = s == "rudder" ? Steering::rudder : s == "roll" ? Steering::roll : Steering::none;
  }

  // --- whole-vehicle checks: mass, CG inside the hull and below the CB, trim reachable.
  if (!(v.mass_kg() > 0)) r.fail("components", "the vehicle has no mass (give components)");
  const double x_mm_mid = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const Vector3 r_g = center_of_gravity(v, moving_mass_position(v.moving_mass, x_mm_mid, 0.0));
  const double s_g = v.origin_station_m - r_g.x();
  const double r_hull_g = v.hull.radius(s_g);
  if (s_g <= 0 || s_g >= L || std::hypot(r_g.y(), r_g.z()) >= r_hull_g)
    r.fail("components",
           fmt::format("the centre of gravity (station {:.4f} m, y {:.4f} m, z {:.4f} m, moving "
                       "mass at mid-travel) lies outside the hull (length {:.4f} m, radius {:.4f} "
                       "m there)",
                       s_g, r_g.y(), r_g.z(), L, r_hull_g));
  // Decision (docs/vehicles.md): a CG at or above the CB gives no righting moment in pitch
  // and roll, so no trim is stable; such a layout is rejected, not warned about.
  if (!(r_g.z() > 0))
    r.fail("components",
           fmt::format("the centre of gravity is {:.1f} mm {} the centre of buoyancy; it must lie "
                       "below it (z_g > 0) for a statically stable vehicle",
                       std::abs(r_g.z()) * 1e3, r_g.z() < 0 ? "above" : "level with"));
  if (v.moving_mass.mass_kg > 0) {
    const double m = v.mass_kg();
    const double xg_lo =
        (v.fixed_mass_kg * v.r_g_fixed_m.x() + v.moving_mass.mass_kg * v.moving_mass.x_min_m) / m;
    const double xg_hi =
        (v.fixed_mass_kg * v.r_g_fixed_m.x() + v.moving_mass.mass_kg * v.moving_mass.x_max_m) / m;
    if (xg_lo > 1e-9 || xg_hi < -1e-9)
      r.fail(
          "moving_mass",
          fmt::format("the moving mass cannot bring the centre of gravity under the centre of "
                      "buoyancy (station {:.4f} m): over its travel the CG station runs from "
                      "{:.4f} to {:.4f} m; move the fixed masses or the travel",
                      v.origin_station_m, v.origin_station_m - xg_hi, v.origin_station_m - xg_lo));
  }
  return v;
}

}  // namespace glidekit::vehicle
