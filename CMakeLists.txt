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
# GCC 12.2 (Debian 12) drops (double)(float) round trips in basic-block SLP vectorization at -O2
# (tests/toolchain/slp_float_roundtrip.cpp, corpus/README.md): a rounding the reference and the
# core rely on must not depend on the optimiser, so that pass is off for every GCC build.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# compile_commands.json: the static analysis (scripts/static-analysis.sh) reads each TU's flags from it.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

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
include(Layers)  # sams_layer_library: a layer's library, plain and sanitized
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
# The GitHub workflows pass the offline linter action-validator (scripts/deps.sh installs it);
# skipped without it, failed without it when CI=true.
add_test(NAME workflows_lint COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/.ci/check_workflows.py)
# REQ:none: it checks the CI configuration, not a requirement of the core.
set_tests_properties(workflows_lint PROPERTIES LABELS "ci;REQ:none" SKIP_RETURN_CODE 77 TIMEOUT 300)
include(StaticAnalysis)  # clang-tidy + cppcheck of core/ and judge/ (label static, REQ:COV-1)
add_subdirectory(target)  # the core on Cortex-M4F/M7 under QEMU (target/README.md)
sams_trace_check()
