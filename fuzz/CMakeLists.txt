# One libFuzzer binary per fuzz/fuzz_<name>.cpp: build-fuzz/fuzz/fuzz_<name>, seed corpus in
# fuzz/corpus/<name>/ (docs/fuzzing.md). The library comes compiled with
# -fsanitize=fuzzer-no-link,address,undefined (slender_build_options, SLENDER_FUZZ).
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE slender::slender slender_build_options)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
