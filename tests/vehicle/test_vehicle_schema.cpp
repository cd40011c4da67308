// The `vehicle:` schema: built-in vehicles, mass properties, and impossible layouts rejected.
#include <gtest/gtest.h>

#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/vehicle/vehicle_schema.hpp"
#include "yaml_tree.hpp"

namespace glidekit::vehicle {
namespace {

struct Loaded {
  cfg::Node root;
  Vehicle v;
};

Vehicle read_builtin(const std::string& name) {
  const std::string path = std::string(GLIDEKIT_SOURCE_DATA_DIR) + "/vehicles/" + name + ".yaml";
  const cfg::Node root = testing::yaml_file(path);
  cfg::Reader r(root, "vehicle");
  Vehicle v = read_vehicle(r);
  r.raw("hydro");                              // read by the hydro module
  if (auto b = r.optional_section("battery"))  // its energy keys: actuators::read_battery
    for (const char* k : {"cell_voltage_v", "cell_capacity_ah", "capacity_wh", "usable_fraction"})
      b->raw(k);
  if (auto h = r.optional_section("hotel"))  // actuators::read_hotel
    for (const char* k : {"power_w", "dive_w", "climb_w", "surface_w"}) h->raw(k);
  r.raw("depth_rating_m");  // read by io (the run's depths against it)
  r.log()->check_unknown(root, "vehicle");
  return v;
}

Vehicle read_text(const std::string& yaml) {
  const cfg::Node root = testing::yaml_text(yaml, "bad.yaml");
  cfg::Reader r(root, "vehicle");
  return read_vehicle(r);
}

std::string error_of(const std::string& yaml) {
  try {
    read_text(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(VehicleSchema, RemusMassPropertiesAreTheThesis) {
  const Vehicle v = read_builtin("remus100");
  EXPECT_DOUBLE_EQ(v.origin_station_m, 0.611);
  EXPECT_NEAR(v.mass_kg(), 30.51, 1e-12);
  const Vector3 r_g = center_of_gravity(v, Vector3::Zero());
  EXPECT_NEAR(r_g.x(), 0.0, 1e-12);
  EXPECT_NEAR(r_g.z(), 0.0196, 1e-12);
  const Matrix3 I = inertia_about_origin(v, Vector3::Zero());
  EXPECT_NEAR(I(0, 0), 0.177, 1e-6);
  EXPECT_NEAR(I(1, 1), 3.45, 1e-6);
  EXPECT_NEAR(I(2, 2), 3.45, 1e-6);
  // W = 299 N, B = 306 N at 1030 kg/m3 (Prestero 2001): about 0.7 kg buoyant.
  EXPECT_NEAR(v.mass_kg() * kGravity, 299.0, 0.5);
  EXPECT_NEAR(1030.0 * v.displaced_volume_m3 * kGravity, 306.0, 0.05);
  EXPECT_NEAR(mass_excess_kg(v, 1030.0), 30.51 - 1030.0 * 0.030294, 1e-9);
  ASSERT_EQ(v.surfaces.size(), 2u);
  EXPECT_TRUE(v.thruster.has_value());
}

TEST(VehicleSchema, EastSeaGliderIsNeutralStableAndTrims) {
  const Vehicle v = read_builtin("east-sea-60kg");
  EXPECT_NEAR(v.mass_kg(), 60.0, 1e-9);
  // Neutral at the surface of the East Sea in summer (1023 kg/m3) within 100 g.
  EXPECT_NEAR(mass_excess_kg(v, 1023.0), 0.0, 0.1);
  // +/-600 cc is about 1 % of the displacement (paper).
  EXPECT_NEAR(v.buoyancy_engine.range_m3 / v.displaced_volume_m3, 0.01, 0.0005);
  // 15 cm of travel, 10 kg.
  EXPECT_NEAR(v.moving_mass.x_max_m - v.moving_mass.x_min_m, 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(v.moving_mass.mass_kg, 10.0);
  // CG 5-15 mm below the CB, and at mid-travel within 2 mm of under it (near-zero pitch).
  const double x_mid = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const Vector3 r_g = center_of_gravity(v, moving_mass_position(v.moving_mass, x_mid, 0.0));
  EXPECT_GT(r_g.z(), 0.005);
  EXPECT_LT(r_g.z(), 0.015);
  EXPECT_NEAR(r_g.x(), 0.0, 0.002);
  EXPECT_NEAR(neutral_moving_mass_x(v), x_mid, 0.015);
  // Wings and a movable rudder.
  int wings = 0, rudders = 0;
  for (const auto& s : v.surfaces) {
    wings += s.is_wing;
    rudders += s.vertical && s.movable;
  }
  EXPECT_EQ(wings, 1);
  EXPECT_EQ(rudders, 1);
  // Inertia tensor about the CB: positive definite and plausible for a 60 kg, 1.5 m body.
  const Matrix3 I = inertia_about_origin(v, moving_mass_position(v.moving_mass, x_mid, 0.0));
  EXPECT_GT(I(0, 0), 0.2);
  EXPECT_LT(I(0, 0), 2.0);
  EXPECT_GT(I(1, 1), 5.0);
  EXPECT_LT(I(1, 1), 20.0);
}

TEST(VehicleSchema, SlocumLikeHasLeonardGraverMassProperties) {
  const Vehicle v = read_builtin("slocum-like");
  EXPECT_NEAR(v.fixed_mass_kg, 41.0, 1e-12);  // hull 40 + ballast 1
  EXPECT_NEAR(v.moving_mass.mass_kg, 9.0, 1e-12);
  EXPECT_NEAR(v.displaced_volume_m3 * 1025.0, 50.0, 1e-3);
  EXPECT_NEAR(mass_excess_kg(v, 1025.0), 0.0, 1e-3);
  EXPECT_NEAR(v.moving_mass.z_m, 0.05, 1e-12);
  const Matrix3 I = inertia_about_origin(v, Vector3(0, 0, 0));
  EXPECT_NEAR(I(0, 0), 4.0, 1e-12);
  // The movable mass at r_p3 adds m r_p3^2 about y and x when it is off the origin.
  const Matrix3 I2 = inertia_about_origin(v, Vector3(0, 0, 0.05));
  EXPECT_NEAR(I2(1, 1), 12.0 + 9.0 * 0.0025, 1e-12);
}

TEST(VehicleSchema, MovingMassRollRotatesToStarboard) {
  MovingMass mm;
  mm.z_m = 0.05;
  mm.roll_radius_m = 0.04;
  const Vector3 p = moving_mass_position(mm, 0.1, 0.5);
  EXPECT_NEAR(p.y(), 0.04 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(p.z(), 0.05 - 0.04 * (1 - std::cos(0.5)), 1e-15);
}

const char* kGood = R"(
name: test
hull: {type: cylinder, length_m: 1.0, diameter_m: 0.2}
components:
  - {name: shell, mass_kg: 20, position_m: [0.5, 0, 0.01]}
moving_mass: {mass_kg: 5, travel_m: 0.1, station_m: 0.5, z_m: 0.02}
)";

TEST(VehicleSchema, AGoodLayoutLoads) {
  const Vehicle v = read_text(kGood);
  EXPECT_NEAR(v.mass_kg(), 25.0, 1e-12);
  EXPECT_NEAR(v.origin_station_m, 0.5, 1e-12);
}

TEST(VehicleSchema, AppendagesLoadInBodyCoordinatesAndBadOnesSayWhere) {
  const Vehicle v = read_text(std::string(kGood) +
                              "appendages:\n"
                              "  - {name: mast, cd_area_m2: 0.004, position_m: [0.8, 0.0, -0.3]}\n"
                              "  - {name: ctd, cd_area_m2: 0.0016, station_m: 0.3}\n");
  ASSERT_EQ(v.appendages.size(), 2u);
  EXPECT_EQ(v.appendages[0].name, "mast");
  EXPECT_NEAR(v.appendages[0].cd_area_m2, 0.004, 1e-15);
  EXPECT_NEAR(v.appendages[0].r_m.x(), 0.5 - 0.8, 1e-12);  // x = station_CB - station
  EXPECT_NEAR(v.appendages[0].r_m.z(), -0.3, 1e-12);
  EXPECT_NEAR(v.appendages[1].r_m.x(), 0.2, 1e-12);
  // A negative drag area: file:line and the key path.
  std::string e = error_of(std::string(kGood) +
                           "appendages:\n"
                           "  - {name: mast, cd_area_m2: -0.004, position_m: [0.8, 0, -0.3]}\n");
  EXPECT_NE(e.find("bad.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.appendages[0].cd_area_m2"), std::string::npos) << e;
  // No position.
  e = error_of(std::string(kGood) + "appendages:\n  - {name: mast, cd_area_m2: 0.004}\n");
  EXPECT_NE(e.find("vehicle.appendages[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("station_m"), std::string::npos) << e;
  // A position with two values; a station far behind the tail.
  e = error_of(std::string(kGood) +
               "appendages:\n  - {name: mast, cd_area_m2: 0.004, position_m: [0.8, 0]}\n");
  EXPECT_NE(e.find("vehicle.appendages[0].position_m"), std::string::npos) << e;
  e = error_of(std::string(kGood) +
               "appendages:\n  - {name: tow, cd_area_m2: 0.004, position_m: [3.0, 0, 0]}\n");
  EXPECT_NE(e.find("vehicle.appendages[0].position_m"), std::string::npos) << e;
  EXPECT_NE(e.find("aft of the tail"), std::string::npos) << e;
}

TEST(VehicleSchema, ImpossibleLayoutsAreRejectedWithTheirPlace) {
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // Negative mass: the key path and its file:line:column.
  std::string e = error_of(replace(kGood, "mass_kg: 20", "mass_kg: -20"));
  EXPECT_NE(e.find("bad.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.components[0].mass_kg"), std::string::npos) << e;
  // CG outside the hull (a component far below the axis).
  e = error_of(replace(kGood, "[0.5, 0, 0.01]", "[0.5, 0, 0.5]"));
  EXPECT_NE(e.find("outside the hull"), std::string::npos) << e;
  EXPECT_NE(e.find("vehicle.components"), std::string::npos) << e;
  // Moving-mass travel past the tail.
  e = error_of(replace(kGood, "travel_m: 0.1", "travel_m: 1.2"));
  EXPECT_NE(e.find("vehicle.moving_mass"), std::string::npos) << e;
  EXPECT_NE(e.find("leaves the hull"), std::string::npos) << e;
  // Moving mass outside the hull radius.
  e = error_of(replace(kGood, "z_m: 0.02", "z_m: 0.15"));
  EXPECT_NE(e.find("leaves the hull"), std::string::npos) << e;
  // CG above the CB: statically unstable, rejected.
  e = error_of(replace(replace(kGood, "0.01]", "-0.02]"), "z_m: 0.02", "z_m: 0.0"));
  EXPECT_NE(e.find("above the centre of buoyancy"), std::string::npos) << e;
  // A moving mass that cannot bring the CG under the CB.
  e = error_of(replace(kGood, "[0.5, 0, 0.01]", "[0.9, 0, 0.01]"));
  EXPECT_NE(e.find("cannot bring the centre of gravity"), std::string::npos) << e;
  // Missing pieces.
  e = error_of("name: x\n");
  EXPECT_NE(e.find("missing required key 'hull'"), std::string::npos) << e;
  e = error_of("name: x\nhull: {type: myring, a_m: 0.2}\n");
  EXPECT_NE(e.find("vehicle.hull"), std::string::npos) << e;
  e = error_of(replace(kGood, "type: cylinder", "type: cilinder"));
  EXPECT_NE(e.find("did you mean 'cylinder'"), std::string::npos) << e;
  // A fin that does not reach out of the hull.
  e = error_of(std::string(kGood) +
               "fins:\n  - {name: f, span_m: 0.1, root_chord_m: 0.1, "
               "station_m: 0.8}\n");
  EXPECT_NE(e.find("vehicle.fins[0].span_m"), std::string::npos) << e;
  // A Myring tail that crosses the axis.
  e = error_of(
      "name: x\nhull: {type: myring, a_m: 0.2, b_m: 0.5, c_m: 0.1, tail_angle_deg: 79, "
      "diameter_m: 0.3}\ncomponents: [{name: a, mass_kg: 1, station_m: 0.4}]\n");
  EXPECT_NE(e.find("vehicle.hull.tail_angle_deg"), std::string::npos) << e;
}

}  // namespace
}  // namespace glidekit::vehicle
