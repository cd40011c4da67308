# The glidekit CLI: main.cpp plus one file per subcommand (cmd_<name>.cpp), each registering
# itself with the command registry.
file(GLOB _cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(glidekit ${_cli_sources})
target_link_libraries(glidekit PRIVATE glidekit::glidekit CLI11::CLI11)
target_compile_definitions(glidekit PRIVATE GLIDEKIT_VERSION="${PROJECT_VERSION}")
if(GLIDEKIT_PCH)  # its own: -fPIE like the tests' PCH, but CLI11 and no GoogleTest
  target_precompile_headers(glidekit PRIVATE ${GLIDEKIT_PCH_LIB_HEADERS} <CLI/CLI.hpp>)
endif()
install(TARGETS glidekit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
