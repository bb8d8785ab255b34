# Mutation testing of core/ (issue 7): reports/mutation/mutate.py seeds one bug at a time into the
# production float32 core and runs the fast tier on it, in its own copies and build directories
# (outside this build, under SAMS_MUTATION_WORKDIR, configured with -DSAMS_CORE_OVERLAY: only the
# core's own translation units see the mutant, the tests and the double/MPFR reference stay
# intact; see mutate.py's docstring). A mutant costs seconds: the 1-7 core TUs that include the
# mutated file recompile, and only the next test's executable is linked before it runs (stopping
# at the first failure). Label "nightly" only: never part of the fast tier (scripts/test.sh runs
# ctest -LE nightly). Results accumulate in reports/mutation/results.jsonl; a mutant with a
# result for the current text of its file is skipped, so an interrupted or time-boxed night
# resumes where the last one stopped (SAMS_MUTATION_BUDGET seconds per night, 0 = no limit). The
# test fails when overlay mode's kill rate over the mutants with a result (status printing,
# core/src/status.cpp, not counted) is below SAMS_MUTATION_FAIL_UNDER (issue 7: 95 %), or when a
# mutant listed as equivalent in equivalent.json is killed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SAMS_MUTATION_WORKDIR "/tmp/sams-mutants-nightly" CACHE PATH "Scratch copies and build dirs of the mutation run")
set(SAMS_MUTATION_JOBS 2 CACHE STRING "Parallel mutant jobs (each with its own copy and build dir, ninja -j1)")
# The whole catalogue (~2000 mutants) takes a few hours with two jobs (report.md, Cost); the
# budget is a safety net for a busy machine: the next night resumes.
set(SAMS_MUTATION_BUDGET 28800 CACHE STRING "Seconds of mutants per run (0: the whole catalogue in one run)")
set(SAMS_MUTATION_FAIL_UNDER 0.95 CACHE STRING "Lowest acceptable kill rate (issue 7: 95 %)")
add_test(NAME mutation_catalogue
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutate.py run
                 --jobs ${SAMS_MUTATION_JOBS} --workdir ${SAMS_MUTATION_WORKDIR}
                 --time-budget ${SAMS_MUTATION_BUDGET} --report --fail-under ${SAMS_MUTATION_FAIL_UNDER})
# REQ:none: it measures the tests (can they fail?), not a requirement of the core.
set_tests_properties(mutation_catalogue PROPERTIES LABELS "nightly;REQ:none" TIMEOUT 259200 RUN_SERIAL TRUE)
# The sharding of mutate.py (a partition of any selection) and the merge of shard stores into the
# one-machine report, on the committed results; no build, seconds.
add_test(NAME mutation_shard_merge
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_shard_merge.py)
set_tests_properties(mutation_shard_merge PROPERTIES LABELS "mutation;REQ:none")
# Every source file of core/ is in the catalogue or excluded with its reason (mutation/project.py).
add_test(NAME mutation_catalogue_files
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_catalogue.py)
set_tests_properties(mutation_catalogue_files PROPERTIES LABELS "mutation;REQ:none")
