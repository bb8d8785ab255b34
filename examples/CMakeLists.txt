# Consumers of the installed core, built by ctest (label integration) the way an integrator
# builds them: a fresh `cmake --install` prefix inside this build tree, then each example as a
# project of its own against it. Each computes the demo zone; with the sams command (not in a
# SAMS_CORE_ONLY build) its output must equal `sams zone` bit for bit (DET-1).
set(SAMS_EXAMPLES_C_COMPILER gcc CACHE STRING "C compiler driver of the C consumers (not a C++ driver)")
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(driver ${CMAKE_COMMAND} -DPREFIX=${prefix} -DCONFIG=${PROJECT_SOURCE_DIR}/scenes/demo.json)
if(NOT SAMS_CORE_ONLY)
  list(APPEND driver -DSAMS=$<TARGET_FILE:sams>)
endif()

add_test(NAME examples.install
         COMMAND ${driver} -DMODE=install -DBUILD=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(examples.install PROPERTIES FIXTURES_SETUP sams_prefix)

set(consumer_tests "")
foreach(mode cmake-consumer c-firmware c-firmware-pkg-config)
  string(REGEX REPLACE "-pkg-config$" "" source ${mode})
  add_test(NAME examples.${mode}
           COMMAND ${driver} -DMODE=${mode} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/${source}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${mode} -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DC_COMPILER=${SAMS_EXAMPLES_C_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
  list(APPEND consumer_tests examples.${mode})
endforeach()
set_tests_properties(${consumer_tests} PROPERTIES FIXTURES_REQUIRED sams_prefix)
set_tests_properties(examples.install ${consumer_tests} PROPERTIES LABELS "integration;REQ:DET-1" TIMEOUT 300)
