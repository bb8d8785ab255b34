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

add_library(sams_reference
  reference_mpfr.cpp       # the only TU that instantiates the core for MPFR (slow to compile)
  reference_double.cpp     # double, and the float32 core with owned output
  compare.cpp
  oracle_geometry.cpp
  oracle_braking.cpp
  oracle_swept.cpp
  oracle_scan.cpp
  oracle_suite.cpp
  inputs.cpp)
add_library(sams::reference ALIAS sams_reference)
target_include_directories(sams_reference PUBLIC ${SAMS_REPO_ROOT} ${SAMS_MPFR_INCLUDE_DIR})
target_link_libraries(sams_reference
  PUBLIC sams_core Boost::headers Eigen3::Eigen ${SAMS_MPFR_LIBRARY} ${SAMS_GMP_LIBRARY}
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sams_reference PRIVATE -Wall -Wextra)

# Probes: the precision measurement behind kReferenceDigits, and the cost figures.
add_executable(sams_reference_probe tools/probe.cpp tools/precision_probe.cpp)
target_link_libraries(sams_reference_probe PRIVATE sams_reference)
target_compile_options(sams_reference_probe PRIVATE -Wall -Wextra)

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(sams_reference_tests
  tests/agreement_test.cpp
  tests/num_test.cpp
  tests/oracle_test.cpp
  tests/broken_zone_test.cpp
  tests/oracle_self_test.cpp
  tests/core_findings_test.cpp
  tests/test_support.cpp)
target_link_libraries(sams_reference_tests PRIVATE sams_reference nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(sams_reference_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sams_reference_tests
  PROPERTIES LABELS reference
  DISCOVERY_TIMEOUT 60)
