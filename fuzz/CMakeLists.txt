# Fuzz targets replayed as ordinary tests (fmt/sqlite style): each target is built by g++ with
# ASan + UBSan and a small replay main(), and every file of corpus/<target>/ and
# corpus/regressions/<target>/ runs on every ctest (label "fuzz;replay"). The libFuzzer builds
# (clang) come from fuzz/build-libfuzzer.sh, fuzz/nightly and .clusterfuzzlite/build.sh. The
# list of targets is fuzz/targets.txt.
# Every library comes sanitized from its own folder (SAMS_SANITIZE, top-level CMakeLists.txt).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
file(STRINGS targets.txt SAMS_FUZZ_TARGET_LINES REGEX "^[a-z]")
foreach(line IN LISTS SAMS_FUZZ_TARGET_LINES)
  string(REGEX MATCH "^[a-z_0-9]+" target "${line}")
  add_executable(replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_include_directories(replay_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  target_link_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  target_link_libraries(replay_${target} PRIVATE sams_judge_sanitized)
  if(target STREQUAL "config_json")
    target_link_libraries(replay_${target} PRIVATE sams_config_sanitized)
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
target_link_libraries(make_seeds PRIVATE sams_judge sams_demo_vehicle)

# The shard plan of fuzz/nightly (--shard I/N) and the merge of shard summaries; no fuzzing, seconds.
add_test(NAME fuzz_shard_plan COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_shards.py)
# REQ:none: it checks how the fuzzing is scheduled, not a requirement of the core.
set_tests_properties(fuzz_shard_plan PROPERTIES LABELS "fuzz;REQ:none" TIMEOUT 120)

# .clusterfuzzlite/build.sh with the ClusterFuzzLite builder's variables (address sanitizer,
# libFuzzer) and clang-19, no Docker: every target of fuzz/targets.txt lands in $OUT and starts.
# A cold build of all targets (the MPFR reference included) took 559 s on 2 busy cores: nightly.
add_test(NAME clusterfuzzlite_build COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_clusterfuzzlite_build.sh)
# REQ:none: it checks the fuzzing build of the CI engine, not a requirement of the core.
set_tests_properties(clusterfuzzlite_build PROPERTIES LABELS "nightly;fuzz;REQ:none" TIMEOUT 3600)
