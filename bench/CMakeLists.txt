file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(slender_bench ${bench_sources})
target_link_libraries(slender_bench PRIVATE slender::slender benchmark::benchmark slender_build_options)
target_compile_definitions(slender_bench PRIVATE SLENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
