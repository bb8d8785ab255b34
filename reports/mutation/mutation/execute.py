# SPDX-License-Identifier: MIT
"""One mutant on one job: write it, build, run the tier's tests in order (stopping at the first
failure unless asked for all), classify it (killed, survived, timeout, build_error, equivalent by
identical object code, not_applicable), restore the copy. Also what a test's output says about
the failure, and which failures are only the golden hashes (a change detector)."""
from __future__ import annotations

import hashlib
import json
import os
import re
import time
from pathlib import Path

from .job import Job, TierTest, file_sha
from .operators import Mutant

# Change detectors: tests that compare outputs with stored hashes. They kill any mutant that
# changes a bit of the demo vehicle's zones, including harmless ones; the report gives the kill
# rate with and without them (without: some test that checks a requirement fails).
GOLDEN = {"test_determinism": {"Determinism.GoldenHashes"}}


def semantic_failures(failures):
    out = []
    for f in failures or []:
        golden = GOLDEN.get(f["test"])
        cases = f.get("cases_failed")
        if golden and cases and set(cases) <= golden:
            continue
        out.append(f)
    return out


def run_mutant(job: Job, m: Mutant, stop_at_first=True) -> dict:
    """Writes the mutant into the job's copy, builds the core, then each test's targets just
    before the test runs (cheapest test first), classifies the mutant and restores the copy.
    Returns its result record."""
    t_start = time.time()
    path = job.mutant_path(m.file)
    original = (job.snapshot / m.file).read_text()
    assert hashlib.sha256(original.encode()).hexdigest() == m.src_sha, "snapshot differs from catalogue"
    rec = {"id": m.id, "file": m.file, "line": m.line, "col": m.col, "operator": m.operator,
           "note": m.note, "src_sha": m.src_sha, "job": job.index, "mode": job.mode,
           "excluded_tests": sorted(job.excluded)}
    if m.printing:
        rec["printing"] = True
    if job.mode == "overlay" and m.layout:
        rec["status"] = "not_applicable"
        rec["reason"] = (f"{m.layout} sizes a member array of a public type (types.hpp): mutated in the "
                         "core's headers only, the core and its callers would disagree on the struct's "
                         "layout (an ODR violation, not a bug of the core); run it with --common-mode")
        rec["wall_s"] = 0.0
        return rec
    selective = job.mode == "common" and job.opts.rebuild == "selective" and m.selective \
        and job.sensitivity is not None and m.file in job.sensitivity
    rec["rebuild"] = "overlay" if job.mode == "overlay" else ("selective" if selective else "full")
    stamp = path.stat()
    state = job.root / "mutant_in_progress.json"
    state.write_text(json.dumps({"file": m.file, "path": str(path), "mtime_ns": stamp.st_mtime_ns,
                                 "atime_ns": stamp.st_atime_ns, "selective": selective}))
    logs = []
    build_s = 0.0
    built = set()

    def build(targets):
        nonlocal build_s
        todo = [t for t in targets if t not in built]
        if not todo:
            return 0, ""
        left = max(1.0, job.opts.build_timeout - build_s)
        t0 = time.time()
        rc, log = job.ninja(todo, timeout=left)
        build_s += time.time() - t0
        logs.append(log)
        if rc == 0:
            built.update(todo)
        return rc, log

    def finish_build_stats():
        text = "".join(logs)
        rec["build_s"] = round(build_s, 1)
        rec["rebuilt"] = len(re.findall(r"Building CXX object", text))
        rec["linked"] = len(re.findall(r"Linking CXX executable", text))

    def build_failed(rc, log, target):
        if rc == 124:
            rec["status"] = "build_timeout"
        else:
            err = [l for l in log.splitlines() if "error:" in l or "undefined reference" in l]
            rec["build_error"] = (err[0] if err else log[-300:])[:300]
            rec["status"] = "build_error"
        rec["build_target"] = target

    try:
        path.write_text(m.apply(original))
        if selective:
            # the header keeps its timestamp, so ninja sees no change; the objects that hold its
            # code are deleted, so exactly those are compiled again (with the mutant)
            os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
            job.drop_objects(m.file)
        # the core first: a mutant that does not compile fails here, in seconds
        rc, log = build(["sams_core"])
        if rc != 0:
            build_failed(rc, log, "sams_core")
            finish_build_stats()
            return rec
        checked: set = set()
        odr: list[str] = []
        if job.mode == "overlay":
            changed = [o for o, h in job.core_hashes.items() if file_sha(job.build / o) != h]
            rec["changed_objects"] = [Path(o).name for o in changed]
            odr += job.odr_check(t_start, checked)
            if not changed and job.opts.tce:
                rec["status"] = "equivalent"
                rec["equivalent_by"] = "identical object code"
                finish_build_stats()
                return rec
        test_s = 0.0
        budget = job.opts.mutant_timeout or (4 * job.baseline_total + 120)
        failures = []
        passed = []
        status = "survived"
        for t in job.tests:
            rc, log = build(t.targets)
            if rc != 0:
                build_failed(rc, log, " ".join(t.targets))
                rec["tests_passed_before"] = passed
                finish_build_stats()
                if odr:
                    rec["odr_shared"] = odr
                return rec
            if job.mode == "overlay":
                odr += job.odr_check(t_start, checked)
            left = budget - test_s
            limit = min(max(job.opts.test_timeout_min, job.opts.test_timeout_factor * t.baseline_s), max(left, 1))
            res, dt, out = job.run_test(t, timeout=limit)
            test_s += dt
            if res == "pass":
                passed.append(t.name)
                continue
            if res == "timeout":
                failures.append({"test": t.name, "result": "timeout", "seconds": round(dt, 1)})
                if status == "survived":
                    status = "timeout"
            else:
                f = {"test": t.name, "result": "fail", "seconds": round(dt, 1)}
                f.update(parse_failure(t, out))
                failures.append(f)
                if status in ("survived", "timeout") and not any(x["result"] == "fail" for x in failures[:-1]):
                    status = "killed"
                    rec["killed_by"] = f.get("case") and f"{t.name} ({f['case']})" or t.name
                    if "cases" in f:
                        rec["cases"] = f["cases"]
            # a failure of the golden hashes alone (a change detector) does not stop the run: the
            # next failing test says whether a requirement-checking test sees the mutant too
            if stop_at_first and (res == "timeout" or semantic_failures(failures)):
                break
            if test_s > budget:
                break
        finish_build_stats()
        rec["test_s"] = round(test_s, 1)
        rec["status"] = status
        rec["failures"] = failures
        rec["all_tests"] = not stop_at_first
        if odr:
            rec["odr_shared"] = sorted(set(odr))
        return rec
    finally:
        # the original text with a new timestamp: the next build compiles it again (the objects
        # now hold the mutant, and ninja must not take them for up to date)
        path.write_text(original)
        if selective:
            os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
            job.drop_objects(m.file)  # they hold the mutant: compiled again on the next build
        job.restore_corpus()
        state.unlink()
        rec["wall_s"] = round(time.time() - t_start, 1)


