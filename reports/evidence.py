#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The certification evidence bundle (SPEC §5 `sams evidence`).

Runs, with progress on stderr: the unit, CLI, reference and corpus-replay tests (ctest, JUnit
XML), the property suite at the tier, the numerical-error survey (float32 vs MPFR) with the
oracle margins, the physics check (BM-3) and the availability study (AV-1) when their tools are
built, the benchmark (cycle time against n, callgrind instructions per cycle), the last nightly
fuzz summary if there is one, line and branch coverage of core/ (gcovr) and its MC/DC (clang 19,
scripts/mcdc.sh). Writes reports/out/<UTC time>/ (index.html, evidence.json, junit.xml,
coverage.json, coverage/, mcdc.json, cases/) and points reports/out/latest at it. Exit status 1
when any requirement fails.

Only the Python standard library is used.
"""
from __future__ import annotations

import argparse
import datetime as dt
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from export_plot import export_html, step_export
from physics_section import physics_html
from target_section import step_target, target_html
from markdown_table import markdown_table, section as markdown_section
import shard_results  # sams evidence --from DIR: a sharded night's merged results
import bundle_manifest  # SHA256SUMS, the time fields, report.pdf (issue 18)
from hazards import hazard_evidence, hazard_html
from static_section import first_screen, mcdc_summary, static_summary

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "cmake"))
import req_marks  # noqa: E402 - the requirement list and the test -> requirement marks (REQ:<ID> labels)

REQUIREMENTS = req_marks.requirements(ROOT)
ASSUMPTIONS = [
    ("A1", "Static obstacles: the current position of obstacles suffices."),
    ("A2", "Circular braking: the vehicle keeps its curvature v/ω while braking (an approximation)."),
    ("A3a", "Energy dissipation depends only on the kinetic energy (an approximation, checked by BM-3)."),
    ("A3b", "|Ė|/v² does not increase with v: the straight braking curve is convex (the table must be)."),
    ("A3c", "Dissipation does not decrease with growing v (justifies the cubic extrapolation)."),
    ("A3d", "Dissipation is independent of location and time."),
    ("A4", "The verification tools work as specified; float and int abstract to ℝ and ℤ (tested: NUM-1, OVF-1)."),
    ("A5", "Correct system integration: the API is used as specified, on a suitable platform and compiler."),
    ("A6", "Real-time: the computation fits the cycle time (the benchmark gives the figures)."),
    ("A7", "Correct input intervals: the true (v, ω) lies in the velocity box."),
    ("A8", "Free space: laser readings minus their error bound bound the free space."),
]


def log(msg: str) -> None:
    print(f"[evidence {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def run(cmd, *, cwd=ROOT, env=None, timeout=None, check=False) -> subprocess.CompletedProcess:
    e = dict(os.environ)
    if env:
        e.update(env)
    return subprocess.run(cmd, cwd=cwd, env=e, timeout=timeout, check=check, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)


# ----- the steps ------------------------------------------------------------------------------

def step_ctest(build: Path, out: Path) -> dict:
    """Unit, CLI, reference and replay tests; the property label runs separately at its tier.
    Each test's result comes from the JUnit XML, its labels (REQ:<ID> among them) from ctest."""
    log("ctest: unit, cli, reference, fuzz replay, corpus replay")
    junit = out / "junit.xml"
    r = run(["ctest", "--test-dir", str(build), "-j", str(os.cpu_count() or 2), "-LE", "nightly|properties",
             "--output-junit", str(junit)], timeout=3600)
    (out / "ctest.log").write_text(r.stdout)
    results = junit_results(junit)
    ct = ctest_inventory(build)
    ct.update({"results": results, "failed": [n for n, v in results.items() if v == "fail"], "exit": r.returncode})
    for t in ct["tests"]:
        for lb in t["labels"]:
            d = ct["labels"].setdefault(lb, {"tests": 0, "failed": 0})
            d["tests"] += int(t["name"] in results)
            d["failed"] += int(results.get(t["name"]) == "fail")
    log(f"ctest: {len(results)} tests, {len(ct['failed'])} failed")
    return ct


def ctest_inventory(build: Path) -> dict:
    """Every test of the build with its labels (ctest --show-only=json-v1), no results yet."""
    try:
        tests = req_marks.ctest_tests(build)
    except (OSError, RuntimeError, json.JSONDecodeError, subprocess.SubprocessError) as e:
        log(f"ctest inventory: {e}")
        tests = []
    return {"tests": tests, "labels": {}, "results": {}, "failed": [], "exit": 0}


def junit_results(junit: Path) -> dict[str, str]:
    """test name -> pass / fail / not-run, from ctest's JUnit XML."""
    results = {}
    if junit.exists():
        for tc in ET.parse(junit).getroot().iter("testcase"):
            if tc.find("failure") is not None or tc.get("status") == "fail":
                results[tc.get("name", "")] = "fail"
            elif tc.find("skipped") is not None or tc.get("status") in {"notrun", "disabled"}:
                results[tc.get("name", "")] = "not-run"
            else:
                results[tc.get("name", "")] = "pass"
    return results


PROPERTY_RE = re.compile(r"^\[ RUN      \] (\S+)\.(\S+)$")


def step_properties(build: Path, tier: str, seed: int) -> dict:
    """Every property executable at the tier; cases, seed, verdict and classification per property."""
    exes = sorted((build / "bin").glob("properties_*"))
    heavy = {"properties_bm", "properties_sz", "properties_sc", "properties_num", "properties_bm3", "properties_av1"}
    results = {}
    for exe in exes:
        cases = (2000 if exe.name in heavy else 100000) if tier == "nightly" else (60 if exe.name in heavy else 300)
        log(f"properties: {exe.name} ({cases} cases each, seed {seed})")
        t0 = time.time()
        r = run([str(exe)], env={"RC_PARAMS": f"seed={seed} max_success={cases}"}, timeout=4 * 3600)
        current = None
        for line in r.stdout.splitlines():
            m = PROPERTY_RE.match(line)
            if m:
                current = f"{m.group(1)}_{m.group(2)}"
                results[current] = {"suite": m.group(1), "cases": 0, "verdict": "not-run", "seed": seed,
                                    "classes": [], "reproduce": None, "message": ""}
                continue
            if current is None:
                continue
            p = results[current]
            if line.startswith("[       OK ] ") and p["verdict"] == "not-run":
                # RapidCheck prints "OK, passed N tests" only for a property that classifies its
                # cases; a silent pass ran all of them.
                p["cases"] = cases
                p["verdict"] = "pass"
            elif line.startswith("OK, passed"):
                p["cases"] = int(line.split()[2])
                p["verdict"] = "pass"
            elif line.startswith("Falsifiable after"):
                p["cases"] = int(line.split()[2])
                p["verdict"] = "fail"
            elif "RC_PARAMS=\"reproduce=" in line:
                p["reproduce"] = line.strip()
            elif line.startswith("Gave up after"):
                p["verdict"] = "fail"
                p["message"] = line.strip()
            elif re.match(r"^\s*[0-9.]+% - ", line):
                p["classes"].append(line.strip())
            elif p["verdict"] == "fail" and line.startswith(current + ":"):
                p["message"] = line[len(current) + 1:].strip()[:400]  # keep_if_failing's sentence
        log(f"properties: {exe.name} done in {time.time() - t0:.1f} s")
    return results


