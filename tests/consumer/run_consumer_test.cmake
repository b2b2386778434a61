# Installs the built tree into WORK_DIR/prefix, configures and builds tests/consumer against
# it with find_package(slender), and runs it on the default robot.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# A sanitized build's libraries need the sanitizers' runtime in the consumer too.
set(consumer_flags "")
if(SANITIZE)
  set(consumer_flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=${BUILD_TYPE} ${consumer_flags}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer ${WORK_DIR}/prefix/share/slender/robots/aeroengine-16dof.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer failed: ${rc}")
endif()
string(STRIP "${out}" out)
if(NOT out STREQUAL "0.000000 0.000000 -0.715000")
  message(FATAL_ERROR "the consumer printed '${out}', expected the straight tool at 0 0 -0.715")
endif()
message(STATUS "consumer: ${out}")
# The installed Python module (when built): importable from the prefix, its default robot the
# installed one.
if(PYTHON AND PYTHON_DIR)
  set(ENV{PYTHONPATH} ${WORK_DIR}/prefix/${PYTHON_DIR})
  set(ENV{SLENDER_DATA_DIR} ${WORK_DIR}/prefix/share/slender)
  execute_process(COMMAND ${PYTHON} -c
                    "import slender; r = slender.load_robot(); print(round(slender.forward(r, [0.0] * r.coordinate_count).X_WT[2, 3], 6))"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${out}" out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "-0.715")
    message(FATAL_ERROR "the installed Python module failed (${rc}): '${out}'\n${err}")
  endif()
  message(STATUS "installed Python module: ${out}")
endif()