def parse_failure(t: TierTest, out: str) -> dict:
    info = {}
    failed = []
    for m in re.finditer(r"^\[  FAILED  \] ([A-Za-z_0-9/.]+\.[A-Za-z_0-9/]+)(?: \(|,|$)", out, re.M):
        if m.group(1) not in failed:
            failed.append(m.group(1))
    if failed:
        info["case"] = failed[0]
        info["cases_failed"] = failed
    # RapidCheck: "Falsifiable after N tests" inside the [ RUN ] block of each property
    per = {}
    for block in re.split(r"^\[ RUN      \] ", out, flags=re.M)[1:]:
        name = block.split("\n", 1)[0].strip()
        m = re.search(r"Falsifiable after (\d+) tests?(?: and (\d+) shrinks?)?", block)
        if m:
            per[name] = int(m.group(1))
    if per:
        info["falsified_after"] = per
        first = failed[0] if failed and failed[0] in per else next(iter(per))
        info["cases"] = per[first]
    m = re.search(r"Falsifiable after (\d+) tests?(?: and (\d+) shrinks?)?", out)
    if m and "cases" not in info:
        info["cases"] = int(m.group(1))
    m = re.search(r"(ERROR: AddressSanitizer: [\w-]+|runtime error: [^\n]{0,120}|Segmentation fault)", out)
    if m:
        info["sanitizer"] = m.group(1)
    tail = [l for l in out.splitlines() if l.strip()][-6:]
    info["tail"] = "\n".join(tail)[-600:]
    return info