def step_survey(build: Path, tier: str, seed: int, quick: bool = False) -> dict | None:
    exe = build / "bin" / "sams_num_survey"
    if not exe.exists():
        return None
    n = 20 if quick else 20000 if tier == "nightly" else 1000
    log(f"numerical survey: demo boxes + {n} random inputs, float32 vs MPFR")
    k = 5 if quick else 2000 if tier == "nightly" else 200
    log(f"oracle survey: every oracle on the first {k} inputs")
    r = subprocess.run([str(exe), "--random", str(n), "--seed", str(seed), "--oracles", str(k)], text=True,
                       capture_output=True, timeout=4 * 3600)
    try:
        return json.loads(r.stdout)
    except json.JSONDecodeError:
        return {"error": r.stdout[-2000:] + r.stderr[-2000:]}


def step_json_tool(build: Path, name: str, args: list[str], what: str) -> dict | None:
    exe = build / "bin" / name
    if not exe.exists():
        return None
    log(what)
    r = subprocess.run([str(exe), *args], text=True, capture_output=True, timeout=3600)
    try:
        return json.loads(r.stdout)
    except json.JSONDecodeError:
        return {"error": (r.stdout + r.stderr)[-2000:]}


def step_availability(build: Path) -> dict | None:
    """AV-1 on the demo AGV of scenes/sim_demo.json (paper Fig. 17-19, 24), judged against the paper."""
    d = step_json_tool(build, "sams_availability", ["--vehicle", str(ROOT / "scenes" / "sim_demo.json"), "--track", "0.5"],
                       "availability study (AV-1): zone area / simulated braking area, 1, 2, 9 measurements")
    if not d or "error" in d:
        return d
    paper = d["paper"]
    checks = []
    for m in ("1", "2", "9"):
        checks.append((f"straight, {m} measurements", d["straight"][m]["max"]["factor"] - 1,
                       paper["straight_overestimation"][m]))
        checks.append((f"worst case, {m} measurements", d["worst"][m]["factor"] - 1, paper["worst_overestimation"][m]))
    checks.append(("buffer radius at ±2 % encoders (m)", d["encoder"]["max_q"]["q"], paper["max_buffer_radius"]))
    d["checks"] = [{"what": w, "ours": o, "paper": p, "holds": o <= p} for w, o, p in checks]
    d["holds"] = all(c["holds"] for c in d["checks"])
    d["worst_factor"] = d["worst"]["1"]["factor"] - 1
    d["paper_worst_factor"] = paper["worst_overestimation"]["1"]
    transpose = lambda rows: [list(col) for col in zip(*rows)]
    d["overestimation"] = {"v": d["grid"]["v"], "w": d["grid"]["w"], "values": transpose(d["factor"]["2"])}
    d["buffer_radius"] = {"v": d["grid"]["v"], "w": d["grid"]["w"], "values": transpose(d["encoder"]["q"])}
    return d


CALLGRIND_CYCLES = (100, 200)  # two runs: their difference cancels start-up and configuration


def step_bench(build: Path, callgrind: bool = True) -> dict:
    sams = build / "bin" / "sams"
    log("benchmark: sams bench, n = 4 .. 64, and callgrind instructions per cycle")
    rows = []
    for n in (4, 8, 16, 32, 64):
        r = subprocess.run([str(sams), "bench", "--n", str(n), "--cycles", "3000"], text=True, capture_output=True)
        try:
            rows.append(json.loads(r.stdout))
        except json.JSONDecodeError:
            rows.append({"n": n, "error": r.stdout + r.stderr})
    instructions = None
    if callgrind and shutil.which("valgrind"):
        counts = []
        for cycles in CALLGRIND_CYCLES:
            r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null", str(sams), "bench",
                                "--n", "8", "--cycles", str(cycles)], text=True, capture_output=True)
            m = re.search(r"Collected : (\d+)", r.stderr)
            counts.append(int(m.group(1)) if m else None)
        if None not in counts:
            instructions = (counts[1] - counts[0]) / (CALLGRIND_CYCLES[1] - CALLGRIND_CYCLES[0])
    demo = json.loads((ROOT / "scenes" / "demo.json").read_text())  # the scene of `sams bench`
    return {"rows": rows, "instructions_per_cycle_n8": instructions, "callgrind_cycles": list(CALLGRIND_CYCLES),
            "arc_segments": demo.get("arc_segments"), "sectors": (demo.get("scanner") or {}).get("sectors")}


def step_coverage(out: Path) -> dict | None:
    """Line and branch coverage of core/ from the unit tests, core-only properties and replays."""
    if not shutil.which("gcovr"):
        return None
    cov = ROOT / "build-cov"
    log("coverage: instrumented build of core/ (build-cov), unit tests, properties, replays")
    r = run(["cmake", "-S", str(ROOT), "-B", str(cov), "-DCMAKE_BUILD_TYPE=Release", "-DSAMS_COVERAGE=ON"])
    if r.returncode != 0:
        return {"error": r.stdout[-2000:]}
    targets = ["sams_unit_tests", "properties_in1", "properties_ovf1", "properties_det1", "properties_hull",
               "replay_braking", "replay_hull"]
    r = run(["cmake", "--build", str(cov), "-j", str(os.cpu_count() or 2), "--target", *targets], timeout=3600)
    if r.returncode != 0:
        return {"error": r.stdout[-3000:]}
    for gcda in cov.rglob("*.gcda"):
        gcda.unlink()
    run(["ctest", "--test-dir", str(cov), "-L", "unit|properties|replay", "-j", str(os.cpu_count() or 2)],
        env={"RC_PARAMS": "seed=1 max_success=200"}, timeout=3600)
    (out / "coverage").mkdir(exist_ok=True)
    r = run(["gcovr", "--root", str(ROOT), "--filter", str(ROOT / "core"), "--object-directory", str(cov),
             "--json-summary", str(out / "coverage.json"), "--html-details", str(out / "coverage" / "index.html"),
             "--print-summary"], timeout=1800)
    summary = {}
    try:
        summary = json.loads((out / "coverage.json").read_text())
    except (OSError, json.JSONDecodeError):
        summary = {"error": r.stdout[-2000:]}
    return summary


def step_mcdc(out: Path) -> Path | None:
    """MC/DC of core/ (COV-1): scripts/mcdc.sh in build-mcdc/, its summary copied into the bundle
    (mcdc.json, mcdc.log). None where clang 19 is missing (exit 77) or nothing was written."""
    log("MC/DC: clang 19 coverage build of core/ (build-mcdc), unit tests, properties, replays")
    src = ROOT / "build-mcdc" / "mcdc.json"
    src.unlink(missing_ok=True)  # a summary of an earlier commit must not pass for this one
    r = run(["bash", str(ROOT / "scripts" / "mcdc.sh")], timeout=3600)
    (out / "mcdc.log").write_text(r.stdout[-20000:])
    if r.returncode == 77 or not src.exists():
        return None
    shutil.copy(src, out / "mcdc.json")
    return out / "mcdc.json"


def step_zones(build: Path, config: Path, out: Path) -> list[dict]:
    sams = build / "bin" / "sams"
    boxes = [("straight", "1.96:2.04", "-0.08:0.08"), ("curve", "1.96:2.04", "0.34:0.66"),
             ("spin", "-0.02:0.02", "0.9:1.1"), ("reverse", "-1.0:-0.8", "-0.1:0.1")]
    zones = []
    for name, v, w in boxes:
        log(f"zone: {name} (v {v}, w {w})")
        svg = out / f"zone_{name}.svg"
        r = subprocess.run([str(sams), "zone", "--config", str(config), "--v", v, "--w", w, "--svg", str(svg)],
                           text=True, capture_output=True)
        z = {"name": name, "v": v, "w": w, "exit": r.returncode}
        try:
            j = json.loads(r.stdout)
            z.update({"status": j.get("status"), "s": j.get("s"), "alpha": j.get("alpha"),
                      "buffer_radius": j.get("buffer_radius"), "points": len(j.get("points", []))})
        except json.JSONDecodeError:
            z["status"] = "error"
        z["svg"] = svg.read_text() if svg.exists() else ""
        zones.append(z)
    return zones


