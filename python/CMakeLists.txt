# The Python module `slender` (docs/python.md): bindings with no logic of their own, one file per
# library module. Built into <build>/python, so `PYTHONPATH=<build>/python python3 -c "import slender"`
# works from the build tree; `cmake --install` puts it in SLENDER_PYTHON_INSTALL_DIR.
pybind11_add_module(slender_python
  module.cpp
  conversions.cpp
  robot_bindings.cpp
  kinematics_bindings.cpp
  statics_bindings.cpp
  planning_bindings.cpp
  experiment_bindings.cpp
  control_bindings.cpp)
set_target_properties(slender_python PROPERTIES
  OUTPUT_NAME slender
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(slender_python PRIVATE slender::slender slender_build_options slender_app_options)
# The stub with the types, next to the module (PEP 561 finds slender.pyi beside slender.*.so).
add_custom_command(TARGET slender_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/slender.pyi ${CMAKE_CURRENT_BINARY_DIR}/slender.pyi)

install(TARGETS slender_python LIBRARY DESTINATION ${SLENDER_PYTHON_INSTALL_DIR})
install(FILES slender.pyi DESTINATION ${SLENDER_PYTHON_INSTALL_DIR})

# The pytest suite (python/tests), one ctest test per file: the module from the build tree, the
# robots from the source tree, the CLI for the cases that compare with its JSON.
if(SLENDER_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME Python.${test_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(Python.${test_name} PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SLENDER_DATA_DIR=${PROJECT_SOURCE_DIR};SLENDER_CLI=$<$<TARGET_EXISTS:slender_cli>:$<TARGET_FILE:slender_cli>>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
