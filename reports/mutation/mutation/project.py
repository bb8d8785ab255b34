# SPDX-License-Identifier: MIT
"""The project as the mutation tool sees it: where the repository and the tool's files are, which
files of core/ are mutated, the two modes, and the git state a report names."""
from __future__ import annotations

import subprocess
from pathlib import Path

# reports/mutation/: this package lives in reports/mutation/mutation/
HERE = Path(__file__).resolve().parent.parent
REPO = HERE.parent.parent
EQUIVALENT = HERE / "equivalent.json"
REPORT_JSON = HERE / "report.json"
REPORT_MD = HERE / "report.md"
DEFAULT_WORKDIR = Path("/tmp/sams-mutants")

# The files of core/ that hold code: every file under core/include, core/src, core/capi and
# core/text is either here or in CORE_EXCLUDED with its reason (tests/test_catalogue.py checks it,
# so a new core file cannot be left out unnoticed).
CORE_FILES = [
    "core/include/sams/detail/braking_model_impl.hpp",
    "core/include/sams/detail/braking_star_impl.hpp",
    "core/include/sams/detail/physics_impl.hpp",
    "core/include/sams/detail/safety_zone_impl.hpp",
    "core/include/sams/detail/convex_hull_impl.hpp",
    "core/include/sams/detail/sampling_impl.hpp",
    "core/include/sams/detail/sampling_walk_impl.hpp",
    "core/include/sams/detail/vehicle_impl.hpp",
    "core/include/sams/detail/pipeline_impl.hpp",
    "core/include/sams/detail/common.hpp",
    "core/include/sams/scalar.hpp",
    "core/include/sams/limits.hpp",
    "core/include/sams/braking_model.hpp",
    "core/include/sams/safety_zone.hpp",
    "core/include/sams/convex_hull.hpp",
    "core/include/sams/sampling.hpp",
    "core/include/sams/pipeline.hpp",
    "core/include/sams/vehicle.hpp",
    "core/src/status.cpp",
    "core/src/braking_model.cpp",
    "core/src/safety_zone.cpp",
    "core/src/convex_hull.cpp",
    "core/src/sampling.cpp",
    "core/src/pipeline.cpp",
    "core/src/vehicle.cpp",
    "core/capi/sams_c.cpp",
]

# The files of core/ that are not mutated, and why.
CORE_EXCLUDED = {
    "core/include/sams/detail/soft_wide.hpp": "instantiated only where double is software (Cortex-M4F); the host's "
                                              "float32 core, which overlay mode mutates, never instantiates it, so "
                                              "every mutant would be identical code. Its evidence: test_soft_wide "
                                              "(bit for bit against IEEE) and target.qemu (docs/soft-double.md)",
    "core/include/sams/types.hpp": "declarations only: the public structs and their default member initialisers "
                                   "(array sizes come from capacity.hpp, domain limits from limits.hpp)",
    "core/include/sams/status.hpp": "declarations only: the Status enum (a mutated enumerator value is a different "
                                    "status, not a bug of the algorithm) and the Diagnostic struct",
    "core/include/sams/capacity.hpp": "preprocessor only: the build-time capacities (#define) and their "
                                      "static_asserts, both of which the tokenizer skips",
    "core/include/sams/sams.h": "declarations only: the C API's structs, enums and prototypes (the code is "
                                "core/capi/sams_c.cpp)",
    "core/text/describe.cpp": "the sentence of a diagnostic (sams_text): status printing, which issue 7 excludes "
                              "from the kill rate; its objects are not sams_core's, so overlay mode's "
                              "identical-object check would not see a mutant of it",
    "core/text/describe_c.cpp": "sams_describe of the C API: status printing in sams_text, as describe.cpp",
    "core/include/sams/detail/sampling_filter_impl.hpp": "step 3*'s float filter, compiled into sams_core only for FPUs without double (__ARM_FP without bit 3, the Cortex-M4F): the host's core objects hold none of it, so every mutant would be 'identical code'; its tests (tests/test_sampling_filter.cpp) instantiate it in their own TU, which overlay mode does not mutate. Mutating it needs a run on the M4F build (target/)",
    "core/include/sams/detail/sampling_filter_peaks_impl.hpp": "step 3*'s float filter, compiled into sams_core only for FPUs without double (__ARM_FP without bit 3, the Cortex-M4F): the host's core objects hold none of it, so every mutant would be 'identical code'; its tests (tests/test_sampling_filter.cpp) instantiate it in their own TU, which overlay mode does not mutate. Mutating it needs a run on the M4F build (target/)",
    "core/include/sams/detail/sampling_stream_impl.hpp": "step 3*'s vertices without the work buffer, compiled into sams_core only where SAMS_SCAN_STREAMED=1 (the Cortex-M7 firmware build, target/firmware): the host's core objects hold none of it, so every mutant would be 'identical code'. Its test (tests/test_sampling_filter.cpp: every vertex field, status and d_j against the buffered path) instantiates it in its own TU, which overlay mode mutates only for a white-box test (SAMS_CORE_WHITE_BOX). Marking it one would bring this file and the float filter's three into the catalogue together; that needs an overlay run to confirm the test builds against the mutated copy, and is not done yet",
    "core/include/sams/detail/sampling_filter_walk_impl.hpp": "step 3*'s float filter, compiled into sams_core only for FPUs without double (__ARM_FP without bit 3, the Cortex-M4F): the host's core objects hold none of it, so every mutant would be 'identical code'; its tests (tests/test_sampling_filter.cpp) instantiate it in their own TU, which overlay mode does not mutate. Mutating it needs a run on the M4F build (target/)",
}
# Where CORE_FILES and CORE_EXCLUDED must between them name every file (of these extensions).
CORE_DIRS = ("core/include", "core/src", "core/capi", "core/text")
CORE_SOURCE_SUFFIXES = (".hpp", ".h", ".cpp", ".c", ".ipp", ".inc", ".cc")

# Status printing (describe(), status_name()): run, reported apart, never in the kill rate (issue 7).
PRINTING_FILES = {
    "core/src/status.cpp": "describe() and status_name(): status printing, which issue 7 excludes from the kill rate",
}
MODES = ("overlay", "common")
# The name namespace sams::detail gets in the overlay build (core/CMakeLists.txt,
# SAMS_CORE_OVERLAY_DETAIL): the mangled names of the mutated core's helpers contain it.
OVERLAY_DETAIL = "sams_mutant_detail"


def git_describe():
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "core"], cwd=REPO, capture_output=True, text=True).stdout.strip()
        return {"commit": head, "core_modified": bool(dirty)}
    except OSError:
        return {}