def step_cases(out: Path, props: dict, survey: dict | None) -> list[dict]:
    """Every counterexample as a replayable file in cases/, with its replay command."""
    cases_dir = out / "cases"
    cases_dir.mkdir(exist_ok=True)
    cases = []
    regressions = ROOT / "corpus" / "regressions"
    for f in sorted(regressions.rglob("*")):
        if f.is_file() and f.suffix not in {".md", ".txt"}:
            rel = f.relative_to(regressions)
            dest = cases_dir / str(rel).replace("/", "__")
            shutil.copy2(f, dest)
            cases.append({"file": f"cases/{dest.name}", "source": f"corpus/regressions/{rel}",
                          "kind": rel.parts[0], "replay": f"build/bin/sams replay corpus/regressions/{rel}"})
    if survey:
        for i, c in enumerate(survey.get("counterexamples", [])):
            dest = cases_dir / f"num_survey_{i}.json"
            dest.write_text(json.dumps(c))
            cases.append({"file": f"cases/{dest.name}", "source": "numerical survey", "kind": "NUM",
                          "replay": f"build/bin/sams replay {dest}"})
    return cases


# ----- verdicts ---------------------------------------------------------------------------------

def verdict(*parts: str) -> str:
    """fail if any part fails; pass if one passes; not-judged when nothing gave evidence."""
    if any(p == "fail" for p in parts):
        return "fail"
    if any(p == "pass" for p in parts):
        return "pass"
    return "not-judged"


def property_marks() -> dict[str, list[str]]:
    """RapidCheck property 'Suite_name' (step_properties' key) -> the requirements it is marked with."""
    marks = req_marks.marks(sorted(ROOT.glob("properties/*_props.cpp")))
    return {k.replace(".", "_", 1): ids for k, ids in marks.items()}


def traceability(ct: dict, props: dict) -> dict[str, list[dict]]:
    """requirement -> [{test, kind, result}]: every ctest test by its REQ:<ID> labels, with its result
    from the JUnit XML (not-run when this bundle did not run it), and every property by its mark."""
    matrix: dict[str, list[dict]] = {rid: [] for rid, _ in REQUIREMENTS}
    for t in ct.get("tests", []):
        if t["name"] not in ct["results"] and ({"properties", "nightly"} & set(t["labels"])):
            continue  # a property group or a nightly test: its properties are listed one by one below
        for rid in req_marks.req_ids(t["labels"]):
            if rid in matrix:
                matrix[rid].append({"test": t["name"], "kind": "ctest",
                                    "result": ct["results"].get(t["name"], "not-run")})
    marks = property_marks()
    for name, p in sorted(props.items()):
        for rid in marks.get(name, []):
            if rid in matrix:
                matrix[rid].append({"test": name, "kind": "property", "result": p["verdict"],
                                    "cases": p["cases"]})
    return matrix


def build_requirements(ct, props, survey, bench, fuzz, sim, avail, seed, matrix, mcdc=None) -> list[dict]:
    """Per requirement: its own tests (the traceability matrix) and the inputs that belong to it
    alone (survey, oracle margins, simulator, availability study); nothing shared across IDs."""
    reqs = []
    worst = (survey or {}).get("worst", {})
    cli_errors = sum(t["name"].startswith("cli.error.") for t in ct.get("tests", []))
    rows = {
        "BM-1": ("float32 BM vs MPFR BM at random (v, w); unit tests of τ's three branches", "property + unit tests"),
        "BM-2": ("oracle BM (own formula, MPFR) on a grid, random points and the extremes of every box",
                 "property + fuzz replay + reference tests"),
        "BM-3": ("simulated stops (§6.2 simulator) against BM of the table measured in it; viscous negative control",
                 "simulation property + tests"),
        "SZ-1": ("swept-arc oracle: λ grid, footprint boundary points, the motion's own points, q = 0",
                 "property + unit and reference tests"),
        "SZ-2": ("swept-arc oracle over the braking box (grid, corners, random), A(W; q); the hull keeps every point",
                 "property + unit and reference tests"),
        "SZ-3": ("swept-arc oracle over the velocity box through the oracle's BM, latency included",
                 "property + reference tests"),
        "SC-1": ("exact sector extents of A(W; q) (boundary rays and arc peaks, own code) vs d_j, both directions",
                 "property + unit tests + reference tests"),
        "NUM-1": ("float32 vs MPFR on the demo boxes and random inputs, every output", "survey + property + tests"),
        "NUM-2": ("A(W_ref; q_A + q_B) ⊆ A(W_f32; q_f32) on boundary points", "survey + property + tests"),
        "OVF-1": ("FP flags around the core on domain and adversarial values; ASan + UBSan + FP traps on every corpus",
                  "property + fuzz replay"),
        "IN-1": ("each domain rule broken alone → its status; buffers one short → untouched; "
                 f"{cli_errors} malformed CLI inputs", "property + unit + CLI tests"),
        "DET-1": ("allocation counter (replaced operator new), bit-identical reruns, golden hashes",
                  "property + unit tests"),
        "AV-1": ("zone area / simulated braking area over a (v, w) grid and at random (v, w), 1, 2 and 9 measurements",
                 "availability study + property"),
    }
    for rid, text in REQUIREMENTS:
        what, method = rows.get(rid, ("no test yet" if rid in req_marks.NO_TEST_YET else "—", "—"))
        tests = matrix.get(rid, [])
        parts = [t["result"] for t in tests]
        names = [t["test"] for t in tests if t["kind"] == "property"]
        entry = {"id": rid, "requirement": text, "checked": what, "method": method, "properties": names,
                 "tests": len(tests), "tests_failed": sum(t["result"] == "fail" for t in tests),
                 "cases": sum(t.get("cases", 0) for t in tests) + sum(t["result"] != "not-run" for t in tests
                                                                      if t["kind"] == "ctest"),
                 "seed": seed, "worst": None, "bound": None}
        if rid in {"NUM-1", "NUM-2"} and survey and "error" not in survey:
            entry["cases"] += survey.get("compared", 0)
            if rid == "NUM-1":
                parts.append("pass" if survey.get("num1_failures", 1) == 0 else "fail")
                w = max((v for v in worst.values()), key=lambda x: x["error"], default=None)
                if w:
                    entry["worst"] = w["error"]
                    entry["worst_where"] = w["where"]
                entry["bound"] = 1.0
                entry["note"] = "errors normalised by their bound (1 = at the bound); d_j in units"
            else:
                parts.append("pass" if survey.get("num2_failures", 1) == 0 else "fail")
                entry["worst"] = survey.get("num2_smallest_margin_m")
                entry["bound"] = 0.0
                entry["note"] = "smallest margin (m) by which the float32 zone contains the margin-free reference zone"
        margin_keys = {"BM-2": ["BM-2"], "SZ-1": ["SZ-1"], "SZ-2": ["SZ-2"], "SZ-3": ["SZ-3"],
                       "SC-1": ["SC-1"]}.get(rid)
        if margin_keys and survey and "margins" in survey:
            found = [(key, survey["margins"][key]) for key in margin_keys if key in survey["margins"]]
            if found:
                key, m = max(found, key=lambda km: km[1]["excess"])
                entry["worst"] = m["excess"]
                entry["worst_where"] = f"{key}, {m['input']}"
                entry["bound"] = 0.0
                entry["cases"] += survey.get("oracle_runs", 0)
                entry["note"] = ("largest excess beyond the zone or box over the oracle survey (m or rad; "
                                 "SC-1 in units beyond coverage or beyond 0.2 % + 1 unit); <= 0 holds")
                parts.append("pass" if m["excess"] <= 0 else "fail")
        if rid == "COV-1" and isinstance(mcdc, dict):
            # The measurement itself: reports/mcdc.py's verdict (0 unexplained, no stale row).
            entry["cases"] += mcdc["conditions"]
            entry["worst"] = mcdc["unexplained"]
            entry["bound"] = 0
            entry["note"] = (f"MC/DC of core/: {mcdc['shown']} of {mcdc['conditions']} conditions shown, "
                             f"{mcdc['justified']} justified, {mcdc['unexplained']} unexplained")
            parts.append("pass" if mcdc.get("holds") is True else "fail")
        if rid == "OVF-1" and fuzz:
            entry["cases"] += sum(t.get("execs", 0) for t in fuzz.get("targets", {}).values()) if isinstance(
                fuzz.get("targets"), dict) else 0
        bm3_gap = None
        if rid == "BM-3" and sim:
            vehicle = sim.get("vehicle") or {}
            entry["cases"] += sim.get("cases", 0)
            entry["worst"] = sim.get("worst_ratio")
            entry["bound"] = 1.0
            survey_ok = (sim.get("survey") or {}).get("bm_star_violations", 1) == 0
            parts.append("pass" if survey_ok else "fail")
            if vehicle.get("verdict") == "not judged":
                # Judged for the configured vehicle or not at all: a stated gap, never a pass.
                bm3_gap = vehicle.get("reason", "the configuration has no physics")
                entry["note"] = f"not judged for this vehicle: {bm3_gap}"
            elif vehicle:
                parts.append("pass" if vehicle.get("verdict") == "pass" else "fail")
                entry["worst_where"] = (f"{vehicle.get('model')} of {Path(vehicle.get('config', '')).name}, "
                                        f"(v, w) = {vehicle.get('worst_at')}")
                entry["note"] = (f"simulated stop / {vehicle.get('model')} over the vehicle's velocity domain "
                                 f"({vehicle.get('cases')} motions: grid, random, directed search); "
                                 "survey of random layouts in the physics section")
            if "error" in sim:
                parts.append("fail")
        if rid == "AV-1" and avail:
            holds = avail.get("holds")
            if holds is not None:
                parts.append("pass" if holds else "fail")
            entry["worst"] = avail.get("worst_factor")
            entry["bound"] = avail.get("paper_worst_factor")
            grid = avail.get("grid", {})
            entry["cases"] += len(grid.get("v", [])) * len(grid.get("w", [])) * 3
            paper = avail.get("paper_worst_factor")
            entry["note"] = ("worst overestimation (1 measurement) against the paper's "
                             f"{paper:.0%}" if isinstance(paper, (int, float)) else "worst overestimation (1 measurement)"
                             ) + "; every figure in the availability table"
        entry["verdict"] = verdict(*parts)
        if bm3_gap and entry["verdict"] != "fail":
            entry["verdict"] = "not-judged"
        reqs.append(entry)
    return reqs


