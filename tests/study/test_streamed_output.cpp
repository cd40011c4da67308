// Streamed outputs (issue 16 item 3): study::simulate's RowSink drains the recorded rows into
// io::SimOutputStream while the run runs, as `glidekit simulate` does. The files must be those
// of the buffered run (io::write_sim_outputs), trajectory.nc compressed and chunked, and the
// buffer bounded whatever the run's duration.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "glidekit/io/csv.hpp"
#include "glidekit/io/netcdf.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_output.hpp"
#include "glidekit/study/evaluate.hpp"

namespace glidekit {
namespace {

const char* kRun =
    "vehicle: {builtin: slocum-like}\nocean: {builtin: east-sea-summer}\n"
    "mission: {yoyo: {dive_depth_m: 60, climb_depth_m: 10, pitch_deg: 26, cycles: 1}}\n";

std::filesystem::path temp_dir(const std::string& tag) {
  return std::filesystem::temp_directory_path() /
         ("glidekit-stream-" + tag + "-" + std::to_string(::getpid()));
}

io::OutputSettings all_outputs() {
  io::OutputSettings o;
  o.time_series_csv = o.netcdf = o.cycles_csv = o.summary_json = true;
  return o;
}

/// A run streamed in blocks of `block_rows` into `dir` (nullopt: a stream writing no file);
/// returns the outcome and the largest buffer (values) the sink saw.
struct Streamed {
  study::SimOutcome outcome;
  std::size_t max_buffer = 0, rows_written = 0, drains = 0;
};
Streamed run_streamed(const io::RunTree& tree, std::size_t block_rows,
                      const std::filesystem::path& dir, const io::OutputSettings& o) {
  Streamed s;
  std::optional<io::SimOutputStream> stream;
  study::RowSink sink;
  sink.block_rows = block_rows;
  sink.drain = [&](const io::SimRun& r, sim::Data& d) {
    s.max_buffer = std::max(s.max_buffer, d.rows.size());
    if (!stream) stream.emplace(dir, o, r.model, d.columns);
    stream->drain(d);
    ++s.drains;
  };
  s.outcome = study::simulate(tree, {}, true, {}, sink);
  s.max_buffer = std::max(s.max_buffer, s.outcome.data.rows.size());
  if (!stream) stream.emplace(dir, o, s.outcome.run.model, s.outcome.data.columns);
  stream->close(s.outcome.run.model, s.outcome.data, s.outcome.summary, s.outcome.end);
  s.rows_written = stream->rows_written();
  return s;
}

TEST(StreamedOutput, SameFilesAsTheBufferedRunAndCompressed) {
  const io::RunTree tree = io::load_run_text(kRun, "<test>");
  const study::SimOutcome b = study::simulate(tree, {}, true);
  const auto dir_b = temp_dir("buffered"), dir_s = temp_dir("streamed");
  io::write_sim_outputs(dir_b, all_outputs(), b.run.model, b.data, b.summary, b.end);
  const Streamed s = run_streamed(tree, 37, dir_s, all_outputs());
  const std::size_t n = b.data.columns.size(), rows = b.data.rows.size() / n;
  ASSERT_GT(rows, 37u * 4);  // several blocks
  EXPECT_GE(s.drains, 4u);
  EXPECT_EQ(s.rows_written, rows);
  for (const char* f : {"time_series.csv", "cycles.csv", "summary.json"})
    EXPECT_EQ(io::read_file_bytes(dir_b / f), io::read_file_bytes(dir_s / f)) << f;

  const io::NcFile a(dir_b / "trajectory.nc"), c(dir_s / "trajectory.nc");
  ASSERT_EQ(a.variables().size(), c.variables().size());
  for (const int v : a.variables()) {
    const std::string name = a.var_name(v);
    const std::optional<int> w = c.find_var(name);
    ASSERT_TRUE(w) << name;
    EXPECT_EQ(a.var_type(v), c.var_type(*w)) << name;
    if (a.dims(v).empty()) continue;  // the trajectory id
    EXPECT_EQ(a.get_doubles(v, {0}, {rows}), c.get_doubles(*w, {0}, {rows})) << name;
    // Compressed (shuffle + deflate) and chunked along obs: what `ncdump -hs` shows as
    // _DeflateLevel, _Shuffle and _ChunkSizes.
    int shuffle = 0, deflate = 0, level = 0;
    ASSERT_EQ(nc_inq_var_deflate(c.id(), *w, &shuffle, &deflate, &level), NC_NOERR);
    EXPECT_EQ(shuffle, 1) << name;
    EXPECT_EQ(deflate, 1) << name;
    EXPECT_EQ(level, io::kNetcdfDeflateLevel) << name;
    int storage = -1;
    std::size_t chunk = 0;
    ASSERT_EQ(nc_inq_var_chunking(c.id(), *w, &storage, &chunk), NC_NOERR);
    EXPECT_EQ(storage, NC_CHUNKED) << name;
    EXPECT_EQ(chunk, io::kNetcdfChunkRows) << name;
    EXPECT_EQ(c.var_type(*w), io::netcdf_column_is_double(name) ? NC_DOUBLE : NC_FLOAT) << name;
  }
  // The types documented (docs/performance.md): positions and time in float64, water in float32.
  EXPECT_EQ(c.var_type(*c.find_var("time_s")), NC_DOUBLE);
  EXPECT_EQ(c.var_type(*c.find_var("latitude_deg")), NC_DOUBLE);
  EXPECT_EQ(c.var_type(*c.find_var("temperature_c")), NC_FLOAT);
  // The values are the recorded ones, float32 ones rounded to float.
  const auto depth = c.get_doubles(*c.find_var("depth_m"), {0}, {rows});
  const auto temp = c.get_doubles(*c.find_var("temperature_c"), {0}, {rows});
  const auto& cols = b.data.columns;
  const std::size_t k_depth = std::find(cols.begin(), cols.end(), "depth_m") - cols.begin();
  const std::size_t k_temp = std::find(cols.begin(), cols.end(), "temperature_c") - cols.begin();
  for (std::size_t i = 0; i < rows; ++i) {
    EXPECT_EQ(depth[i], b.data.rows[i * n + k_depth]);
    EXPECT_EQ(temp[i], static_cast<double>(static_cast<float>(b.data.rows[i * n + k_temp])));
  }
  std::filesystem::remove_all(dir_b);
  std::filesystem::remove_all(dir_s);
}

TEST(StreamedOutput, BufferDoesNotGrowWithTheDuration) {
  // Three times the run, the same buffer: at most block + 1 rows (the sink drains at block + 1
  // and keeps the last row for sim::finish), plus one tick's rows.
  io::OutputSettings none;
  none.time_series_csv = none.netcdf = none.cycles_csv = none.summary_json = false;
  const std::size_t block = 50;
  std::size_t n = 0, rows_short = 0, buffer_short = 0;
  for (const char* cycles : {"mission.yoyo.cycles=1", "mission.yoyo.cycles=3"}) {
    const io::RunTree tree = io::load_run_text(kRun, "<test>", {cycles});
    const Streamed s = run_streamed(tree, block, temp_dir("bounded"), none);
    n = s.outcome.data.columns.size();
    EXPECT_LE(s.max_buffer, (block + 2) * n) << cycles;
    EXPECT_LE(s.outcome.data.rows.capacity(), (block + 2) * n) << cycles;
    if (rows_short == 0) {
      rows_short = s.rows_written;
      buffer_short = s.max_buffer;
    } else {
      EXPECT_GT(s.rows_written, 2 * rows_short);  // the longer run recorded more rows ...
      EXPECT_EQ(s.max_buffer, buffer_short);      // ... in the same buffer
    }
  }
}

}  // namespace
}  // namespace glidekit
