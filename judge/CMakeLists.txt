# judge/: each requirement's check (docs/requirements.md §4), written once and used by the
# properties, the fuzz targets, `sams replay`, `sams compare`, the numerical survey and the
# evidence. Depends on reference/ (instantiations, oracles, simulator) and core/ only.
# sams_judge and, over the sanitized reference, sams_judge_sanitized for the fuzz replays.
find_package(nlohmann_json 3 REQUIRED)
set(SAMS_JUDGE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/verdict.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm3.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm3_survey.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/domain.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/domain_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hull.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scan_extents.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sc1.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/containment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/num1.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/num2.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/suite.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/alloc_count.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/exp1.cpp
  CACHE INTERNAL "judge/ sources")
sams_layer_library(sams_judge SOURCES ${SAMS_JUDGE_SOURCES} BELOW sams_reference INCLUDES ${PROJECT_SOURCE_DIR}
  PRIVATE nlohmann_json::nlohmann_json)
add_library(sams::judge ALIAS sams_judge)

# Tests of the judges on the reference and the core (label "reference"): NUM-1/NUM-2, the oracle
# suite on demo and random inputs, broken zones each judged failing, and the kept core findings.
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(sams_judge_tests
  tests/num_test.cpp
  tests/oracle_test.cpp
  tests/broken_zone_test.cpp
  tests/core_findings_test.cpp
  ${PROJECT_SOURCE_DIR}/reference/tests/test_support.cpp)
target_include_directories(sams_judge_tests PRIVATE ${PROJECT_SOURCE_DIR}/reference/tests)
target_link_libraries(sams_judge_tests PRIVATE sams_judge nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(sams_judge_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sams_judge_tests
  PROPERTIES LABELS reference
  DISCOVERY_TIMEOUT 60)
sams_trace_gtest(sams_judge_tests LABELS reference
  SOURCES tests/num_test.cpp tests/oracle_test.cpp tests/broken_zone_test.cpp tests/core_findings_test.cpp)

# Probes: the precision measurement behind kReferenceDigits, and the cost figures.
add_executable(sams_reference_probe tools/probe.cpp tools/precision_probe.cpp)
target_link_libraries(sams_reference_probe PRIVATE sams_judge)
target_compile_options(sams_reference_probe PRIVATE -Wall -Wextra)