# ----- plots (inline SVG, no dependencies) ------------------------------------------------------

def svg_line_plot(pid: str, title: str, xs, series: list[tuple[str, list, str]], xlabel: str, ylabel: str,
                  logy=False) -> str:
    w, h, l, r, t, b = 520, 300, 60, 20, 30, 45
    ys = [y for _, ys_, _ in series for y in ys_ if y is not None]
    if not xs or not ys:
        return f'<svg id="{pid}" width="{w}" height="60"><text x="10" y="30">{html.escape(title)}: no data</text></svg>'
    fy = (lambda y: math.log10(y)) if logy else (lambda y: y)
    x0, x1 = min(xs), max(xs)
    y0, y1 = min(fy(y) for y in ys), max(fy(y) for y in ys)
    if y1 == y0:
        y1 = y0 + 1
    y0 = min(y0, 0) if not logy else y0
    px = lambda x: l + (x - x0) / (x1 - x0 or 1) * (w - l - r)
    py = lambda y: h - b - (fy(y) - y0) / (y1 - y0) * (h - t - b)
    out = [f'<svg id="{pid}" xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">',
           f'<text x="{l}" y="18" font-size="13">{html.escape(title)}</text>',
           f'<line x1="{l}" y1="{h - b}" x2="{w - r}" y2="{h - b}" stroke="black"/>',
           f'<line x1="{l}" y1="{t}" x2="{l}" y2="{h - b}" stroke="black"/>']
    for x in xs:
        out.append(f'<text x="{px(x):.1f}" y="{h - b + 14}" text-anchor="middle">{x:g}</text>')
    for k in range(5):
        yv = y0 + (y1 - y0) * k / 4
        label = f"{10 ** yv:.3g}" if logy else f"{yv:.3g}"
        yy = h - b - (yv - y0) / (y1 - y0) * (h - t - b)
        out.append(f'<text x="{l - 4}" y="{yy + 4:.1f}" text-anchor="end">{label}</text>')
        out.append(f'<line x1="{l}" y1="{yy:.1f}" x2="{w - r}" y2="{yy:.1f}" stroke="#ddd"/>')
    for i, (name, ys_, color) in enumerate(series):
        pts = [(px(x), py(y)) for x, y in zip(xs, ys_) if y is not None]
        out.append(f'<polyline fill="none" stroke="{color}" stroke-width="2" points="' +
                   " ".join(f"{a:.1f},{c:.1f}" for a, c in pts) + '"/>')
        for a, c in pts:
            out.append(f'<circle cx="{a:.1f}" cy="{c:.1f}" r="3" fill="{color}"/>')
        out.append(f'<text x="{w - r - 150}" y="{t + 14 * (i + 1)}" fill="{color}">{html.escape(name)}</text>')
    out.append(f'<text x="{(l + w - r) / 2}" y="{h - 8}" text-anchor="middle">{html.escape(xlabel)}</text>')
    out.append(f'<text x="14" y="{(t + h - b) / 2}" transform="rotate(-90 14 {(t + h - b) / 2})" '
               f'text-anchor="middle">{html.escape(ylabel)}</text></svg>')
    return "\n".join(out)


def svg_histogram(pid: str, title: str, bins: list[dict]) -> str:
    w, h, l, b, t = 560, 300, 60, 60, 30
    if not bins:
        return f'<svg id="{pid}" width="{w}" height="60"><text x="10" y="30">{html.escape(title)}: no data</text></svg>'
    counts = [bn["count"] for bn in bins]
    top = max(math.log10(c + 1) for c in counts) or 1
    bw = (w - l - 20) / len(bins)
    out = [f'<svg id="{pid}" xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="10">',
           f'<text x="{l}" y="18" font-size="13">{html.escape(title)}</text>']
    for i, bn in enumerate(bins):
        hh = math.log10(bn["count"] + 1) / top * (h - t - b)
        x = l + i * bw
        over = bn["from"] >= 1.0
        out.append(f'<rect x="{x:.1f}" y="{h - b - hh:.1f}" width="{bw - 2:.1f}" height="{hh:.1f}" '
                   f'fill="{"#c0392b" if over else "#2e86c1"}"><title>{bn["from"]:.2g}–{bn["to"]:.2g}: {bn["count"]}</title></rect>')
        label = "0" if bn["to"] == 0 else f'{bn["to"]:.0e}'
        if i % 2 == 0 or i == len(bins) - 1:
            out.append(f'<text x="{x + bw / 2:.1f}" y="{h - b + 12}" text-anchor="end" '
                       f'transform="rotate(-45 {x + bw / 2:.1f} {h - b + 12})">{label}</text>')
    out.append(f'<text x="{(l + w) / 2}" y="{h - 6}" text-anchor="middle">normalised error (1 = the NUM-1 bound; log bins)</text>')
    out.append(f'<text x="14" y="{h / 2}" transform="rotate(-90 14 {h / 2})" text-anchor="middle">count (log scale)</text></svg>')
    return "\n".join(out)


