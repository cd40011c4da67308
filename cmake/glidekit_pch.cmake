# Precompiled headers (GLIDEKIT_PCH): the heavy third-party and standard headers, parsed once
# per build instead of once per translation unit (docs/performance.md, "CI time").
#
# GCC uses a PCH only if it was built with the same code-generation flags (-fPIC for the static
# libraries, -fPIE for the executables) and if every macro defined when it was built is defined
# the same way where it is used (extra macros are fine when the headers do not name them). So
# there are two shared hosts, each with the smallest set of definitions its users all have:
#   glidekit_pch_lib   -fPIC, FMT_SHARED                      -> every glidekit_<module> library
#   glidekit_pch_test  -fPIE, FMT_SHARED GTEST_HAS_PTHREAD=1  -> every test_<module> executable
# and the CLI has its own (CLI11 on top). CMake adds -Winvalid-pch and warnings are errors, so a
# PCH GCC would refuse to use fails the build instead of silently costing its time.
# Only third-party and standard headers go in: a change to a glidekit header rebuilds only the
# files that include it.
# GLIDEKIT_PCH is declared in CMakeLists.txt (default: ON without a compiler cache).

set(GLIDEKIT_PCH_STD_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstdint> <filesystem> <fstream> <functional>
  <iostream> <limits> <map> <memory> <optional> <sstream> <stdexcept> <string> <string_view>
  <utility> <vector>)
set(GLIDEKIT_PCH_LIB_HEADERS
  ${GLIDEKIT_PCH_STD_HEADERS} <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <nlohmann/json.hpp>)

if(GLIDEKIT_PCH)
  set(_host "${PROJECT_SOURCE_DIR}/cmake/pch/pch_host.cpp")

  add_library(glidekit_pch_lib OBJECT "${_host}")
  target_link_libraries(glidekit_pch_lib PRIVATE Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
  target_precompile_headers(glidekit_pch_lib PRIVATE ${GLIDEKIT_PCH_LIB_HEADERS})

  if(GLIDEKIT_BUILD_TESTS)
    find_package(GTest REQUIRED)
    add_library(glidekit_pch_test OBJECT "${_host}")
    # Compiled as the executables are: -fPIE, not the libraries' -fPIC.
    set_target_properties(glidekit_pch_test PROPERTIES POSITION_INDEPENDENT_CODE OFF)
    target_compile_options(glidekit_pch_test PRIVATE -fPIE)
    target_link_libraries(glidekit_pch_test PRIVATE Eigen3::Eigen fmt::fmt
                          nlohmann_json::nlohmann_json GTest::gtest)
    target_precompile_headers(glidekit_pch_test PRIVATE ${GLIDEKIT_PCH_LIB_HEADERS} <gtest/gtest.h>)
  endif()
endif()
