# RapidCheck properties, one executable per requirement group, each property named after its
# requirement. Fast tier: ctest -L properties (RapidCheck's defaults, a fixed seed so CI is
# reproducible); nightly tier: ctest -L nightly, 100,000 cases per property, cut into blocks that
# shards share out (properties/shard_main.cpp: --shard I/N or SAMS_SHARD=I/N; the seed is
# SAMS_NIGHTLY_SEED, else the UTC date, the same on every shard of a night), each shard writing
# build/nightly/properties/properties-<group>-shard-I-of-N.json (properties/merge_shards.py merges
# them). A failing property prints RC_PARAMS="reproduce=..." and the block's replay command, and
# writes its shrunk case to corpus/regressions/properties/.
find_package(rapidcheck REQUIRED)
find_package(GTest REQUIRED)

set(SAMS_PROPERTY_GROUPS in1 ovf1 det1 hull)
set(SAMS_REFERENCE_PROPERTY_GROUPS bm sz sc num bm3 av1)  # judged by reference/ (MPFR and oracles)
set(SAMS_PROPERTY_SEED 20261212 CACHE STRING "RapidCheck seed of the fast tier")
foreach(group IN LISTS SAMS_PROPERTY_GROUPS SAMS_REFERENCE_PROPERTY_GROUPS)
  add_executable(properties_${group} ${group}_props.cpp shard_main.cpp)
  target_include_directories(properties_${group} PRIVATE ${PROJECT_SOURCE_DIR})
  # The group's RapidCheck properties by gtest name: in a sharded run the other tests run once.
  file(STRINGS ${group}_props.cpp prop_lines REGEX "^RC_GTEST_(FIXTURE_)?PROP\\(")
  set(prop_names "")
  foreach(line IN LISTS prop_lines)
    string(REGEX REPLACE "^RC_GTEST_PROP\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+),.*" "\\1.\\2" name "${line}")
    string(REGEX REPLACE "^RC_GTEST_FIXTURE_PROP\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+),.*" "\\1_RapidCheck.\\2" name "${name}")
    if(name MATCHES "^RC_GTEST")  # a declaration the patterns do not read: it would run as a plain test
      message(FATAL_ERROR "${group}_props.cpp: cannot read the property name of: ${line}")
    endif()
    list(APPEND prop_names ${name})
  endforeach()
  file(STRINGS ${group}_props.cpp any_prop_lines REGEX "^[^/]*RC_GTEST_(FIXTURE_)?PROP\\(")
  list(LENGTH prop_lines n_read)
  list(LENGTH any_prop_lines n_all)
  if(NOT n_read EQUAL n_all)
    message(FATAL_ERROR "${group}_props.cpp: ${n_all} RC_GTEST_PROP lines, ${n_read} at a line start")
  endif()
  string(REPLACE ";" ":" prop_names "${prop_names}")
  target_compile_definitions(properties_${group} PRIVATE
    SAMS_PROPERTY_REGRESSIONS="${PROJECT_SOURCE_DIR}/corpus/regressions/properties"
    SAMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SAMS_PROPERTY_GROUP="${group}" SAMS_PROPERTY_NAMES="${prop_names}")
  target_link_libraries(properties_${group} PRIVATE sams_core sams_text rapidcheck rapidcheck_gtest GTest::gtest)
  if(group STREQUAL "det1" OR group STREQUAL "hull")
    # DET-1's allocation counter; the hull's contract (judge/hull.hpp, exact, no MPFR)
    target_link_libraries(properties_${group} PRIVATE sams_judge)
  endif()
  # An oracle check costs ~15 ms, a core run ~20 us: the fast tier sizes each group to seconds.
  set(cases 300)
  if(group IN_LIST SAMS_REFERENCE_PROPERTY_GROUPS)
    target_link_libraries(properties_${group} PRIVATE sams_judge)
    set(cases 60)
  endif()
  add_test(NAME properties_${group} COMMAND properties_${group})
  sams_req_labels(req ${group}_props.cpp)  # the union of its properties' REQ marks
  set_tests_properties(properties_${group} PROPERTIES LABELS "properties;${req}"
                       ENVIRONMENT "RC_PARAMS=seed=${SAMS_PROPERTY_SEED} max_success=${cases}")
  # A fresh seed each night, the same for every shard of the night (SAMS_SHARD=I/N, default 1/1).
  add_test(NAME nightly_properties_${group}
           COMMAND sh -c "exec \"$0\" --seed \"\${SAMS_NIGHTLY_SEED:-$(date -u +%Y%m%d)}\" --cases 100000 --summary-dir \"$1\""
                   $<TARGET_FILE:properties_${group}> ${PROJECT_BINARY_DIR}/nightly/properties)
  set_tests_properties(nightly_properties_${group} PROPERTIES LABELS "nightly;${req}" TIMEOUT 14400)
endforeach()

# The sharding of the nightly tier (shard_main.cpp, merge_shards.py) on one core-only group at a
# small case count: 4 shards partition the one-machine run and merge into its summary; seconds.
add_test(NAME properties_shard_merge
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_shard_merge.py $<TARGET_FILE:properties_in1>)
# REQ:none: it checks how the properties are run, not a requirement of the core.
set_tests_properties(properties_shard_merge PROPERTIES LABELS "properties;REQ:none" TIMEOUT 300)