def svg_heatmap(pid: str, title: str, xs, ys, grid, xlabel, ylabel, unit="") -> str:
    w, h, l, b, t, r = 560, 360, 60, 50, 30, 90
    if not xs or not ys or not grid:
        return f'<svg id="{pid}" width="{w}" height="60"><text x="10" y="30">{html.escape(title)}: no data</text></svg>'
    vals = [v for row in grid for v in row if v is not None]
    lo, hi = min(vals), max(vals)
    cw, ch = (w - l - r) / len(xs), (h - t - b) / len(ys)
    out = [f'<svg id="{pid}" xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="10">',
           f'<text x="{l}" y="18" font-size="13">{html.escape(title)}</text>']
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            v = grid[j][i]
            if v is None:
                color = "#eee"
            else:
                f = (v - lo) / (hi - lo or 1)
                color = f"rgb({int(40 + 215 * f)},{int(90 + 80 * (1 - f))},{int(200 * (1 - f))})"
            out.append(f'<rect x="{l + i * cw:.1f}" y="{h - b - (j + 1) * ch:.1f}" width="{cw + 0.5:.1f}" '
                       f'height="{ch + 0.5:.1f}" fill="{color}"><title>{x:g}, {y:g}: {v}</title></rect>')
    for i, x in enumerate(xs):
        if i % max(1, len(xs) // 6) == 0:
            out.append(f'<text x="{l + (i + 0.5) * cw:.1f}" y="{h - b + 14}" text-anchor="middle">{x:g}</text>')
    for j, y in enumerate(ys):
        if j % max(1, len(ys) // 6) == 0:
            out.append(f'<text x="{l - 4}" y="{h - b - (j + 0.5) * ch + 3:.1f}" text-anchor="end">{y:g}</text>')
    out.append(f'<text x="{w - r + 10}" y="{t + 10}">max {hi:.3g}{unit}</text>')
    out.append(f'<text x="{w - r + 10}" y="{h - b}">min {lo:.3g}{unit}</text>')
    out.append(f'<text x="{(l + w - r) / 2}" y="{h - 8}" text-anchor="middle">{html.escape(xlabel)}</text>')
    out.append(f'<text x="14" y="{(t + h - b) / 2}" transform="rotate(-90 14 {(t + h - b) / 2})" '
               f'text-anchor="middle">{html.escape(ylabel)}</text></svg>')
    return "\n".join(out)


def inline_svg(svg: str, prefix: str) -> str:
    """A drawing from `sams zone --svg`, with its ids prefixed so that several fit one page."""
    svg = re.sub(r"<\?xml[^>]*\?>", "", svg)
    svg = re.sub(r'id="([^"]+)"', lambda m: f'id="{prefix}-{m.group(1)}"', svg)
    return svg.replace("<svg ", f'<svg id="{prefix}" ', 1)


# ----- the page ---------------------------------------------------------------------------------

CSS = """
body{font-family:sans-serif;max-width:1180px;margin:24px auto;padding:0 16px;color:#222}
h1{font-size:24px}h2{border-bottom:1px solid #ccc;padding-bottom:4px;margin-top:32px}
table{border-collapse:collapse;margin:8px 0;font-size:13px}td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top}
th{background:#f3f3f3}.pass{background:#d5f5e3;font-weight:bold}.fail{background:#f5b7b1;font-weight:bold}
.not-run,.not-judged{background:#fdebd0}code{background:#f4f4f4;padding:1px 3px}.verdict-banner{padding:10px;font-size:18px}
td code{word-break:break-all}figure{display:inline-block;margin:8px;vertical-align:top}figcaption{font-size:12px;color:#555;max-width:560px}
.zone svg{max-width:560px;height:auto}
"""


def cell(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


def traceability_table(matrix: dict[str, list[dict]], verdicts: dict[str, str]) -> str:
    """The matrix requirement -> tests -> result, collapsed: one row per requirement, its tests inside."""
    rows = []
    for rid, tests in matrix.items():
        counts = {k: sum(t["result"] == k for t in tests) for k in ("pass", "fail", "not-run")}
        listing = "".join(f"<li class='{html.escape(t['result'])}'>{html.escape(t['test'])}: {html.escape(t['result'])}</li>"
                          for t in sorted(tests, key=lambda t: (t["result"] != "fail", t["test"])))
        gap = " — no test yet" if rid in req_marks.NO_TEST_YET and not tests else ""
        rows.append(f"<tr id='trace-{rid}'><td>{rid}</td><td class='{verdicts.get(rid, 'not-judged')}'>"
                    f"{verdicts.get(rid, 'not-judged')}</td><td>{len(tests)}{gap}</td><td>{counts['pass']}</td>"
                    f"<td>{counts['fail']}</td><td>{counts['not-run']}</td><td><details><summary>tests</summary>"
                    f"<ul>{listing}</ul></details></td></tr>")
    return ("<details id='traceability'><summary>Traceability: requirement → tests → result (a verdict comes "
            "from the requirement's own tests, ctest labels <code>REQ:&lt;ID&gt;</code>, and its own survey, "
            "simulation or study)</summary><table id='traceability-matrix'><tr><th>ID</th><th>verdict</th>"
            "<th>tests</th><th>pass</th><th>fail</th><th>not run</th><th></th></tr>" + "".join(rows) +
            "</table></details>")


def write_page(out: Path, ev: dict) -> None:
    reqs = ev["requirements"]
    overall = "fail" if any(r["verdict"] == "fail" for r in reqs) else "pass"
    p = []
    p.append(f"<!doctype html><html><head><meta charset='utf-8'><title>SAMS evidence {ev['stamp']}</title>"
             f"<style>{CSS}</style></head><body>")
    p.append(f"<h1>SAMS safety zone — certification evidence</h1>")
    p.append(f"<div id='overall' class='verdict-banner {overall}'>Overall verdict: {overall.upper()} "
             f"({sum(r['verdict'] == 'pass' for r in reqs)} pass, {sum(r['verdict'] == 'fail' for r in reqs)} fail, "
             f"{sum(r['verdict'] == 'not-judged' for r in reqs)} not judged) — tier {ev['tier']}, commit "
             f"<code>{html.escape(ev['environment']['commit'])}</code>, {ev['stamp']}</div>")
    p.append(first_screen(ev, hazard_html(ev.get("hazards", []))))
    p.append("<h2 id='scope'>Scope and assumptions</h2>")
    p.append("<p>The float32 implementation in <code>core/</code> of the SAMS algorithm (Täubig et al., Autonomous "
             "Robots 2012): braking model over a velocity box (step 1*), the sphere-swept convex hull of everything "
             f"the vehicle sweeps while braking (step 2*), its laser-scan form (step 3*). Vehicle: "
             f"<code>{html.escape(ev['config_file'])}</code>.</p>")
    p.append("<details><summary>assumptions A1–A8 and the input domain</summary>")
    p.append("<table id='assumptions'><tr><th>assumption</th><th>statement</th></tr>" +
             "".join(f"<tr><td>{a}</td><td>{html.escape(t)}</td></tr>" for a, t in ASSUMPTIONS) + "</table>")
    p.append("<table id='domain'><tr><th>input</th><th>domain (SPEC §3, with this project's extensions)</th></tr>" +
             "".join(f"<tr><td>{html.escape(a)}</td><td>{html.escape(b)}</td></tr>" for a, b in DOMAIN) + "</table></details>")
    p.append("<h2 id='requirements-heading'>Requirements</h2>")
    p.append("<table id='requirements'><tr><th>ID</th><th>requirement</th><th>what was checked</th><th>method</th>"
             "<th>cases / execs</th><th>seed</th><th>verdict</th><th>worst observed</th><th>bound</th></tr>")
    for r in reqs:
        p.append(f"<tr id='req-{r['id']}'><td>{r['id']}</td><td>{html.escape(r['requirement'])}</td>"
                 f"<td>{html.escape(r['checked'])}</td><td>{html.escape(r['method'])}</td><td>{r['cases']}</td>"
                 f"<td>{r['seed']}</td><td class='{r['verdict']}'>{r['verdict']}</td><td>{cell(r.get('worst'))}"
                 f"{(' at ' + html.escape(r['worst_where'])) if r.get('worst_where') else ''}</td>"
                 f"<td>{cell(r.get('bound'))}</td></tr>")
    p.append("</table>")
    p.append(traceability_table(ev["traceability"], {r["id"]: r["verdict"] for r in reqs}))
    failing = [(k, v) for k, v in ev["properties"].items() if v["verdict"] == "fail"]
    p.append("<h2 id='findings'>Findings and counterexamples</h2>")
    if failing:
        p.append("<table id='failing-properties'><tr><th>property</th><th>after</th><th>message</th><th>reproduce</th></tr>")
        for k, v in failing:
            p.append(f"<tr class='fail'><td>{k}</td><td>{v['cases']}</td><td>{html.escape(v['message'])}</td>"
                     f"<td><code>{html.escape(v['reproduce'] or '')}</code><br>case: "
                     f"<code>corpus/regressions/properties/{k}.json</code> — <code>build/bin/sams replay "
                     f"corpus/regressions/properties/{k}.json</code></td></tr>")
        p.append("</table>")
    if ev["ctest"]["failed"]:
        p.append("<p class='fail'>Failing tests: " + ", ".join(html.escape(n) for n in ev["ctest"]["failed"]) + "</p>")
    p.append("<p>Every finding ever made, one row each (table from <code>corpus/README.md</code>; each row's "
             "note is copied into <code>notes/</code>): the fixed ones replay under ctest from "
             "<code>corpus/regressions/</code> or a named test, the open ones are kept in <code>corpus/open/</code>.</p>")
    p.append(findings_table(out))
    p.append("<table id='cases'><tr><th>case file</th><th>from</th><th>replay</th></tr>" +
             "".join(f"<tr><td><a href='{html.escape(c['file'])}'>{html.escape(c['file'])}</a></td>"
                     f"<td>{html.escape(c['source'])}</td><td><code>{html.escape(c['replay'])}</code></td></tr>"
                     for c in ev["cases"]) + "</table>")
    p.append("<h2 id='plots'>Plots</h2>")
    p.append("<h3>Safety zones of the demo vehicle (paper Fig. 20–23)</h3>")
    for z in ev["zones"]:
        p.append(f"<figure class='zone'>{inline_svg(z.pop('svg', ''), 'zone-' + z['name'])}<figcaption>{z['name']}: "
                 f"v {z['v']}, w {z['w']} → {z.get('status')}, s {z.get('s')}, α {z.get('alpha')}, "
                 f"q {z.get('buffer_radius')}</figcaption></figure>")
    p.append(export_html(ev.get("export")))
    p.append(physics_html(ev.get("physics"), ev.get("availability")))
    p.append(target_html(ev.get("target"), (ev.get("bench") or {}).get("instructions_per_cycle_n8")))
    p.append("<h3>Availability, buffer radius, cycle time, numerical error</h3>")
    p.extend(ev["plots"].values())
    av = ev.get("availability") or {}
    if av.get("checks"):
        p.append(f"<h3>Availability (AV-1) — {html.escape(av['vehicle']['name'])}, mass {av['vehicle']['mass']} kg, "
                 f"D {av['vehicle']['D']:.3f} m</h3>")
        p.append("<table id='availability'><tr><th>overestimation</th><th>this vehicle</th><th>paper</th><th></th></tr>" +
                 "".join(f"<tr><td>{html.escape(c['what'])}</td><td>{c['ours']:.3g}</td><td>{c['paper']:.3g}</td>"
                         f"<td class='{'pass' if c['holds'] else 'fail'}'>{'within' if c['holds'] else 'beyond'}</td></tr>"
                         for c in av["checks"]) + "</table>")
    p.append("<h2 id='survey'>Numerical survey (NUM-1, NUM-2)</h2>")
    s = ev.get("survey") or {}
    if s and "error" not in s:
        p.append(f"<p>{s['compared']} inputs compared (demo boxes + {s['random']} random, seed {s['seed']}); refused by "
                 f"both: {html.escape(json.dumps(s['refused']))}; NUM-1 failures {s['num1_failures']}, NUM-2 failures "
                 f"{s['num2_failures']}; smallest NUM-2 margin {s['num2_smallest_margin_m']:.3g} m.</p>")
        p.append("<table id='num1-worst'><tr><th>output</th><th>worst / bound</th><th>where</th></tr>" +
                 "".join(f"<tr><td>{k}</td><td>{v['error']:.3g}</td><td>{html.escape(v['where'])}</td></tr>"
                         for k, v in s.get("worst", {}).items()) + "</table>")
    p.append("<h2 id='benchmark'>Benchmark</h2>")
    b = ev["bench"]
    p.append("<table id='bench-table'><tr><th>n</th><th>median µs</th><th>min µs</th><th>max µs</th></tr>" +
             "".join(f"<tr><td>{r.get('n')}</td><td>{cell(r.get('median_us'))}</td><td>{cell(r.get('min_us'))}</td>"
                     f"<td>{cell(r.get('max_us'))}</td></tr>" for r in b["rows"]) + "</table>")
    cycles = b.get("callgrind_cycles") or CALLGRIND_CYCLES
    p.append(f"<p>callgrind: {cell(b.get('instructions_per_cycle_n8'))} instructions per cycle (n = 8, "
             f"L = {cell(b.get('arc_segments'))}, {cell(b.get('sectors'))} sectors; difference of {cycles[1]} and "
             f"{cycles[0]} cycles).</p>")
    p.append(shard_results.night_html(ev.get("night")))
    p.append("<h2 id='fuzzing'>Fuzzing</h2>")
    fz = ev.get("fuzz")
    if fz and isinstance(fz.get("targets"), list):
        p.append(f"<p id='fuzz-summary'>Last nightly run (<code>fuzz/nightly</code>): {html.escape(str(fz.get('started')))} to "
                 f"{html.escape(str(fz.get('finished')))}, {fz.get('jobs')} job(s); anything found: {fz.get('found_anything')}.</p>")
        p.append("<table id='fuzz-table'><tr><th>target</th><th>seconds</th><th>executions</th><th>exec/s</th>"
                 "<th>coverage</th><th>features</th><th>corpus before → after</th><th>new findings</th><th>known open</th></tr>" +
                 "".join(f"<tr><td>{html.escape(t.get('target', ''))}</td><td>{cell(t.get('seconds'))}</td><td>{cell(t.get('execs'))}</td>"
                         f"<td>{cell(t.get('exec_per_s'))}</td><td>{cell(t.get('coverage'))}</td><td>{cell(t.get('features'))}</td>"
                         f"<td>{(t.get('corpus_before') or {}).get('files')} → {(t.get('corpus_after') or {}).get('files')}</td>"
                         f"<td>{cell(t.get('findings_new'))}</td>"
                         f"<td>{len(t.get('known_open', []))}</td></tr>" for t in fz["targets"]) + "</table>")
    else:
        p.append("<p id='fuzz-summary'>no nightly fuzz run recorded (reports/fuzz/latest.json)</p>")
    ttf = ev.get("time_to_find")
    if ttf:
        p.append(f"<p>Can the targets find bugs? <code>{html.escape(ttf.get('command', ''))}</code> on {html.escape(ttf.get('commit', '')[:12])}: "
                 "each known bug seeded alone, the target fuzzed from its seeds, the crash file replayed on the unmutated core.</p>")
        p.append("<table id='time-to-find'><tr><th>bug</th><th>target</th><th>found</th><th>seconds</th><th>finding</th>"
                 "<th>replay on the fixed core</th></tr>" +
                 "".join(f"<tr><td>{html.escape(m['mutation'])}</td><td>{html.escape(m['target'])}</td><td>{m.get('found')}</td>"
                         f"<td>{cell(m.get('seconds'))}</td><td>{html.escape(m.get('finding', ''))}</td>"
                         f"<td>{html.escape(m.get('replay_on_fixed_core', '-'))}</td></tr>" for m in ttf.get("mutations", [])) + "</table>")
    p.append("<h2 id='mutation'>Mutation testing of core/</h2>")
    mu = ev.get("mutation")
    if mu and "overall" in mu:
        o = mu["overall"]
        p.append(f"<p id='mutation-summary'><code>reports/mutation/mutate.py</code> ({html.escape(str(mu.get('mode')))} mode: "
                 f"the float32 production build mutated, reference and tests intact), results of "
                 f"{html.escape(str(mu.get('generated')))} on {html.escape(str((mu.get('git') or {}).get('commit', ''))[:12])}: "
                 f"{o.get('killed')} killed of {o.get('counted')} counted, kill rate {cell(o.get('kill_rate'))} "
                 f"(without the golden hashes {cell(o.get('kill_rate_without_golden'))}); {o.get('with_result')} of "
                 f"{(mu.get('catalogue') or {}).get('total')} mutants have a result.</p>")
        p.append("<table id='mutation-table'><tr><th>file</th><th>run</th><th>killed</th><th>survived</th><th>timeout</th>"
                 "<th>kill rate</th></tr>" +
                 "".join(f"<tr><td>{html.escape(f)}</td><td>{cell(r.get('with_result'))}</td><td>{cell(r.get('killed'))}</td>"
                         f"<td>{cell(r.get('survived'))}</td><td>{cell(r.get('timeout'))}</td><td>{cell(r.get('kill_rate'))}</td></tr>"
                         for f, r in (mu.get("per_file") or {}).items() if r.get("with_result")) + "</table>")
        p.append("<details><summary>survivors (" + str(len(mu.get("survivors", []))) + ")</summary>" +
                 "".join(f"<pre>{html.escape(sv.get('id', ''))}\n{html.escape(sv.get('diff', ''))}</pre>" for sv in mu.get("survivors", [])) +
                 "</details>")
    else:
        p.append("<p id='mutation-summary'>no mutation report (reports/mutation/report.json)</p>")
    p.append("<h2 id='coverage'>Coverage of core/</h2>")
    cov = ev.get("coverage") or {}
    if "line_percent" in cov:
        p.append(f"<p id='coverage-summary'>lines {cov['line_percent']:.1f} % ({cov.get('line_covered')}/{cov.get('line_total')}), "
                 f"branches {cov.get('branch_percent', 0):.1f} % ({cov.get('branch_covered')}/{cov.get('branch_total')}) — "
                 f"<a href='coverage/index.html'>details</a>; MC/DC and static analysis: the summary at the top.</p>")
    else:
        p.append(f"<p id='coverage-summary'>not available: {html.escape(str(cov.get('error', 'gcovr missing'))[:500])}</p>")
    p.append("<h2 id='environment'>Tools, packages, flags</h2>")
    env = ev["environment"]
    p.append("<table id='tools'>" + "".join(f"<tr><td>{html.escape(k)}</td><td><code>{html.escape(str(v))}</code></td></tr>"
                                            for k, v in env.items()) + "</table>")
    p.append("</body></html>")
    (out / "index.html").write_text("\n".join(p))


def findings_table(out: Path) -> str:
    """corpus/README.md's findings table as HTML. A link to a note (corpus/notes/<id>.md) points at its
    copy in the bundle's notes/; a malformed row raises MarkdownTableError with its line number."""
    readme = ROOT / "corpus" / "README.md"
    if not readme.exists():
        return ""
    body, first_line = markdown_section(readme.read_text(), "Findings")
    notes = out / "notes"

    def href(target: str) -> str:
        path = (readme.parent / target).resolve()
        if "://" in target or not path.is_file() or path.parent != (ROOT / "corpus" / "notes").resolve():
            return target
        notes.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, notes / path.name)
        return f"notes/{path.name}"

    return markdown_table(body, "findings-table", first_line, href)


DOMAIN = [
    ("every number", "finite (no NaN, no ±inf)"),
    ("shape", "1 … 64 points; |x|, |y| ≤ 100 m"),
    ("braking table", "1 … 16 measurements; 0 < v_1 < … < v_m ≤ 30 m/s; 0 < s_j ≤ 1000 m; s_j / v_j ≤ 1000 s "
                      "(added: overflow of τ); convex through (0, 0) (A3b)"),
    ("latency", "0 … 10 s"),
    ("arc_segments L", "5 … 64; |α| / L < π/2 for α_min and α_max"),
    ("velocity box", "v_min ≤ v_max, ω_min ≤ ω_max; |v| ≤ 30 m/s, |ω| ≤ 20 rad/s; u ≤ 1.5 v_m at every candidate"),
    ("braking box", "α_max − α_min ≤ 2π (added: beyond one turn q outgrows float32, NUM-1)"),
    ("scanner", "unit in [1e-6, 1] m; 1 ≤ N ≤ 4096; −π ≤ φ_0 < φ_1 ≤ π (π as the float nearest π); position in "
                "conv(shape); every d_j ≤ 2^20 units (added: float32 resolution, NUM-1)"),
    ("buffers", "caller-provided; too small → capacity_exceeded, nothing written past the end"),
]


def environment(build: Path) -> dict:
    def out(cmd):
        try:
            return subprocess.run(cmd, text=True, capture_output=True, timeout=30).stdout.strip().splitlines()[0]
        except Exception:  # noqa: BLE001 - a missing tool is reported, not fatal
            return "not found"
    env = {"commit": out(["git", "-C", str(ROOT), "rev-parse", "HEAD"]),
           "dirty": bool(out(["git", "-C", str(ROOT), "status", "--porcelain"]) not in ("", "not found")),
           "g++": out(["g++", "--version"]), "clang++-19": out(["clang++-19", "--version"]),
           "cmake": out(["cmake", "--version"]), "gcovr": out(["gcovr", "--version"]),
           "valgrind": out(["valgrind", "--version"]), "python": sys.version.split()[0]}
    for pkg in ("libboost-dev", "libmpfr-dev", "libeigen3-dev", "librapidcheck-dev", "libgtest-dev",
                "libbenchmark-dev", "nlohmann-json3-dev", "libclang-rt-19-dev"):
        env[pkg] = out(["dpkg-query", "-W", "-f=${Version}", pkg])
    cache = build / "CMakeCache.txt"
    if cache.exists():
        text = cache.read_text()
        for key in ("CMAKE_BUILD_TYPE", "CMAKE_CXX_FLAGS_RELEASE", "CMAKE_CXX_COMPILER"):
            m = re.search(rf"^{key}:\w+=(.*)$", text, re.M)
            env[key] = m.group(1) if m else ""
    env["flags (all)"] = "-O2 -ffp-contract=off (no -march=native, no -ffast-math)"
    env["flags (core)"] = "-Wall -Wextra -Wconversion -Wdouble-promotion -Wswitch-enum -Wshadow -Werror -fno-exceptions -fno-rtti"
    env["flags (fuzz)"] = "clang -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -ffp-exception-behavior=strict"
    return env


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default=str(ROOT / "scenes" / "demo.json"))
    ap.add_argument("--tier", choices=["fast", "nightly"], default="fast")
    ap.add_argument("--out", default=None, help="bundle folder (default reports/out/<UTC time>)")
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--seed", type=int, default=None, help="RapidCheck and survey seed (fast: 20261212; nightly: fresh)")
    ap.add_argument("--skip", default="", help="comma-separated steps to skip: ctest,properties,survey,coverage,mcdc,bench")
    ap.add_argument("--quick", action="store_true",
                    help="a seconds-long page for the render test: no ctest, properties, coverage, MC/DC or callgrind, a 20-input survey")
    ap.add_argument("--from", dest="from_dir", default=None,
                    help="a sharded night's results (merged or shard files): properties, fuzz and mutation from DIR")
    a = ap.parse_args()
    build = Path(a.build)
    skip = set(filter(None, a.skip.split(",")))
    if a.quick:
        skip |= {"ctest", "properties", "coverage", "mcdc", "callgrind"}
    stamp = dt.datetime.now(dt.timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    out = Path(a.out) if a.out else ROOT / "reports" / "out" / stamp
    out.mkdir(parents=True, exist_ok=True)
    seed = a.seed if a.seed is not None else (20261212 if a.tier == "fast" else int(time.time()))
    t0 = time.time()
    log(f"bundle {out} (tier {a.tier}, seed {seed})")
    ct = step_ctest(build, out) if "ctest" not in skip else ctest_inventory(build)
    night = shard_results.load(Path(a.from_dir)) if a.from_dir else None
    props = night["properties"] if night else step_properties(build, a.tier, seed) if "properties" not in skip else {}
    survey = step_survey(build, a.tier, seed, a.quick) if "survey" not in skip else None
    sim = step_json_tool(build, "sams_physics_check", ["--config", a.config, "--tier", a.tier, "--seed", str(seed)],
                         "physics check (BM-3): the vehicle's BM* over its velocity domain, and the layout survey")
    avail = step_availability(build)
    bench = step_bench(build, "callgrind" not in skip) if "bench" not in skip else {"rows": [], "instructions_per_cycle_n8": None}
    fuzz_file = ROOT / "reports" / "fuzz" / "latest.json"
    fuzz = json.loads(fuzz_file.read_text()) if fuzz_file.exists() else None
    mutation_file = ROOT / "reports" / "mutation" / "report.json"
    mutation = json.loads(mutation_file.read_text()) if mutation_file.exists() else None
    if mutation:
        mutation.pop("mutants", None)  # the per-mutant list stays in report.json
    if night:
        fuzz, mutation = night["fuzz"] or fuzz, night["mutation"] or mutation
    ttf_file = ROOT / "reports" / "fuzz" / "time_to_find.json"
    time_to_find = json.loads(ttf_file.read_text()) if ttf_file.exists() else None
    coverage = step_coverage(out) if "coverage" not in skip else None
    # A sharded night measured MC/DC in its own job (build-mcdc/mcdc.json, nightly.yml).
    mcdc_file = step_mcdc(out) if "mcdc" not in skip and not night else None
    zones = step_zones(build, Path(a.config), out)
    log("export: sams export --format nav2 of the vehicle's velocity bands")
    export = step_export(build / "bin" / "sams", Path(a.config), out)
    cases = step_cases(out, props, survey)
    plots = {
        "cycle": svg_line_plot("plot-cycle-time", "Cycle time against n (paper Fig. 25)",
                               [r.get("n") for r in bench["rows"] if "median_us" in r],
                               [("median µs, steps 1*–3*", [r.get("median_us") for r in bench["rows"] if "median_us" in r],
                                 "#2e86c1")], "footprint points n", "µs per cycle"),
        "histogram": svg_histogram("plot-num1-histogram", "NUM-1: normalised errors of every output",
                                   (survey or {}).get("histogram", [])),
    }
    plots["overestimation"] = svg_heatmap(
        "plot-overestimation", "Overestimation area(zone) / area(braking) over (v, w) (paper Fig. 19)",
        *(avail_grid(avail, "overestimation")), "v (m/s)", "w (rad/s)")
    plots["buffer"] = svg_heatmap(
        "plot-buffer-radius", "Buffer radius q for ±2 % encoder error (paper Fig. 24)",
        *(avail_grid(avail, "buffer_radius")), "v (m/s)", "w (rad/s)", " m")
    matrix = traceability(ct, props)
    mcdc = mcdc_summary(mcdc_file) if mcdc_file else mcdc_summary()
    # COV-1's verdict counts a measurement of this run (or of this night's MC/DC job) only.
    reqs = build_requirements(ct, props, survey, bench, fuzz, sim, avail, seed, matrix,
                              mcdc if mcdc_file or night else None)
    ev = {"stamp": stamp, "tier": a.tier, "seed": seed, "config_file": a.config, "requirements": reqs,
          "traceability": matrix,
          "ctest": ct, "properties": props, "survey": survey, "physics": sim, "availability": avail,
          "bench": bench, "fuzz": fuzz, "time_to_find": time_to_find, "mutation": mutation, "coverage": coverage, "zones": zones, "export": export, "cases": cases,
          "environment": environment(build), "elapsed_s": None}
    ev["night"] = night["night"] if night else None  # shard counts and seeds of a sharded night
    ev["coverage"] = dict(coverage or {}, mcdc=mcdc)  # COV-1
    ev["static_analysis"] = static_summary(build)
    ev["hazards"] = hazard_evidence(matrix, reqs)
    ev["target"] = step_target(build)  # TGT-1: build/target/report.json of ctest -L target (reports/target_section.py)
    ev["elapsed_s"] = round(time.time() - t0, 1)
    ev["plots"] = plots
    write_page(out, ev)
    ev.pop("plots")
    for z in ev["zones"]:
        z.pop("svg", None)
    ev["pdf"] = bundle_manifest.print_pdf(out)  # beside index.html, of the page just written
    (out / "evidence.json").write_text(json.dumps(ev, indent=1, default=str))
    bundle_manifest.write_manifest(out)  # last: every file of the bundle (sha256sum -c SHA256SUMS)
    latest = ROOT / "reports" / "out" / "latest"
    if not a.out:
        if latest.is_symlink() or latest.exists():
            latest.unlink()
        latest.symlink_to(stamp)
    failed = [r["id"] for r in reqs if r["verdict"] == "fail"]
    log(f"done in {ev['elapsed_s']} s: " + (f"FAIL {', '.join(failed)}" if failed else "every requirement run passed")
        + f" — {out / 'index.html'}")
    return 1 if failed else 0


def avail_grid(avail: dict | None, key: str):
    """(xs, ys, grid) of one map of the availability study, or empty."""
    if not avail or key not in avail:
        return [], [], []
    m = avail[key]
    return m.get("v", []), m.get("w", []), m.get("values", [])


if __name__ == "__main__":
    sys.exit(main())
