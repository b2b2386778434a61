find_package(nlohmann_json REQUIRED)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(slender_cli_lib STATIC ${cli_sources})
target_include_directories(slender_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# `slender --version`: the project's version and the git revision, rewritten at every build.
add_custom_target(slender_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp
  COMMENT "slender version")
add_dependencies(slender_cli_lib slender_version)
target_link_libraries(slender_cli_lib PUBLIC slender::slender CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE slender_build_options slender_app_options)
# `slender view` and the 3D view of the mission's report (apps/viewer); without, they say so.
if(TARGET slender_viewer_server)
  target_link_libraries(slender_cli_lib PUBLIC slender_viewer_server)
endif()
slender_precompile(slender_cli_lib CLI/CLI.hpp nlohmann/json.hpp fmt/format.h Eigen/Dense)
add_executable(slender_cli main.cpp)
set_target_properties(slender_cli PROPERTIES OUTPUT_NAME slender)
target_link_libraries(slender_cli PRIVATE slender_cli_lib slender_build_options slender_app_options)
install(TARGETS slender_cli RUNTIME DESTINATION bin)
