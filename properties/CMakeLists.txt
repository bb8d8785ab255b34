# RapidCheck properties, one executable per requirement group, each property named after its
# requirement. Fast tier: ctest -L properties (RapidCheck's defaults, a fixed seed so CI is
# reproducible); nightly tier: ctest -L nightly, 100,000 cases per property with a fresh seed
# (printed by RapidCheck, kept in the test log). A failing property prints
# RC_PARAMS="reproduce=..." and writes its shrunk case to corpus/regressions/properties/.
find_package(rapidcheck REQUIRED)
find_package(GTest REQUIRED)

set(SAMS_PROPERTY_GROUPS in1 ovf1 det1 hull)
set(SAMS_REFERENCE_PROPERTY_GROUPS bm sz sc num bm3 av1)  # judged by reference/ (MPFR and oracles)
set(SAMS_PROPERTY_SEED 20261212 CACHE STRING "RapidCheck seed of the fast tier")
foreach(group IN LISTS SAMS_PROPERTY_GROUPS SAMS_REFERENCE_PROPERTY_GROUPS)
  add_executable(properties_${group} ${group}_props.cpp)
  target_include_directories(properties_${group} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(properties_${group} PRIVATE
    SAMS_PROPERTY_REGRESSIONS="${PROJECT_SOURCE_DIR}/corpus/regressions/properties"
    SAMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(properties_${group} PRIVATE sams_core sams_text rapidcheck rapidcheck_gtest GTest::gtest GTest::gtest_main)
  if(group STREQUAL "det1")
    target_link_libraries(properties_det1 PRIVATE sams_judge)  # the allocation counter of DET-1
  endif()
  # An oracle check costs ~15 ms, a core run ~20 us: the fast tier sizes each group to seconds.
  set(cases 300)
  if(group IN_LIST SAMS_REFERENCE_PROPERTY_GROUPS)
    target_link_libraries(properties_${group} PRIVATE sams_judge)
    set(cases 60)
  endif()
  # BM-3 as SPEC words it fails on known vehicles (A3a, and eq. 12's missing cross term; see
  # reference/SIMULATOR.md): the literal property stays out of the fast tier, which must stay
  # green on regressions; the nightly tier and the evidence report run it and show it failing,
  # and the BM3Finding.* tests pin each counterexample.
  set(filter "")
  if(group STREQUAL "bm3")
    set(filter "--gtest_filter=-BM3.simulatedStopNeverExceedsTheBrakingModel")
  endif()
  add_test(NAME properties_${group} COMMAND properties_${group} ${filter})
  sams_req_labels(req ${group}_props.cpp)  # the union of its properties' REQ marks
  set_tests_properties(properties_${group} PROPERTIES LABELS "properties;${req}"
                       ENVIRONMENT "RC_PARAMS=seed=${SAMS_PROPERTY_SEED} max_success=${cases}")
  # A fresh seed each night, printed first so that the log records it.
  add_test(NAME nightly_properties_${group}
           COMMAND sh -c "seed=$(date +%s); echo \"RapidCheck seed $seed\"; RC_PARAMS=\"seed=$seed max_success=100000\" exec \"$0\"" $<TARGET_FILE:properties_${group}>)
  set_tests_properties(nightly_properties_${group} PROPERTIES LABELS "nightly;${req}" TIMEOUT 14400)
endforeach()
