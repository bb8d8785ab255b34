# Fuzz targets replayed as ordinary tests (fmt/sqlite style): each target is built by g++ with
# ASan + UBSan and a small replay main(), and every file of corpus/<target>/ and
# corpus/regressions/<target>/ runs on every ctest. The libFuzzer builds (clang) come from
# fuzz/build-libfuzzer.sh and .clusterfuzzlite/build.sh.
set(SAMS_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
file(GLOB SAMS_CORE_SOURCES ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
add_library(sams_core_sanitized STATIC ${SAMS_CORE_SOURCES})
target_include_directories(sams_core_sanitized PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
target_compile_options(sams_core_sanitized PRIVATE ${SAMS_SANITIZE} -fno-exceptions)

set(SAMS_FUZZ_TARGETS braking hull)
foreach(target IN LISTS SAMS_FUZZ_TARGETS)
  add_executable(replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_include_directories(replay_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  target_link_options(replay_${target} PRIVATE ${SAMS_SANITIZE})
  target_link_libraries(replay_${target} PRIVATE sams_core_sanitized)
  add_test(NAME fuzz_replay_${target}
           COMMAND replay_${target} ${PROJECT_SOURCE_DIR}/corpus/${target}
                   ${PROJECT_SOURCE_DIR}/corpus/regressions/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS "fuzz;replay"
                       ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;ASAN_OPTIONS=detect_leaks=1")
endforeach()

# Writes the seed corpora from the scene definitions (run by hand: build/bin/make_seeds DIR).
add_executable(make_seeds make_seeds.cpp)
target_include_directories(make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(make_seeds PRIVATE sams_core)
