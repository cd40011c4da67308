cmake_minimum_required(VERSION 3.25)
project(glidekit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Underwater glider design and mission planning toolkit")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the Python module links the static libraries

option(GLIDEKIT_WERROR "Treat warnings as errors" ON)
option(GLIDEKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLIDEKIT_BUILD_TESTS "Build the tests" ON)
option(GLIDEKIT_BUILD_BENCH "Build the benchmarks" ON)
option(GLIDEKIT_BUILD_PYTHON "Build the Python module" ON)
# Whole-build speed-ups (docs/performance.md, "CI time"): a unity build (several .cpp of a target
# compiled as one translation unit) and precompiled third-party headers. They pay for a build
# from scratch (CI: no compiler cache) and cost an incremental one (an edit recompiles its
# whole unity batch; ccache cannot cache PCH users), so they default to ON only when no
# compiler cache is set as the launcher (helper-env.sh sets ccache for the developers).
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(_glidekit_full_build_default OFF)
else()
  set(_glidekit_full_build_default ON)
endif()
option(GLIDEKIT_UNITY "Unity build (CMAKE_UNITY_BUILD)" ${_glidekit_full_build_default})
# The PCH is OFF by default: on top of the unity build it was measured neutral (+12 % and -7 %
# CPU on two libraries, docs/performance.md "CI time"), and it adds a way for a build to fail.
option(GLIDEKIT_PCH "Precompile the heavy third-party headers" OFF)
if(GLIDEKIT_UNITY AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
  # In a unity source every .cpp is an #included file, so GCC's -Wsubobject-linkage ("a type
  # defined in a header has a field whose type uses the anonymous namespace") fires on a .cpp's
  # own private class holding its own file-local types (io/sim_output.cpp's stream). It cannot
  # fire in a per-file build, which keeps checking it.
  add_compile_options(-Wno-subobject-linkage)
endif()

include(GNUInstallDirs)
include(cmake/glidekit_module.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)            # header-only: Boost.Odeint
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(netCDF REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(Ceres REQUIRED)                # glidekit calibrate (calibration/)
find_package(NLopt CONFIG REQUIRED)         # glidekit optimize (study/optimize.cpp)
# Debian ships two configs (libnlopt-dev: NLopt::nlopt, libnlopt-cxx-dev: NLopt::nlopt_cxx, the
# same C API plus nlopt.hpp); either serves.
if(TARGET NLopt::nlopt)
  set(GLIDEKIT_NLOPT NLopt::nlopt)
else()
  set(GLIDEKIT_NLOPT NLopt::nlopt_cxx)
endif()
# Optional: sweeps and Monte Carlo over MPI ranks (study/distribute.cpp); without it glidekit
# builds and runs on threads, and refuses to run under an MPI launcher with several ranks.
option(GLIDEKIT_MPI "Spread sweep and montecarlo cases over MPI ranks when MPI is found" ON)
if(GLIDEKIT_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "glidekit: MPI ${MPI_CXX_VERSION} found: sweep and montecarlo run over ranks")
else()
  message(STATUS "glidekit: built without MPI (sweep and montecarlo on threads only)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(GLIDEKIT_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O2/-O3
# (GCC bugs 105329, 105651); the warning stays on for other compilers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(GLIDEKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The linker: lld (scripts/install-deps) when installed; it links the ASan test binaries in a
# fraction of GNU ld's time (docs/performance.md, "CI time").
option(GLIDEKIT_LLD "Link with lld when it is installed" ON)
if(GLIDEKIT_LLD)
  find_program(GLIDEKIT_LD_LLD NAMES ld.lld)
  if(GLIDEKIT_LD_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
# After the compile options above: the PCH hosts must be compiled with the same flags as their users.
include(cmake/glidekit_pch.cmake)

# Data files (built-in vehicles, oceans, runs) are found at run time relative to the
# executable (<prefix>/share/glidekit/data), then through GLIDEKIT_DATA_DIR, then in the
# source tree (for uninstalled builds).
set(GLIDEKIT_SOURCE_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

add_subdirectory(src)
add_subdirectory(apps/glidekit)

if(GLIDEKIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GLIDEKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GLIDEKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glidekit/data)
