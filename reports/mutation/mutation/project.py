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

# The files of core/ that hold code. types.hpp and status.hpp hold only declarations, an enum and
# default member initialisers (a mutated enum value is a different status, not a bug in the
# algorithm); they are left out.
CORE_FILES = [
    "core/include/sams/detail/braking_model_impl.hpp",
    "core/include/sams/detail/safety_zone_impl.hpp",
    "core/include/sams/detail/convex_hull_impl.hpp",
    "core/include/sams/detail/sampling_impl.hpp",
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
]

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
