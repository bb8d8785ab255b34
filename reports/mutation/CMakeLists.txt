# Mutation testing of core/ (issue 7): reports/mutation/mutate.py seeds one bug at a time into a
# copy of core/, rebuilds the fast tier incrementally in its own build directories (outside this
# build, under SAMS_MUTATION_WORKDIR) and runs it. Label "nightly": the whole catalogue takes
# hours. Results accumulate in reports/mutation/results.jsonl; a mutant with a result for the
# current text of its file is skipped, so an interrupted or time-boxed night resumes where the
# last one stopped (SAMS_MUTATION_BUDGET seconds per night, 0 = no limit). The test fails when
# the kill rate over the mutants with a result is below SAMS_MUTATION_FAIL_UNDER, or when a
# mutant listed as equivalent is killed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SAMS_MUTATION_WORKDIR "/tmp/sams-mutants-nightly" CACHE PATH "Scratch copies and build dirs of the mutation run")
set(SAMS_MUTATION_JOBS 2 CACHE STRING "Parallel mutant jobs (each with its own copy and build dir)")
# The whole catalogue is ~2000 mutants at ~1 min each (about 36 h on one job, half that with two
# jobs on a free machine): 8 h a night finish it in two or three nights, later nights re-run only
# the mutants of files that changed.
set(SAMS_MUTATION_BUDGET 28800 CACHE STRING "Seconds of mutants per run (0: the whole catalogue in one run)")
set(SAMS_MUTATION_FAIL_UNDER 0.85 CACHE STRING "Lowest acceptable kill rate")
add_test(NAME mutation_catalogue
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutate.py run
                 --jobs ${SAMS_MUTATION_JOBS} --workdir ${SAMS_MUTATION_WORKDIR}
                 --time-budget ${SAMS_MUTATION_BUDGET} --report --fail-under ${SAMS_MUTATION_FAIL_UNDER})
set_tests_properties(mutation_catalogue PROPERTIES LABELS "nightly" TIMEOUT 259200 RUN_SERIAL TRUE)
