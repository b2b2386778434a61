include(GoogleTest)

# Every tests/<module>/*_test.cpp becomes part of one test binary per module, labelled `unit`
# (`cli` for tests/cli/, which run the built command). Every tests/<module>/*_long_test.cpp
# (sweeps and matrices that run for minutes) goes into a second binary per module, labelled
# `long`: `make test` and CI's sanitizer run leave those out, `make test-long` runs them
# (docs/testing.md has the rule and the list).
#
# Suites whose cases share one expensive fixture, built once per process (a planned insertion):
# ctest runs each of them as one test, `<Suite>.*`, all its cases in one process, instead of one
# process per case that builds the fixture again (under ASan that was 8 × 40 s for ReachPatch).
# Every other case is its own ctest test.
set(SLENDER_ONE_PROCESS_SUITES_planning_tests ReachPatch PlanningReach)

function(slender_add_test_binary target label)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE slender::slender GTest::gtest_main GTest::gmock slender_build_options slender_app_options)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${target} PRIVATE
    SLENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLENDER_CLI_PATH="$<$<TARGET_EXISTS:slender_cli>:$<TARGET_FILE:slender_cli>>")
  if(TARGET slender_cli)
    add_dependencies(${target} slender_cli)
  endif()
  set(environment "SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR}")
  set(one_process_suites ${SLENDER_ONE_PROCESS_SUITES_${target}})
  set(filter "")
  if(one_process_suites)
    list(TRANSFORM one_process_suites APPEND ".*" OUTPUT_VARIABLE patterns)
    list(JOIN patterns ":" joined)
    set(filter TEST_FILTER "-${joined}")
    foreach(suite ${one_process_suites})
      add_test(NAME ${suite}.* COMMAND ${target} --gtest_filter=${suite}.*)
      # A suite renamed away would otherwise run nothing and pass.
      set_tests_properties(${suite}.* PROPERTIES LABELS ${label} ENVIRONMENT "${environment}"
                           FAIL_REGULAR_EXPRESSION "Running 0 tests"
                           COST 1000)  # started first: each is one of the longest tests
    endforeach()
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${filter}
    PROPERTIES LABELS ${label} ENVIRONMENT "${environment}")
  # Every test binary is compiled with the same flags, so the first one's precompiled header
  # serves them all.
  get_property(pch_owner GLOBAL PROPERTY SLENDER_TEST_PCH_OWNER)
  if(pch_owner)
    slender_precompile(${target} REUSE_FROM ${pch_owner})
  else()
    slender_precompile(${target} gtest/gtest.h gmock/gmock.h nlohmann/json.hpp fmt/format.h Eigen/Dense)
    set_property(GLOBAL PROPERTY SLENDER_TEST_PCH_OWNER ${target})
  endif()
endfunction()

file(GLOB test_modules LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module ${test_modules})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} AND NOT module STREQUAL "data" AND NOT module STREQUAL "consumer")
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
    file(GLOB long_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_long_test.cpp)
    if(long_sources)
      list(REMOVE_ITEM sources ${long_sources})
    endif()
    set(label unit)
    if(module STREQUAL "cli")
      set(label cli)
    endif()
    if(sources)
      slender_add_test_binary(${module}_tests ${label} ${sources})
    endif()
    if(long_sources AND SLENDER_BUILD_LONG_TESTS)
      slender_add_test_binary(${module}_long_tests long ${long_sources})
    endif()
    # The CLI's tests of parsing and messages call cli::run() in process (cli_support.hpp).
    if(module STREQUAL "cli" AND TARGET slender_cli_lib)
      foreach(target ${module}_tests ${module}_long_tests)
        if(TARGET ${target})
          target_link_libraries(${target} PRIVATE slender_cli_lib)
        endif()
      endforeach()
    endif()
  endif()
endforeach()

