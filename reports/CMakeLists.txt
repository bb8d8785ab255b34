# reports/: the certification evidence (reports/evidence.py, run by `sams evidence`) and the
# tools it runs that are not tests: the NUM-1/NUM-2 survey.
# The bundle tests read build/target/report.json, which target.qemu deletes and rewrites while it
# runs, and build/static-analysis.json, which static_analysis writes when it ends: they hold the
# resource locks sams_target_report and sams_static_report with those tests, so that no bundle
# reads a report half-made, and two bundles built by one test read the same one.
find_package(nlohmann_json REQUIRED)
add_executable(sams_num_survey tools/num_survey.cpp)
target_link_libraries(sams_num_survey PRIVATE sams_judge nlohmann_json::nlohmann_json)

# The evidence page renders in headless Chromium with every table and plot (label "evidence").
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME evidence_page_renders
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/render_test.py ${PROJECT_BINARY_DIR})
# The page that shows every requirement's verdict is no evidence for one of them.
set_tests_properties(evidence_page_renders PROPERTIES LABELS "evidence;REQ:none" TIMEOUT 900
                     RESOURCE_LOCK "sams_target_report;sams_static_report")
# The findings table of corpus/README.md parses (every row has the header's cell count) and the
# renderer keeps a `|` in code spans and `\|` escapes inside its cell (label "evidence").
add_test(NAME evidence_markdown_table
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_markdown_table.py)
set_tests_properties(evidence_markdown_table PROPERTIES LABELS "evidence;REQ:none" TIMEOUT 60)

# The bundle can be checked (issue 18): SHA256SUMS verifies and catches a change, two runs with the
# same seed differ only in times and durations, report.pdf holds the requirement table.
add_test(NAME evidence_bundle_checks
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/bundle_test.py ${PROJECT_BINARY_DIR})
set_tests_properties(evidence_bundle_checks PROPERTIES LABELS "evidence;REQ:none" TIMEOUT 1800
                     RESOURCE_LOCK "sams_target_report;sams_static_report")

# Mutation testing of core/ (issue 7): ctest mutation_catalogue, label "nightly" only (the fast
# tier, scripts/test.sh, runs ctest -LE nightly).
add_subdirectory(mutation)

# A sharded night renders like a single-machine one: `evidence.py --from DIR` on 4 shards' results
# and on 1 shard's give the same evidence.json but for the night's record (label "evidence").
add_test(NAME evidence_from_shards
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_evidence_from_shards.py ${PROJECT_BINARY_DIR})
# REQ:none: it checks how the bundle is assembled, not a requirement of the core.
set_tests_properties(evidence_from_shards PROPERTIES LABELS "evidence;REQ:none" TIMEOUT 900
                     RESOURCE_LOCK "sams_target_report;sams_static_report")
