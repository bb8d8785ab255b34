cmake_minimum_required(VERSION 3.25)
# The project version is written here only: the core's sams/version.h, the CMake package's version
# file and the pkg-config file are generated from it (CHANGELOG.md says what each version changed).
project(sams VERSION 0.2.0 LANGUAGES CXX)

# Production flags (DEVELOPERS.md): -O2, no FMA contraction, no -march=native, no -ffast-math.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-ffp-contract=off)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SAMS_COVERAGE "Instrument core/ for gcov line and branch coverage" OFF)
if(SAMS_COVERAGE)
  add_compile_options(--coverage -O0)
  add_link_options(--coverage)
endif()

# The fuzz replays' sanitizers (ASan + UBSan). Each folder builds the sanitized variant of its own
# library with them (sams_core_sanitized, sams_reference_sanitized, sams_judge_sanitized,
# sams_config_sanitized); fuzz/ only links them. _GLIBCXX_ASSERTIONS: std::span and std::array
# bounds checks, which see an index past a span that ASan cannot (the core's spans view larger
# caller buffers).
set(SAMS_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    -D_GLIBCXX_ASSERTIONS)

# A firmware or integrator build of the core alone: needs only a C++20 compiler (none of the
# harness's RapidCheck, GoogleTest, MPFR, Boost, nlohmann-json or clang).
option(SAMS_CORE_ONLY "Configure only the core library and its install rules" OFF)

enable_testing()

add_subdirectory(core)
# The consumers of the installed core (examples/README.md), tested by ctest (label integration).
add_subdirectory(examples)
if(SAMS_CORE_ONLY)
  return()
endif()
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(Traceability)  # REQ:<ID> test labels (sams_trace_gtest, sams_req_labels)
add_subdirectory(scenes)  # the demo vehicle, generated from scenes/demo.json
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(reference)
add_subdirectory(judge)
add_subdirectory(docs)
add_subdirectory(fuzz)
add_subdirectory(properties)
add_subdirectory(reports)
add_subdirectory(target)  # the core on Cortex-M4F/M7 under QEMU (target/README.md)
sams_trace_check()
