// `glidekit hydro`: runs the real binary on the built-in vehicles and on bad vehicle files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

fs::path write_vehicle(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("glidekit-hydro-" + std::to_string(getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(CliHydro, RemusJsonCarriesGeometryMassAndCoefficients) {
  const CliResult r = run_glidekit("hydro --vehicle remus100 --density-kg-m3 1030 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  // Prestero 2001 Table A.1 (validation.md sec. 2) and the thesis's mass properties.
  EXPECT_NEAR(doc["length_m"].get<double>(), 1.33, 0.01 * 1.33);
  EXPECT_NEAR(doc["volume_m3"].get<double>(), 0.0315, 0.01 * 0.0315);
  EXPECT_NEAR(doc["frontal_area_m2"].get<double>(), 0.0285, 0.01 * 0.0285);
  EXPECT_NEAR(doc["projected_area_m2"].get<double>(), 0.226, 0.01 * 0.226);
  EXPECT_GT(doc["wetted_area_m2"].get<double>(), 0.70);
  EXPECT_NEAR(doc["center_of_buoyancy_m"].get<double>(), 0.611, 1e-9);
  EXPECT_NEAR(doc["mass_kg"].get<double>(), 30.51, 1e-9);
  EXPECT_NEAR(doc["center_of_gravity_m"][2].get<double>(), 0.0196, 1e-9);
  EXPECT_NEAR(doc["inertia_kg_m2"][1][1].get<double>(), 3.45, 1e-4);
  EXPECT_EQ(doc["hydro_model"], "prestero");
  const auto& c = doc["coefficients"];
  EXPECT_NEAR(c["Z_wdot"].get<double>(), -35.5, 0.05 * 35.5);
  // The axial drag is the drag build-up, not a constant X_uu (0 in the model's set): its
  // equivalent -D/U^2 at REMUS's 1.5 m/s is -1.98 kg/m, 22 % above the thesis's -1.62, whose
  // constant skin friction lies below the ITTC line at REMUS's Reynolds number
  // (test_drag_buildup.cpp; Prestero's method itself still gives -1.62, test_prestero.cpp).
  EXPECT_EQ(c["X_uu"].get<double>(), 0.0);
  EXPECT_NEAR(c["Y_vv"].get<double>(), -131.0, 0.05 * 131.0);
  EXPECT_EQ(c.size(), 44u);
}

TEST(CliHydro, BuiltInGlidersRunAndReport) {
  CliResult r = run_glidekit("hydro --vehicle east-sea-60kg --density-kg-m3 1023 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto doc = nlohmann::json::parse(r.out);
  EXPECT_NEAR(doc["mass_kg"].get<double>(), 60.0, 1e-9);
  EXPECT_NEAR(doc["mass_excess_kg"].get<double>(), 0.0, 0.1);
  EXPECT_LT(doc["coefficients"]["Z_wdot"].get<double>(), -35.0);  // wings add heave added mass
  r = run_glidekit("hydro --vehicle slocum-like --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["hydro_model"], "lift-drag");
  EXPECT_NEAR(doc["mass_kg"].get<double>(), 50.0, 1e-9);
  // The human report.
  r = run_glidekit("hydro --vehicle east-sea-60kg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("coefficients (SI)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Y_uudr"), std::string::npos) << r.out;
}

TEST(CliHydro, DragBreakdownAtAGivenSpeed) {
  const CliResult r =
      run_glidekit("hydro --vehicle east-sea-60kg --speed-m-s 0.5 --density-kg-m3 1025 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  const auto& b = doc["drag_breakdown"];
  ASSERT_TRUE(b.is_object()) << doc.dump(2);
  EXPECT_EQ(b["speed_m_s"].get<double>(), 0.5);
  double sum = 0, share = 0;
  for (const auto& c : b["components"]) {
    sum += c["drag_n"].get<double>();
    share += c["share"].get<double>();
    EXPECT_TRUE(c.contains("cd_area_m2") && c.contains("cd_on_frontal_area")) << c.dump();
  }
  EXPECT_NEAR(sum, b["total_drag_n"].get<double>(), 1e-9);
  EXPECT_NEAR(share, 1.0, 1e-9);
  EXPECT_GT(b["cd_on_frontal_area"].get<double>(), 0.2);
  EXPECT_LT(b["cd_on_frontal_area"].get<double>(), 0.4);
  EXPECT_EQ(b["components"].back()["name"], "CTD");
  // The report prints the table; the lift-drag model has no build-up.
  CliResult t = run_glidekit("hydro --vehicle east-sea-60kg --speed-m-s 0.5");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("drag build-up, straight run at 0.5 m/s"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("thruster (locked propeller, duct)"), std::string::npos) << t.out;
  t = run_glidekit("hydro --vehicle slocum-like --json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_TRUE(nlohmann::json::parse(t.out)["drag_breakdown"].is_null());
}

TEST(CliHydro, BadAppendageExitsTwoWithPlaceAndKey) {
  const fs::path p =
      write_vehicle("app.yaml",
                    "name: bad\n"
                    "hull: {type: cylinder, length_m: 1.0, diameter_m: 0.2}\n"
                    "appendages:\n"
                    "  - {name: mast, cd_area_m2: 0.004, position_m: [0.5, 0, -0.3]}\n"
                    "  - {name: ctd, cd_area_m2: zero, position_m: [0.5, 0, 0]}\n"
                    "components:\n"
                    "  - {name: shell, mass_kg: 3, position_m: [0.5, 0, 0.01]}\n"
                    "hydro: {model: prestero}\n");
  const CliResult r = run_glidekit("hydro --vehicle '" + p.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p.string() + ":5:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vehicle.appendages[1].cd_area_m2"), std::string::npos) << r.err;
  fs::remove(p);
}

TEST(CliHydro, SetOverridesTheVehicle) {
  const CliResult a = run_glidekit("hydro --vehicle remus100 --json");
  const CliResult b =
      run_glidekit("hydro --vehicle remus100 --set vehicle.hull.diameter_m=0.2 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_GT(nlohmann::json::parse(b.out)["volume_m3"].get<double>(),
            nlohmann::json::parse(a.out)["volume_m3"].get<double>());
}

TEST(CliHydro, BadVehicleExitsTwoWithPlaceAndKey) {
  const fs::path p = write_vehicle("neg.yaml",
                                   "name: bad\n"
                                   "hull: {type: cylinder, length_m: 1.0, diameter_m: 0.2}\n"
                                   "components:\n"
                                   "  - {name: shell, mass_kg: -3, station_m: 0.5}\n"
                                   "hydro: {model: prestero}\n");
  CliResult r = run_glidekit("hydro --vehicle '" + p.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p.string() + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vehicle.components[0].mass_kg"), std::string::npos) << r.err;
  // CG outside the hull.
  const fs::path q = write_vehicle("cg.yaml",
                                   "name: bad\n"
                                   "hull: {type: cylinder, length_m: 1.0, diameter_m: 0.2}\n"
                                   "components:\n"
                                   "  - {name: shell, mass_kg: 3, position_m: [0.5, 0, 0.3]}\n"
                                   "hydro: {model: prestero}\n");
  r = run_glidekit("hydro --vehicle '" + q.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("outside the hull"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(q.string() + ":"), std::string::npos) << r.err;
  // An unknown key, with a suggestion.
  const fs::path u = write_vehicle("typo.yaml",
                                   "name: bad\n"
                                   "hull: {type: cylinder, length_m: 1.0, diametre_m: 0.2}\n"
                                   "components:\n"
                                   "  - {name: shell, mass_kg: 3, station_m: 0.5}\n"
                                   "hydro: {model: prestero}\n");
  r = run_glidekit("hydro --vehicle '" + u.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("vehicle.hull"), std::string::npos) << r.err;
  r = run_glidekit("hydro --vehicle no-such-vehicle");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  fs::remove(p);
  fs::remove(q);
  fs::remove(u);
}

}  // namespace
}  // namespace glidekit::testing
