file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(slender_bench ${bench_sources})
target_link_libraries(slender_bench PRIVATE slender::slender benchmark::benchmark slender_build_options)
target_compile_definitions(slender_bench PRIVATE SLENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every benchmark run once, briefly, so that CI's long stage keeps them building and running
# (no figure is judged here: speed is read from `make bench`).
if(SLENDER_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND slender_bench --benchmark_min_time=0.001)
  set_tests_properties(bench_smoke PROPERTIES LABELS long TIMEOUT 900)
endif()

# The random-shape half of scripts/robustness.sh (not a benchmark: a sweep that says how each solve ended).
add_executable(statics_robustness ${CMAKE_CURRENT_SOURCE_DIR}/robustness/statics_robustness.cpp)
target_link_libraries(statics_robustness PRIVATE slender::slender slender_build_options)
target_compile_definitions(statics_robustness PRIVATE SLENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
