# The `sams` command (SPEC §5) and its vehicle-file reader. Not production code: exceptions
# (nlohmann) are allowed here, but none leaves main.
find_package(nlohmann_json 3 REQUIRED)

add_library(sams_config STATIC config_json.cpp)
target_link_libraries(sams_config PUBLIC sams_core nlohmann_json::nlohmann_json)
target_include_directories(sams_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sams_config PRIVATE -Wall -Wextra)

add_executable(sams main.cpp cli_common.cpp cmd_zone.cpp cmd_bench.cpp svg.cpp)
target_link_libraries(sams PRIVATE sams_config)
target_include_directories(sams PRIVATE ${PROJECT_SOURCE_DIR})  # scenes/demo_vehicle.hpp
target_compile_options(sams PRIVATE -Wall -Wextra)

# Tests (label "cli"): one ctest per malformed input of tests/error_cases.txt, plus the positive
# checks of tests/check_cli.py.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/error_cases.txt)
  file(STRINGS tests/error_cases.txt case_lines)
  set(cli_tests "")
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
  foreach(check help demo_zone roundtrip no_scanner svg bench bench_zero)
    add_test(NAME cli.${check}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_cli.py $<TARGET_FILE:sams> ${check}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    list(APPEND cli_tests cli.${check})
  endforeach()
  set_tests_properties(${cli_tests} PROPERTIES LABELS cli TIMEOUT 60)
endif()
