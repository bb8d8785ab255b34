# judge/: each requirement's check (docs/requirements.md §4), written once and used by the
# properties, the fuzz targets, `sams replay`, `sams compare`, the numerical survey and the
# evidence. Depends on reference/ (instantiations, oracles, simulator) and core/ only.
# sams_judge_library(<name> <reference library>) defines the library over a given reference
# build: the plain one here, the sanitized one for the fuzz replays (fuzz/CMakeLists.txt).
find_package(nlohmann_json 3 REQUIRED)
set(SAMS_JUDGE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/verdict.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm3.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bm3_survey.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/domain.cpp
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
function(sams_judge_library name reference)
  add_library(${name} STATIC ${SAMS_JUDGE_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${reference} PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -Wall -Wextra ${ARGN})
endfunction()
sams_judge_library(sams_judge sams_reference)
add_library(sams::judge ALIAS sams_judge)
sams_judge_library(sams_judge_sanitized sams_reference_sanitized ${SAMS_SANITIZE})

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
