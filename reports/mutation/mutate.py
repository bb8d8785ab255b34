#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Mutation testing of core/: how many seeded bugs does the harness kill? (issue 7)

  mutate.py list     [selection] [--id-only]     the catalogue: one line per mutant (id, diff with -v)
  mutate.py run      [selection] [--jobs N] ...  build and test every selected mutant, append to results
  mutate.py sanity   [--jobs N]                  the six sanity mutants, every test of the tier each
  mutate.py report   [--merge DIR...] [--out D]  reports/mutation/report.json and report.md from results
  mutate.py show ID                              the diff of one mutant
  mutate.py baseline | cost                      prepare the jobs and time the tier / a file's rebuild

The code is the package mutation/ next to this file (its __init__.py names the modules, by concept).

Selection: --file PATH (repeatable, glob), --operator FAMILY[.VARIANT] (repeatable, prefix match),
--ids ID[,ID...] (repeatable), --exclude-file PATH, --limit N, --sample N [--stratify file|operator|
none] --seed S (a reproducible sample, by default stratified by file: every file gets its share),
--shard I/N (last: shard I of N of the selection; environment SAMS_SHARD=I/N is the same, the flag
wins).

Shards: a mutant's shard is a stable hash of its id (SHA-256 mod N), so the N shards partition any
selection, and a mutant is in the same shard on every machine and in every run (a shard resumes its
own mutants). `run --shard I/N` writes its result store (results.jsonl, last_run_meta.json; and the
report with --report) into WORKDIR/shard-I-of-N instead of reports/mutation/ (--store DIR chooses
another), so shards never write the same file; shards side by side on one machine need their own
--workdir (each job's copy and build dir is WORKDIR/<mode>/jobN). `report --merge DIR...` reports
the stores together: the report one machine running every mutant would write, but for the times
(each mutant's, their means, the estimates, the last run's) and the last run's job count, the jobs
of all shards.

Mutants come from a tokenizer that skips comments, string and character literals, preprocessor
lines and static_assert(...). Binary operators are recognised by the project's clang-format
layout: a binary operator has white space on both sides, a template bracket, a unary operator,
a pointer or reference declarator never does (checked on every site of the catalogue; a site the
rule gets wrong does not compile and is classified build_error, which is not counted).

Each mutant has a stable id "file:line:col:operator" (line and column 1-based, of the first
mutated character in the unmutated file) and a unified diff. A result records the SHA-256 of the
unmutated file and the mode that produced it, so a result of an older core, or of the other mode,
is not reused.

Two modes.

overlay (the default; the issue-7 measurement): only the production float32 build is mutated.
  The public headers declare `extern template ... <float>` for every entry point and core/src/*.cpp
  hold the float instantiations, so the float core's code is compiled only by core/src. Each job
  configures its build with -DSAMS_CORE_OVERLAY=<job>/ov/core/include (core/CMakeLists.txt): the
  targets that compile core/src (sams_core, and fuzz/'s sams_core_sanitized) read their core
  headers from that full copy of core/include, and the mutant is written into the copy. Tests,
  properties, fuzz harnesses and the double/MPFR reference compile against the unmutated
  core/include: the system under test is mutated with the oracle intact (the mutants an IR-level
  tool such as Mull would make of the production functions). A header mutant recompiles the 1-7
  core/src TUs that include the header (ninja's depfiles name the overlay files), not 39.
  ODR: the core TUs are compiled with -Ddetail=sams_mutant_detail, so every sams::detail helper of
  the mutated core (templates and inline functions, weak COMDAT symbols that the reference's
  double instantiations and the tests also emit) has its own mangled name and the linker cannot
  substitute an unmutated copy. Each mutant is also checked: a core object that defines a symbol
  of namespace sams that a non-core object of the build also defines is recorded (odr_shared).
  Mutants of limits.hpp constants that size a member array of a public type (types.hpp) are
  not_applicable here (the core and its callers would disagree on a struct layout: an ODR
  violation, not a bug of the core); they run in common mode.
  Identical object code: after sams_core is compiled, a mutant whose core objects are
  byte-identical to the unmutated ones is equivalent by construction (the compiler proved it:
  "trivial compiler equivalence"), status "equivalent" with equivalent_by "identical object code";
  no test runs (--no-tce runs them anyway).

common (--common-mode; the experiment): the old behaviour. The mutant is written into the job's
  copy of core/include itself, so the reference's double and MPFR instantiations carry the same
  bug as the float core (a common-mode fault: an oracle built from the same template cannot see
  it, only independent oracles and fixed expectations can). A header mutant inside a function
  body recompiles only the objects that hold code of that header (--rebuild selective: marker
  sections found by compute_sensitivity), others every object that includes the file.

Per mutant, a job (its own copy of the repository, overlay and Ninja build directory) writes the
mutant, builds sams_core (a mutant that does not compile fails there, in seconds), then takes the
tier's tests in a fixed order (cheapest first: unit, fuzz replay, core-only properties, property
replays, reference-judged properties) and builds only the targets of the next test just before
running it (ninja -j1 by default), stopping at the first failure (--all-tests: run every test).
A killed mutant thus links one or two executables, not 22. Then the file is restored (with a new
timestamp, so the next build recompiles it) together with any corpus file a failing property
wrote. Classification: killed (by which test first), survived, timeout, build_error (not counted),
equivalent (identical object code, or listed in equivalent.json with the reason; listed ones still
run, and are flagged if killed), not_applicable (overlay only, see above). Mutants of
core/src/status.cpp (describe(), status_name(): status printing, which issue 7 excludes) run but
are reported apart and never enter the kill rate.

Resume: results.jsonl is appended after every mutant (fsync), and a mutant that already has a
result for the current text of its file in the same mode is skipped, so an interrupted run
continues with the same command. A job that was killed mid-mutant restores its files on the next
start (mutant_in_progress.json). --jobs 2 runs two jobs in parallel (one per core), each with its
own copies; --time-budget stops taking new mutants after that many seconds; the per-mutant limits
are --build-timeout and --mutant-timeout (tests; default 4 x the tier's baseline + 120 s) with a
per-test limit of max(--test-timeout-min, --test-timeout-factor x its baseline).
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the package next to this file, however it is run

from mutation.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(doc=__doc__))
