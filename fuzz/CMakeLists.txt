# Fuzz targets replayed as ordinary tests (fmt/sqlite style): each target is built by g++ with
# ASan + UBSan and a small replay main(), and every file of corpus/<target>/ and
# corpus/regressions/<target>/ runs on every ctest (label "fuzz;replay"). The libFuzzer builds
# (clang) come from fuzz/build-libfuzzer.sh, fuzz/nightly and .clusterfuzzlite/build.sh. The
# list of targets is fuzz/targets.txt.
# _GLIBCXX_ASSERTIONS: std::span and std::array bounds checks, which see an index past a span
# that ASan cannot (the core's spans view larger caller buffers).
set(SAMS_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    -D_GLIBCXX_ASSERTIONS)
file(GLOB SAMS_CORE_SOURCES ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
add_library(sams_core_sanitized STATIC ${SAMS_CORE_SOURCES})
target_include_directories(sams_core_sanitized PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
target_compile_options(sams_core_sanitized PRIVATE ${SAMS_SANITIZE} -fno-exceptions)

# The reference (double and MPFR) and the oracles the zone targets judge with, on the sanitized
# core (not sams_reference: that links the unsanitized sams_core, whose symbols would clash),
# plus the harness's own fast oracles (zone_harness.cpp). Only the sources the targets use.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_library(SAMS_FUZZ_MPFR mpfr REQUIRED)
find_library(SAMS_FUZZ_GMP gmp REQUIRED)
set(SAMS_FUZZ_REFERENCE_SOURCES reference_double reference_mpfr compare oracle_geometry oracle_braking
                                oracle_swept oracle_tangent oracle_scan oracle_suite)
list(TRANSFORM SAMS_FUZZ_REFERENCE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/reference/)
list(TRANSFORM SAMS_FUZZ_REFERENCE_SOURCES APPEND .cpp)
add_library(sams_fuzz_reference STATIC ${SAMS_FUZZ_REFERENCE_SOURCES} zone_harness.cpp)
target_include_directories(sams_fuzz_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sams_fuzz_reference PUBLIC sams_core_sanitized Boost::headers ${SAMS_FUZZ_MPFR} ${SAMS_FUZZ_GMP}
                      PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sams_fuzz_reference PRIVATE ${SAMS_SANITIZE})

# The CLI's vehicle-file reader, sanitized (the code under test of `config_json`).
add_library(sams_fuzz_config STATIC ${PROJECT_SOURCE_DIR}/cli/config_json.cpp)
target_include_directories(sams_fuzz_config PUBLIC ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(sams_fuzz_config PUBLIC sams_core_sanitized nlohmann_json::nlohmann_json)
target_compile_options(sams_fuzz_config PRIVATE ${SAMS_SANITIZE})

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
file(STRINGS targets.txt SAMS_FUZZ_TARGET_LINES REGEX "^[a-z]")
foreach(line IN LISTS SAMS_FUZZ_TARGET_LINES)
  string(REGEX MATCH "^[a-z_0-9]+" target "${line}")
  add_executable(replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_include_directories(replay_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  target_link_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  if(target MATCHES "^(zone_diff|zone_diff_mpfr|sampling)$")
    target_link_libraries(replay_${target} PRIVATE sams_fuzz_reference)
  elseif(target STREQUAL "config_json")
    target_link_libraries(replay_${target} PRIVATE sams_fuzz_config)
  else()
    target_link_libraries(replay_${target} PRIVATE sams_core_sanitized)
  endif()
  add_test(NAME fuzz_replay_${target}
           COMMAND replay_${target} ${PROJECT_SOURCE_DIR}/corpus/${target}
                   ${PROJECT_SOURCE_DIR}/corpus/regressions/${target})
  sams_req_labels(req fuzz_${target}.cpp)  # its REQ-FILE mark: what the target's findings break
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "fuzz;replay;${req}" TIMEOUT 120
                       ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;ASAN_OPTIONS=detect_leaks=1")
endforeach()

# Writes the seed corpora from the scene definitions (run by hand: build/bin/make_seeds DIR).
add_executable(make_seeds make_seeds.cpp)
target_include_directories(make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(make_seeds PRIVATE sams_core)
