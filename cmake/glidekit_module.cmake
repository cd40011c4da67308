# glidekit_module(NAME DEPS <targets...>)
# One static library per subsystem, from every .cpp in src/glidekit/<NAME>/.
# Dependencies are explicit so the layering of docs/architecture.md is enforced by the linker.
function(glidekit_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/glidekit/${name}/*.cpp")
  if(_sources)
    add_library(glidekit_${name} STATIC ${_sources})
    target_include_directories(glidekit_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(glidekit_${name} PUBLIC ${ARG_DEPS})
    if(TARGET glidekit_pch_lib)
      target_precompile_headers(glidekit_${name} REUSE_FROM glidekit_pch_lib)
    endif()
  else()
    add_library(glidekit_${name} INTERFACE)
    target_include_directories(glidekit_${name} INTERFACE "${PROJECT_SOURCE_DIR}/src")
    target_link_libraries(glidekit_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(glidekit::${name} ALIAS glidekit_${name})
endfunction()

# glidekit_test(NAME DEPS <targets...>)
# One GoogleTest executable per module, from every .cpp in tests/<NAME>/.
function(glidekit_test name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/${name}/*.cpp")
  if(NOT _sources)
    return()
  endif()
  add_executable(test_${name} ${_sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")  # support/
  if(TARGET glidekit_pch_test)
    target_precompile_headers(test_${name} REUSE_FROM glidekit_pch_test)
  endif()
  target_compile_definitions(test_${name} PRIVATE
    GLIDEKIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    GLIDEKIT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    GLIDEKIT_BINARY="$<TARGET_FILE:glidekit>")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GLIDEKIT_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()
