# Requirement traceability: every test carries ctest labels REQ:<ID> for the SPEC §4 requirements
# it gives evidence for (`ctest -L REQ:SC-1`), taken from the marks in its source
# (`// REQ: SC-1 NUM-1` above a test, `// REQ-FILE: DET-1` for a whole file; cmake/req_marks.py).
# The marks are read at configure time; editing a marked source re-runs CMake.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SAMS_REQ_MARKS ${CMAKE_CURRENT_LIST_DIR}/req_marks.py)

function(_sams_req_marks out)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${SAMS_REQ_MARKS} ${ARGN}
                  OUTPUT_VARIABLE result ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake/req_marks.py ${ARGN}: ${err}")
  endif()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# <out>: the sources as absolute paths (relative ones are in the calling directory), each a
# configure dependency: editing a mark re-runs CMake.
function(_sams_req_sources out)
  set(sources "")
  foreach(src IN LISTS ARGN)
    get_filename_component(abs ${src} ABSOLUTE)
    list(APPEND sources ${abs})
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sources} ${SAMS_REQ_MARKS})
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# sams_trace_gtest(<target> LABELS <labels...> SOURCES <sources...>), right after the target's
# gtest_discover_tests (whose PROPERTIES LABELS are <labels>): the tests that discovery creates at
# ctest time get <labels> plus the REQ labels of their marks. ctest runs a directory's
# TEST_INCLUDE_FILES in order, so this script sees the discovery's <target>_TESTS list.
function(sams_trace_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS;SOURCES")
  _sams_req_sources(sources ${arg_SOURCES})
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_req_labels.cmake)
  string(REPLACE ";" "," labels "${arg_LABELS}")
  _sams_req_marks(ignored gtest-script ${target} ${script} "${labels}" ${sources})
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# sams_req_labels(<out> <sources...>): the REQ labels of every mark in the sources (the union), as
# a CMake list, for a test added with add_test that runs those sources (a property group).
function(sams_req_labels out)
  _sams_req_sources(sources ${ARGN})
  _sams_req_marks(result labels ${sources})
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# sams_req_case_labels(<out> <case name> <sources...>): the REQ labels of the property that a kept
# case corpus/regressions/properties/<Suite>_<property>[_...].json was found by.
function(sams_req_case_labels out name)
  _sams_req_sources(sources ${ARGN})
  _sams_req_marks(result case-labels ${name} ${sources})
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# traceability_complete (fast tier, label "docs"): every test of this build has a REQ label, every
# mark names a known requirement, and every requirement has a test (a requirement without one: a stated
# gap until its issue adds tests). It reads the build's tests through ctest --show-only.
function(sams_trace_check)
  add_test(NAME traceability_complete
           COMMAND ${Python3_EXECUTABLE} ${SAMS_REQ_MARKS} check ${PROJECT_BINARY_DIR})
  set_tests_properties(traceability_complete PROPERTIES LABELS "docs;REQ:none" TIMEOUT 300)
endfunction()
