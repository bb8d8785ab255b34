# Static analysis of core/ and judge/ (COV-1, issue 18): clang-tidy 19 with the checked-in
# .clang-tidy and cppcheck, every finding fails (scripts/static_analysis.py). Fast tier, label
# "static"; an unchanged tree reuses the last run's findings (the script's cache key). The
# planted-defect test runs the same analysis on a copy with an index past an array's end and an
# uninitialised read, and passes only when both are reported: the analysis can fail.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_sams_static ${PROJECT_SOURCE_DIR}/scripts/static_analysis.py)
add_test(NAME static_analysis
         COMMAND ${Python3_EXECUTABLE} ${_sams_static} --build ${PROJECT_BINARY_DIR}
                 --json ${PROJECT_BINARY_DIR}/static-analysis.json --jobs 2)
# The evidence tests read the summary it writes (RESOURCE_LOCK, reports/CMakeLists.txt).
set_tests_properties(static_analysis PROPERTIES LABELS "static;REQ:COV-1" TIMEOUT 3600
                     RESOURCE_LOCK sams_static_report)
add_test(NAME static_analysis_planted_defect
         COMMAND ${Python3_EXECUTABLE} ${_sams_static} --build ${PROJECT_BINARY_DIR} --plant)
set_tests_properties(static_analysis_planted_defect PROPERTIES LABELS "static;REQ:COV-1" TIMEOUT 300)
