# docs/: the requirements document (docs/requirements.md, cited as SPEC §N) and its completeness
# check: every requirement ID used by ctest labels, the evidence and the properties has a §4 row,
# every domain status of the core is in §3. The self-test shows that the check can fail.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_requirements_complete
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.py
                 --root ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_requirements_complete PROPERTIES LABELS "docs;REQ:IN-1" TIMEOUT 60)
add_test(NAME docs_requirements_check_can_fail
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_requirements.py
                 --root ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(docs_requirements_check_can_fail PROPERTIES LABELS "docs;REQ:none" TIMEOUT 60)
