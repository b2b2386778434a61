include(GoogleTest)

# Every tests/<module>/*_test.cpp becomes part of one test binary per module.
file(GLOB test_modules LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module ${test_modules})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} AND NOT module STREQUAL "data" AND NOT module STREQUAL "consumer")
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
    if(sources)
      set(target ${module}_tests)
      add_executable(${target} ${sources})
      target_link_libraries(${target} PRIVATE slender::slender GTest::gtest_main GTest::gmock slender_build_options)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
      target_compile_definitions(${target} PRIVATE
        SLENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SLENDER_CLI_PATH="$<$<TARGET_EXISTS:slender_cli>:$<TARGET_FILE:slender_cli>>")
      if(TARGET slender_cli)
        add_dependencies(${target} slender_cli)
      endif()
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR}")
    endif()
  endif()
endforeach()

# Install the library to a scratch prefix and build a small consumer against it.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DSANITIZE=${SLENDER_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300 ENVIRONMENT "SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR}")
