// A bad bathymetry file through the command line: exit code 2, naming the file and the
// variable (issue 15 item 3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

fs::path make_nc(const std::string& name) {
  const fs::path out =
      fs::temp_directory_path() /
      ("glidekit-cli-bathy-" + std::to_string(static_cast<long>(::getpid())) + "-" + name + ".nc");
  const std::string cmd =
      "ncgen -k classic -o '" + out.string() + "' '" +
      (fs::path(GLIDEKIT_TEST_DATA_DIR) / "bathymetry" / (name + ".cdl")).string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

TEST(CliBathymetry, BadFilesExitTwoNamingFileAndVariable) {
  const fs::path feet = make_nc("feet");
  CliResult r =
      run_glidekit("simulate --duration-s 10 --set ocean.bathymetry.file='" + feet.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(feet.string() + ": variable 'elevation': expected units m"),
            std::string::npos)
      << r.err;
  const fs::path none = make_nc("no_elevation");
  r = run_glidekit("simulate --duration-s 10 --set ocean.bathymetry.file='" + none.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("found no bathymetry variable 'elevation'"), std::string::npos) << r.err;
  r = run_glidekit("simulate --duration-s 10 --set ocean.bathymetry.file=/nonexistent/gebco.nc");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ocean.bathymetry.file"), std::string::npos) << r.err;
  fs::remove(feet);
  fs::remove(none);
}

}  // namespace
}  // namespace glidekit::testing
