cmake_minimum_required(VERSION 3.22)
project(slender VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Models, plans and controls extra-slender tendon-driven continuum robots")

# Tests and benchmarks are ON only when slender is the top-level project.
set(_slender_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_slender_top ON)
endif()
option(SLENDER_BUILD_TESTS "Build the GoogleTest suite" ${_slender_top})
option(SLENDER_BUILD_BENCHMARKS "Build the Google Benchmark suite" ${_slender_top})
option(SLENDER_BUILD_APPS "Build the slender command-line tool" ON)
option(SLENDER_BUILD_LONG_TESTS "Build the long tests (tests/*/*_long_test.cpp); the sanitizer build, which never runs them, does not" ON)
# `slender view` (docs/viewer.md): the viewer's loopback server (cpp-httplib, via pkg-config) and its
# page, bundled with three.js from node_modules at build time. OFF: no server, no page, and
# `mission --out` writes its report without the 3D view.
option(SLENDER_VIEWER "Build the viewer: slender view and the 3D view of the mission's report" ON)
option(SLENDER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLENDER_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; the library with ASan + UBSan and fuzzer coverage)" OFF)
# The Python module (python/, docs/python.md). Not under the sanitizers: an extension built with
# ASan cannot be loaded into an interpreter that is not.
set(_slender_python_default ON)
if(SLENDER_SANITIZE OR SLENDER_FUZZ)
  set(_slender_python_default OFF)
endif()
option(SLENDER_BUILD_PYTHON "Build the Python module slender (pybind11, numpy) and its pytest suite" ${_slender_python_default})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SlenderHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)

# Library modules, in dependency order: a module may link only those before it.
slender_add_module(core       DEPS Eigen3::Eigen fmt::fmt)
slender_add_module(model      DEPS slender::core)
slender_add_module(kinematics DEPS slender::model)
slender_add_module(statics    DEPS slender::kinematics)
slender_add_module(calibration DEPS slender::statics)
slender_add_module(planning   DEPS slender::statics)
slender_add_module(control    DEPS slender::planning)
slender_add_module(sim        DEPS slender::control)
slender_add_module(io         DEPS slender::statics slender::calibration slender::planning slender::control slender::sim nlohmann_json::nlohmann_json PRIVATE_DEPS yaml-cpp)
slender_add_module(net        DEPS slender::io)
slender_precompile(slender_statics Eigen/Dense fmt/format.h)
slender_precompile(slender_planning Eigen/Dense fmt/format.h)
slender_precompile(slender_io nlohmann/json.hpp yaml-cpp/yaml.h Eigen/Dense fmt/format.h)

# Where a build from this tree finds robots/, scenes/ and data/ before it is installed.
target_compile_definitions(slender_io PRIVATE SLENDER_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

add_library(slender_all INTERFACE)
add_library(slender::slender ALIAS slender_all)
set_target_properties(slender_all PROPERTIES EXPORT_NAME slender)
target_link_libraries(slender_all INTERFACE ${SLENDER_MODULE_TARGETS})

# Debian's interpreter, which has numpy and pytest (python3-numpy, python3-pytest), rather than the
# first python3 on PATH, unless -DPython_EXECUTABLE says otherwise.
if(SLENDER_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  set(SLENDER_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
      "Where `cmake --install` puts the Python module, relative to the prefix (Debian's interpreter reads <prefix>/lib/python3.X/dist-packages)")
endif()

if(SLENDER_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  if(SLENDER_VIEWER)
    add_subdirectory(apps/viewer)
  endif()
  add_subdirectory(apps/slender)
endif()

# The libFuzzer targets (docs/fuzzing.md; `make fuzz` builds and runs them).
if(SLENDER_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SLENDER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The Python module after tests/, whose enable_testing() lets it register its pytest files.
if(SLENDER_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The benchmarks are built by `make bench` (target slender_bench), not by the default build:
# a first `make run` or `make test` does not wait for them.
if(SLENDER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench EXCLUDE_FROM_ALL)
endif()

include(SlenderInstall)
