# Unit tests of core/ (GoogleTest). Run: ctest --test-dir <build> -L unit
find_package(GTest REQUIRED)
include(GoogleTest)

set(SAMS_UNIT_TESTS
  test_braking_model
  test_safety_zone
  test_convex_hull
  test_sampling
  test_invalid_input
  test_determinism
  test_no_allocation
  test_c_api)

foreach(name IN LISTS SAMS_UNIT_TESTS)
  # watchdog.cpp: a case that hangs fails after 10 s, naming itself.
  add_executable(${name} ${name}.cpp watchdog.cpp)
  # sams_demo_vehicle: scenes/demo_vehicle.hpp and its generated header (no library of its own).
  target_link_libraries(${name} PRIVATE sams_core sams_text sams_demo_vehicle GTest::gtest GTest::gtest_main)
  # "scenes/...", "reference/owned_config.hpp" from the root; test_util.hpp from this folder.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS unit)
  sams_trace_gtest(${name} LABELS unit SOURCES ${name}.cpp)  # REQ:<ID> labels from the marks
endforeach()

# One target that builds every unit test: cmake --build <build> --target sams_unit_tests
add_custom_target(sams_unit_tests DEPENDS ${SAMS_UNIT_TESTS})
