// glidekit.hydro(), glidekit.steady(), glidekit.ocean(): the documents of `glidekit hydro
// --json`, `glidekit steady --json` and `glidekit ocean --json`, built by the same library
// functions (study/reports.hpp) the CLI prints.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/study/reports.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace glidekit::python {

void bind_analyses(py::module_& m) {
  m.def(
      "hydro",
      [](const std::optional<Run>& run, const std::string& vehicle,
         const std::vector<std::string>& sets, double density_kg_m3) {
        const io::RunTree tree =
            study::vehicle_tree(run ? &run->tree : nullptr, vehicle, sets, "hydro");
        return to_python(study::hydro_doc(tree, density_kg_m3));
      },
      py::arg("run"), py::arg("vehicle"), py::arg("sets"), py::arg("density_kg_m3"));

  m.def(
      "steady",
      [](const std::optional<Run>& run, const std::string& vehicle,
         const std::vector<std::string>& sets, std::vector<double> net_mass_kg,
         std::vector<double> net_buoyancy_pct, std::vector<double> net_volume_cc,
         std::vector<double> pitch_deg, std::vector<double> glide_angle_deg,
         std::vector<double> speed_m_s, std::string optimize, bool both,
         std::optional<double> density_kg_m3, std::vector<double> rudder_deg,
         std::vector<double> roll_deg, std::optional<double> depth_m) {
        study::SteadyRequest a{std::move(net_mass_kg),
                               std::move(net_buoyancy_pct),
                               std::move(net_volume_cc),
                               std::move(pitch_deg),
                               std::move(glide_angle_deg),
                               std::move(speed_m_s),
                               std::move(optimize),
                               both,
                               density_kg_m3,
                               std::move(rudder_deg),
                               std::move(roll_deg),
                               depth_m};
        study::check_steady_request(a);
        const bool vehicle_only = !vehicle.empty();
        const io::RunTree tree =
            study::vehicle_tree(run ? &run->tree : nullptr, vehicle, sets, "steady");
        return to_python(study::steady_doc(tree, vehicle_only, a));
      },
      py::arg("run"), py::arg("vehicle"), py::arg("sets"), py::arg("net_mass_kg"),
      py::arg("net_buoyancy_pct"), py::arg("net_volume_cc"), py::arg("pitch_deg"),
      py::arg("glide_angle_deg"), py::arg("speed_m_s"), py::arg("optimize"), py::arg("both"),
      py::arg("density_kg_m3"), py::arg("rudder_deg"), py::arg("roll_deg"), py::arg("depth_m"));

  m.def(
      "ocean",
      [](const std::optional<Run>& run, const std::vector<std::string>& sets,
         std::optional<double> vehicle_mass_kg, std::optional<double> vehicle_volume_m3,
         bool rigid_hull, std::optional<double> step_m) {
        io::RunTree tree = run ? run->fresh() : io::load_run(std::nullopt, sets);
        if (run && !sets.empty()) {
          cfg::Node root = run->tree.root();
          for (const std::string& s : sets) io::apply_set(root, s);
          tree = io::RunTree(std::move(root));
        }
        study::OceanRequest q{vehicle_mass_kg, vehicle_volume_m3, step_m, rigid_hull};
        return to_python(study::ocean_doc(tree, q));
      },
      py::arg("run"), py::arg("sets"), py::arg("vehicle_mass_kg"), py::arg("vehicle_volume_m3"),
      py::arg("rigid_hull"), py::arg("step_m"));
}

}  // namespace glidekit::python
