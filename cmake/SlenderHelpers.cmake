# Shared build settings and the module helper.

set(SLENDER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

add_library(slender_build_options INTERFACE)
target_compile_options(slender_build_options INTERFACE ${SLENDER_WARNINGS})
if(SLENDER_SANITIZE)
  target_compile_options(slender_build_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(slender_build_options INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz build (docs/fuzzing.md): everything compiled with libFuzzer's coverage and the two
# sanitizers; fuzz/CMakeLists.txt links each target with -fsanitize=fuzzer (libFuzzer's main).
if(SLENDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLENDER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(slender_build_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(slender_build_options INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS slender_build_options EXPORT slenderTargets)

# The optimisation of the CLI's and the tests' own code (empty: the build type's). The library
# does the computing and keeps the build type's level; the command's glue (CLI11, nlohmann::json,
# tables) and the tests' own code (GoogleTest, assertions) are most of the build and need no
# -O3. Measured on this machine, one file each (docs/testing.md): a CLI file 14.7 s at -O3,
# 11.0 s at -O1; a test file under ASan + UBSan 27.8 s at -O1, 11.2 s at -O0. The Makefile
# builds them at -O1 in Release and at -O0 under the sanitizers. A later -O flag wins, so this
# one, added after the build type's, decides.
set(SLENDER_APP_OPTIMIZATION "" CACHE STRING
    "Optimisation flag for the CLI's and the tests' own code, e.g. -O1 (empty: the build type's)")
add_library(slender_app_options INTERFACE)
if(SLENDER_APP_OPTIMIZATION)
  target_compile_options(slender_app_options INTERFACE ${SLENDER_APP_OPTIMIZATION})
endif()

set(SLENDER_MODULE_TARGETS "" CACHE INTERNAL "")

# slender_add_module(<name> DEPS <public deps> PRIVATE_DEPS <private deps>)
# Builds src/<name>/*.cpp into the static library slender_<name>, alias slender::<name>.
function(slender_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target slender_${name})
  add_library(${target} STATIC ${sources})
  add_library(slender::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:slender_build_options>)
  set(SLENDER_MODULE_TARGETS ${SLENDER_MODULE_TARGETS} ${target} CACHE INTERNAL "")
endfunction()

# Precompiled headers for the targets with many translation units: the third-party headers
# (Eigen, CLI11, nlohmann::json, GoogleTest) are parsed once per target instead of once per file
# (about a tenth of a clean build's CPU time; docs/testing.md). -DSLENDER_PCH=OFF builds without.
option(SLENDER_PCH "Precompile the third-party headers of the larger targets" ON)

# slender_precompile(<target> <header>...): <target> precompiles the given system headers.
# slender_precompile(<target> REUSE_FROM <other>): <target> uses <other>'s precompiled header
# (the two must be compiled with the same flags and definitions).
function(slender_precompile target)
  if(NOT SLENDER_PCH)
    return()
  endif()
  cmake_parse_arguments(ARG "" "REUSE_FROM" "" ${ARGN})
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    list(TRANSFORM ARG_UNPARSED_ARGUMENTS PREPEND "<")
    list(TRANSFORM ARG_UNPARSED_ARGUMENTS APPEND ">")
    target_precompile_headers(${target} PRIVATE ${ARG_UNPARSED_ARGUMENTS})
  endif()
endfunction()
