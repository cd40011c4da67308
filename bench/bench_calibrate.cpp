// Benchmarks of glidekit calibrate on the Slocum flight record (tests/data/glider, 13,140
// samples): the whole calibration (read the record, mask, fit V_g, C_d0, eps with Ceres,
// covariance, the report) with the steady and with the dynamic model, and one evaluation of
// each model over the record. Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include "glidekit/calibration/calibration.hpp"
#include "glidekit/io/flight_record_csv.hpp"
#include "glidekit/study/calibrate.hpp"
#include "glidekit/study/reports.hpp"

namespace {

using namespace glidekit;

const char* const kRecord = GLIDEKIT_TEST_DATA_DIR "/glider/gliderflight_data.csv";

void calibrate(benchmark::State& state, const char* model) {
  const io::RunTree tree = study::vehicle_tree(nullptr, "slocum-g2", {}, "calibrate");
  study::CalibrateRequest q;
  q.model = model;
  q.pressure_range_dbar = std::vector<double>{10, 35};
  for (auto _ : state) {
    const calibration::FlightRecord r = io::read_flight_record(kRecord);
    const study::CalibrateOutput c = study::calibrate(tree, r, q);
    benchmark::DoNotOptimize(c.result.params.Cd0);
  }
}
BENCHMARK_CAPTURE(calibrate, steady, "steady")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(calibrate, dynamic, "dynamic")->Unit(benchmark::kMillisecond);

void model_series(benchmark::State& state, calibration::Model m) {
  const calibration::FlightRecord r = io::read_flight_record(kRecord);
  const calibration::FlightParams p;
  for (auto _ : state) benchmark::DoNotOptimize(calibration::simulate(m, p, r));
}
BENCHMARK_CAPTURE(model_series, steady, calibration::Model::steady)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(model_series, dynamic, calibration::Model::dynamic)
    ->Unit(benchmark::kMillisecond);

}  // namespace
