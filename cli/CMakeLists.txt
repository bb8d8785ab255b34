# The `sams` command (SPEC §5) and its vehicle-file reader. Not production code: exceptions
# (nlohmann) are allowed here, but none leaves main.
find_package(nlohmann_json 3 REQUIRED)

# physics_defaults.cpp takes the footprint's moments from the §6.2 simulator (reference/simulator.hpp).
set(SAMS_CONFIG_SOURCES config_json.cpp config_interval.cpp physics_defaults.cpp)
# sams_config_sanitized: the vehicle-file reader under ASan + UBSan, the code under test of the
# fuzz target `config_json`. reference/owned_config.hpp is included from the repository root.
sams_layer_library(sams_config SOURCES ${SAMS_CONFIG_SOURCES} BELOW sams_core sams_text sams_simulator
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR} PUBLIC nlohmann_json::nlohmann_json)

add_executable(sams main.cpp cli_common.cpp cmd_zone.cpp cmd_bench.cpp cmd_evidence.cpp svg.cpp)
# sams evidence runs reports/evidence.py of this checkout against this build.
target_compile_definitions(sams PRIVATE SAMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SAMS_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(sams PRIVATE sams_config)
target_link_libraries(sams PRIVATE sams_demo_vehicle)  # scenes/demo_vehicle.hpp
target_compile_options(sams PRIVATE -Wall -Wextra)
# compare and replay: judged by judge/ (MPFR reference, oracles, the allocation counter of DET-1).
target_sources(sams PRIVATE cmd_compare.cpp cmd_replay.cpp replay_case.cpp replay_checks.cpp replay_bm1.cpp)
target_link_libraries(sams PRIVATE sams_judge)
target_sources(sams PRIVATE cmd_simulate.cpp)  # the §6.2 simulator (reference/simulator.hpp, via sams_reference)
# export (EXP-1): the zones per velocity band, written for Nav2 or as scanner field sets.
add_library(sams_export STATIC export_bands.cpp export_polygon.cpp)
target_link_libraries(sams_export PUBLIC sams_config sams_reference)
target_compile_options(sams_export PRIVATE -Wall -Wextra)
target_sources(sams PRIVATE cmd_export.cpp)
target_link_libraries(sams PRIVATE sams_export)

# Tests (label "cli"): one ctest per malformed input of tests/error_cases.txt, plus the positive
# checks of tests/check_cli.py.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/error_cases.txt)
  file(STRINGS tests/error_cases.txt case_lines)
  set(cli_tests "")
  set(cli_checks "")
  foreach(case_line IN LISTS case_lines)
    if(case_line MATCHES "^[ \t]*(#|$)")
      continue()
    endif()
    separate_arguments(case_args UNIX_COMMAND "${case_line}")
    list(POP_FRONT case_args case_name case_status)
    add_test(NAME cli.error.${case_name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/expect_error.py
                     $<TARGET_FILE:sams> ${case_status} ${case_args}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
    list(APPEND cli_tests cli.error.${case_name})
  endforeach()
  # Requirement labels (cmake/Traceability.cmake): a malformed input gets its status (IN-1); the
  # positive checks give evidence for what they compare; --help, the drawing and the benchmark's
  # output format for none of SPEC §4.
  set_tests_properties(${cli_tests} PROPERTIES LABELS "cli;REQ:IN-1" TIMEOUT 60)
  set(req_demo_zone SZ-2 SC-1)            # q = q_A + q_B + q_num, hull vertices among W, 540 sectors
  set(req_roundtrip NUM-1)                # every printed float reads back as the same float32
  set(req_no_scanner SC-1)                # no scan without a scanner
  set(req_physics IN-1)                   # a vehicle file with physics is accepted (BM*, or BM when asked)
  set(req_compare_demo NUM-1 NUM-2)
  set(req_replay_property SZ-2)           # a kept SZ-2 case, re-checked
  set(req_replay_property_out_of_domain IN-1)
  set(req_replay_property_physics SZ-2 IN-1)  # a kept case with physics, re-checked on BM*
  set(req_replay_reference_input NUM-1 NUM-2)
  set(req_replay_fuzz_record NUM-1 SZ-2)  # a zone_diff record through every replay check
  set(req_replay_break_hook SZ-2 NUM-1)   # the checks fail on a zone with q halved
  foreach(check help demo_zone roundtrip no_scanner svg bench bench_zero physics)
    add_test(NAME cli.${check}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_cli.py $<TARGET_FILE:sams> ${check}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    list(APPEND cli_checks ${check})
  endforeach()
  # compare and replay: tests/check_replay.py.
  foreach(check compare_demo compare_help replay_help replay_property replay_property_out_of_domain replay_property_physics
                replay_reference_input replay_fuzz_record replay_break_hook replay_hook_unknown)
    add_test(NAME cli.${check}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_replay.py $<TARGET_FILE:sams> ${check}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    list(APPEND cli_checks ${check})
  endforeach()
  foreach(check IN LISTS cli_checks)
    set(req REQ:none)
    if(DEFINED req_${check})
      list(TRANSFORM req_${check} PREPEND "REQ:" OUTPUT_VARIABLE req)
    endif()
    set_tests_properties(cli.${check} PROPERTIES LABELS "cli;${req}" TIMEOUT 60)
  endforeach()
  # The round trip (a case passes, and fails with q halved) also belongs to the replay label.
  set_property(TEST cli.replay_break_hook APPEND PROPERTY LABELS replay)
  set_tests_properties(cli.replay_break_hook PROPERTIES TIMEOUT 120)
endif()

# Label "replay": every kept property counterexample (corpus/regressions/properties/*.json, written
# by properties/support.hpp keep_if_failing) must pass every check on the fixed core. The glob is
# re-evaluated at build time (CONFIGURE_DEPENDS), so a new file becomes a test on the next build.
file(GLOB kept_property_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/corpus/regressions/properties/*.json)
file(GLOB property_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/properties/*_props.cpp)
foreach(case_file IN LISTS kept_property_cases)
  get_filename_component(case_name ${case_file} NAME_WLE)
  file(RELATIVE_PATH case_path ${PROJECT_SOURCE_DIR} ${case_file})
  add_test(NAME replay.properties.${case_name} COMMAND $<TARGET_FILE:sams> replay ${case_path}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  sams_req_case_labels(req ${case_name} ${property_sources})  # the marks of the property that found it
  set_tests_properties(replay.properties.${case_name} PROPERTIES LABELS "replay;${req}" TIMEOUT 300)
endforeach()

# EXP-1 (label "cli"): the Nav2 file of `sams export` read with yaml-cpp and judged by judge_exp1
# against the core's zones; the judge failing on polygons that do not contain their zone.
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(sams_export_tests tests/export_test.cpp)
target_link_libraries(sams_export_tests PRIVATE sams_export sams_judge yaml-cpp GTest::gtest GTest::gtest_main)
target_compile_definitions(sams_export_tests PRIVATE SAMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SAMS_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}" SAMS_EXE="$<TARGET_FILE:sams>")
target_compile_options(sams_export_tests PRIVATE -Wall -Wextra)
add_dependencies(sams_export_tests sams)
gtest_discover_tests(sams_export_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
sams_trace_gtest(sams_export_tests LABELS cli SOURCES tests/export_test.cpp)

# BM-3 for the evidence: the configured vehicle's physics over its velocity domain, and the survey.
add_executable(sams_physics_check tools/physics_check.cpp)
target_link_libraries(sams_physics_check PRIVATE sams_config sams_judge nlohmann_json::nlohmann_json)
target_compile_options(sams_physics_check PRIVATE -Wall -Wextra)

# The vehicle file's `physics` (IN-1, label "cli"): the fields, the defaults of inertia and
# centroid, the reader's refusals; and its round trip through the JSON case codec of `sams replay`
# (replay_case.cpp, whose zone records decode with judge/).
set(config_test_sources tests/config_physics_test.cpp tests/replay_physics_test.cpp)
add_executable(sams_config_tests ${config_test_sources} replay_case.cpp)
target_link_libraries(sams_config_tests PRIVATE sams_config sams_judge GTest::gtest GTest::gtest_main)
target_compile_options(sams_config_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sams_config_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
sams_trace_gtest(sams_config_tests LABELS cli SOURCES ${config_test_sources})