# Install the library to a scratch prefix and build a small consumer against it (and import the
# installed Python module, when there is one).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DSANITIZE=${SLENDER_SANITIZE}
    "-DPYTHON=$<$<TARGET_EXISTS:slender_python>:${Python_EXECUTABLE}>"
    "-DPYTHON_DIR=$<$<TARGET_EXISTS:slender_python>:${SLENDER_PYTHON_INSTALL_DIR}>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300 LABELS unit
                     ENVIRONMENT "SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR}")

# The layering (docs/architecture.md): no file under include/ or src/ includes a module above
# its own, nor another module's detail/ header; a python script over the #include lines.
find_program(SLENDER_LAYERS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Layering.NoModuleIncludesOneAboveIt
         COMMAND ${SLENDER_LAYERS_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Layering.NoModuleIncludesOneAboveIt PROPERTIES LABELS unit)

# The URDF export is checked against the field's own readers: urdfdom's parser (the C++ one,
# not kdl_parser, which pulls in ROS) and an Orocos KDL chain built from what it parsed.
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
target_link_libraries(io_tests PRIVATE urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_include_directories(io_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})

# Every JSON and CSV the CLI writes, read as other programs read them (issue 26): each JSON
# against its docs/schemas file, each CSV through Python's csv module without options. Debian's
# interpreter, which has python3-jsonschema (scripts/install-deps.sh), not the first python3 on PATH.
# Not under the sanitizers: the formats are the Release build's, and a minute of ASan'd CLI runs
# would check no memory the CLI's own tests do not.
if(TARGET slender_cli AND NOT SLENDER_SANITIZE)
  find_program(SLENDER_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  add_test(NAME OutputFormats.EveryJsonMatchesItsSchemaAndEveryCsvReadsPlainly
           COMMAND ${SLENDER_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/output-formats.py --slender $<TARGET_FILE:slender_cli>)
  set_tests_properties(OutputFormats.EveryJsonMatchesItsSchemaAndEveryCsvReadsPlainly PROPERTIES LABELS cli)
  if(SLENDER_BUILD_LONG_TESTS)
    # The slow samples too: the whole mission and the reach commands.
    add_test(NAME OutputFormats.EveryJsonOfTheSlowCommandsToo
             COMMAND ${SLENDER_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/output-formats.py --slender $<TARGET_FILE:slender_cli> --slow)
    set_tests_properties(OutputFormats.EveryJsonOfTheSlowCommandsToo PROPERTIES LABELS long)
  endif()
endif()

# The viewer end to end in headless Chromium (tests/viewer/e2e.mjs, docs/viewer.md), labelled
# `browser` (`make test` runs it): `slender view`, a slider against `statics inverse --json`, a plan
# played to its end, pixels at the projected disks. Needs the bundled page, node, playwright-core
# (apps/viewer/node_modules) and Debian's chromium; not under the sanitizers (a browser against an
# ASan server would only be slower, and test nothing the Release run does not).
if(TARGET slender_viewer_server AND NOT SLENDER_SANITIZE)
  find_program(SLENDER_CHROMIUM chromium)
  if(SLENDER_VIEWER_BUNDLED AND SLENDER_NODE AND SLENDER_CHROMIUM
     AND EXISTS ${PROJECT_SOURCE_DIR}/apps/viewer/node_modules/playwright-core)
    add_test(NAME Viewer.EndToEndInHeadlessChromium
             COMMAND ${SLENDER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/e2e.mjs --slender $<TARGET_FILE:slender_cli>
                     --work ${CMAKE_CURRENT_BINARY_DIR}/viewer-e2e)
    set_tests_properties(Viewer.EndToEndInHeadlessChromium PROPERTIES LABELS browser TIMEOUT 120
                         ENVIRONMENT "SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR};CHROMIUM=${SLENDER_CHROMIUM}")
  else()
    message(WARNING "slender: the viewer's browser test is left out: it needs the bundled page, node, "
                    "apps/viewer/node_modules/playwright-core and chromium (scripts/install-deps.sh)")
  endif()
endif()
