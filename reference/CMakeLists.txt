# reference/: the core algorithm in double and MPFR, the NUM-1/NUM-2 comparison, and independent
# oracles (BM-2, SZ-1/2/3, SC-1) with their GoogleTest suite (label "reference").
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_library(SAMS_MPFR_LIBRARY mpfr REQUIRED)
find_library(SAMS_GMP_LIBRARY gmp REQUIRED)
find_path(SAMS_MPFR_INCLUDE_DIR mpfr.h REQUIRED)

# Headers are included as "reference/...", "scenes/..." from the repository root.
set(SAMS_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)

set(SAMS_REFERENCE_SOURCES
  reference_mpfr.cpp       # the only TU that instantiates the core for MPFR (slow to compile)
  reference_double.cpp     # double, and the float32 core with owned output
  oracle_points.cpp
  oracle_geometry.cpp
  oracle_braking.cpp
  oracle_swept.cpp
  oracle_tangent.cpp
  oracle_scan.cpp
  inputs.cpp)
# The reference over the plain core, and over the sanitized one for the fuzz replays.
sams_layer_library(sams_reference SOURCES ${SAMS_REFERENCE_SOURCES} BELOW sams_core
  INCLUDES ${SAMS_REPO_ROOT} ${SAMS_MPFR_INCLUDE_DIR}
  PUBLIC Boost::headers Eigen3::Eigen ${SAMS_MPFR_LIBRARY} ${SAMS_GMP_LIBRARY}
  PRIVATE nlohmann_json::nlohmann_json sams_demo_vehicle)  # demo_inputs(): scenes/demo_vehicle.hpp
add_library(sams::reference ALIAS sams_reference)

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(sams_reference_tests
  tests/agreement_test.cpp
  tests/oracle_self_test.cpp
  tests/test_support.cpp)
target_link_libraries(sams_reference_tests PRIVATE sams_reference nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(sams_reference_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sams_reference_tests
  PROPERTIES LABELS reference
  DISCOVERY_TIMEOUT 60)
get_target_property(reference_test_sources sams_reference_tests SOURCES)
sams_trace_gtest(sams_reference_tests LABELS reference SOURCES ${reference_test_sources})

# The paper's §6.2 braking simulator (BM-3 ground truth, `sams simulate`) and the availability
# study (AV-1). Its own library, linked into sams_reference's interface so that every reference
# consumer (properties, cli) sees it.
# The sanitized build serves the vehicle-file reader under the fuzz replays (cli/physics_defaults.cpp
# takes the footprint's moments from it).
sams_layer_library(sams_simulator SOURCES simulator.cpp availability.cpp sim_from_config.cpp BELOW sams_core
  INCLUDES ${SAMS_REPO_ROOT} PUBLIC Boost::headers PRIVATE nlohmann_json::nlohmann_json)
add_library(sams::simulator ALIAS sams_simulator)
target_link_libraries(sams_reference PUBLIC sams_simulator)

# AV-1: the availability study (paper Fig. 17-19, 23, 24) as JSON.
add_executable(sams_availability tools/availability_main.cpp)
target_link_libraries(sams_availability PRIVATE sams_simulator)
target_compile_options(sams_availability PRIVATE -Wall -Wextra)

add_executable(sams_simulator_tests tests/simulator_test.cpp tests/bm_star_test.cpp)
target_link_libraries(sams_simulator_tests PRIVATE sams_simulator sams_text sams_demo_vehicle nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(sams_simulator_tests PRIVATE -Wall -Wextra)
target_compile_definitions(sams_simulator_tests PRIVATE SAMS_REPO_ROOT_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sams_simulator_tests
  PROPERTIES LABELS reference
  DISCOVERY_TIMEOUT 60)
sams_trace_gtest(sams_simulator_tests LABELS reference SOURCES tests/simulator_test.cpp tests/bm_star_test.cpp)
# Boost.Geometry 1.74's envelope and rescale code trips gcc 12's -Wmaybe-uninitialized (in Boost).
set_source_files_properties(availability.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# `sams simulate` (SPEC §5), label "cli": reference/tests/check_simulate.py.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET sams)
  # The §6.2 simulator is BM-3's ground truth; --help checks the interface only.
  foreach(check simulate_demo simulate_table simulate_errors simulate_help simulate_zone_physics)
    add_test(NAME cli.${check}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_simulate.py $<TARGET_FILE:sams> ${check}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set(req REQ:BM-3)
    if(check STREQUAL "simulate_help")
      set(req REQ:none)
    endif()
    set_tests_properties(cli.${check} PROPERTIES LABELS "cli;${req}" TIMEOUT 60)
  endforeach()
endif()

# BM-3 for the demo vehicle, as the evidence judges it: its physics over its velocity domain and the
# layout survey (sams_physics_check exits 1 when BM* is exceeded anywhere).
add_test(NAME physics_check.demo COMMAND sams_physics_check --config ${PROJECT_SOURCE_DIR}/scenes/demo.json --tier fast)
set_tests_properties(physics_check.demo PROPERTIES LABELS "reference;REQ:BM-3" TIMEOUT 600)
