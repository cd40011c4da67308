// Flight in three dimensions: the same flight at every heading, steering, heading control.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/sim/simulator.hpp"
#include "glidekit/sim/yaw_dynamics.hpp"

namespace glidekit {
namespace {

/// A built-in vehicle in the default run's ocean, mission and settings.
std::string run_of(const std::string& vehicle, const std::string& extra = "") {
  return "vehicle: {builtin: " + vehicle +
         "}\nocean: {builtin: east-sea-summer}\nmission: {builtin: default}\n"
         "simulation: {builtin: default}\noutput: {builtin: default}\n" +
         extra;
}

io::SimRun load(const std::string& text, std::vector<std::string> sets = {}) {
  return io::read_sim_run(io::load_run_text(text, "<test>", sets));
}

TEST(Flight3D, Diagnostics) {
  for (const char* v : {"east-sea-60kg", "slocum-like"}) {
    io::SimRun r = load(run_of(v));
    const sim::Model& m = r.model;
    const analysis::SteadyGlide sg(*m.vehicle, m.hydro, 1025);
    const double m0 = m.vehicle->mass_kg() - 1025 * (m.vehicle->displaced_volume_m3 - m.control.yoyo.engine_volume_m3);
    const auto g = sg.from_net_mass_and_pitch(m0, -m.control.yoyo.pitch_rad);
    const auto p = sim::steady_point(g, 100);
    ASSERT_TRUE(p);
    dynamics::Data d;
    dynamics::StateVector xd;
    dynamics::rhs(m.dyn, d, 0, p->x, p->u, xd);
    std::cout << v << " V " << g.speed_m_s << " nu_dot " << xd.segment<6>(7).transpose() << "\n";
    const auto lm = sim::linearize_lateral(m.dyn, *p, m.control.steering, m.rudder_to_hydro);
    std::cout << "A\n" << lm.A << "\nb " << lm.b.transpose() << "\neig " << lm.A.eigenvalues().transpose() << "\n";
    std::cout << "DC gain " << -(lm.c * lm.A.inverse() * lm.b) << "\n";
  }
}

}  // namespace
}  // namespace glidekit
