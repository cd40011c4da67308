// glidekit plot RUN_DIR: draw every figure a results folder supports, into the folder, by
// running the Python package's entry point `python3 -m glidekit.plot RUN_DIR` (python/glidekit/
// plot.py; docs/python.md).
//
// The interpreter is Debian's /usr/bin/python3 (it has numpy and matplotlib), or
// $GLIDEKIT_PYTHON. The package is found, in order: $GLIDEKIT_PYTHONPATH; installed next to the
// binary, <exe>/../lib/glidekit/python; in the build tree, <build>/python (the binary is
// <build>/apps/glidekit/glidekit). Exit code: the entry point's (0 figures written, 1 nothing to
// draw, 2 bad folder), 2 when no package is found.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "glidekit/core/error.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_plot {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string run_dir;
};

bool has_package(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "glidekit" / "plot.py", ec);
}

/// The folder to put on PYTHONPATH, or empty with the places looked at in `tried`.
fs::path find_package(std::string& tried) {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("GLIDEKIT_PYTHONPATH"); env && *env)
    candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    candidates.push_back(bin / ".." / "lib" / "glidekit" / "python");
    candidates.push_back(bin / ".." / ".." / "python");
  }
  for (const fs::path& c : candidates) {
    if (has_package(c)) return fs::weakly_canonical(c, ec);
    tried += (tried.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  return {};
}

int run(const Options& o) {
  std::error_code ec;
  if (!fs::is_directory(o.run_dir, ec))
    throw InputError(fmt::format("glidekit plot: {}: not a folder", o.run_dir));
  std::string tried;
  const fs::path pkg = find_package(tried);
  if (pkg.empty())
    throw InputError(fmt::format(
        "glidekit plot: the Python package glidekit was not found (looked in: {}); build it "
        "(GLIDEKIT_BUILD_PYTHON=ON) or set GLIDEKIT_PYTHONPATH",
        tried));
  const char* py_env = std::getenv("GLIDEKIT_PYTHON");
  const std::string python = py_env && *py_env ? py_env : "/usr/bin/python3";
  std::string path = pkg.string();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;

  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) throw RunError(fmt::format("glidekit plot: fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    std::vector<std::string> args = {python, "-m", "glidekit.plot", o.run_dir};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(python.c_str(), argv.data());
    std::cerr << fmt::format("glidekit plot: cannot run {}: {}\n", python, std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw RunError(fmt::format("glidekit plot: waitpid failed: {}", std::strerror(errno)));
  }
  if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (code == 127) throw RunError(fmt::format("glidekit plot: {} could not be run", python));
    return code;
  }
  throw RunError(fmt::format("glidekit plot: {} -m glidekit.plot was killed by signal {}", python,
                             WTERMSIG(status)));
}

const bool registered = register_command(
    {"plot", "Draw every figure a results folder supports (PNG, via the Python module)", 70,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       sub.add_option("run_dir", o->run_dir,
                      "Results folder (of simulate --out, sweep, paper): time_series.csv, "
                      "ocean.json, *ocean*.csv, *steady*.json, *steady*.csv, *sweep*.csv, "
                      "*montecarlo*.csv, "
                      "*propulsion*.json")
           ->required();
       sub.footer(
           "Runs /usr/bin/python3 -m glidekit.plot RUN_DIR (or $GLIDEKIT_PYTHON) with the "
           "glidekit package on PYTHONPATH; the figures are written into RUN_DIR.");
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_plot
