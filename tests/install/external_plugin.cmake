# cmake -DBUILD_DIR=... -DEXAMPLE_DIR=... -DWORK_DIR=... -DGENERATOR=... -P external_plugin.cmake
# Each step must succeed; the example's own ctest run must pass every one of its tests.
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/example-build)
file(REMOVE_RECURSE ${WORK_DIR})

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message(STATUS "${what}:\n${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc})")
  endif()
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(installed bin/pawprint lib/cmake/pawprint/pawprintConfig.cmake
        lib/cmake/pawprint/pawprintConfigVersion.cmake share/pawprint/robots/ers7.yaml
        include/pawprint/core/detector.hpp include/pawprint/runtime/registry.hpp)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
# Only the installed prefix: CMAKE_PREFIX_PATH, and no path into the source or build tree.
step("configure the example" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build} -G ${GENERATOR}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
step("build the example" ${CMAKE_COMMAND} --build ${example_build})
step("the example's tests" ${CMAKE_CTEST_COMMAND} --test-dir ${example_build} --output-on-failure)
# The tool the example's tests ran is the installed one.
file(READ ${example_build}/CTestTestfile.cmake tests)
string(FIND "${tests}" "${prefix}/bin/pawprint" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the example's tests do not run the installed pawprint:\n${tests}")
endif()
