#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A sharded night renders like a single-machine one: `evidence.py --from DIR` on the results of
4 shards and on those of one machine (--shard 1/1) give the same evidence.json but for the stamp,
the time and the night's record, which names 4 shards and 1, with the same seeds; the page of each
shows the night (seeds, shard counts). The shard results: a property group run at both shard
counts, fuzz/nightly shard summaries as the plan of fuzz/shards.py lays them out (no fuzzing:
their execution figures are made up here, the same for both), and the committed mutation store
split by mutate.py's shard hash.

    test_evidence_from_shards.py BUILD_DIR
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "fuzz"))
sys.path.insert(0, str(ROOT / "reports" / "mutation"))
import shards as fuzz_shards  # noqa: E402
from mutation.catalogue import shard_of  # noqa: E402

SEED, CASES, BLOCKS = 20261218, 200, 8


def properties(build: Path, n: int, out: Path) -> None:
    for i in range(1, n + 1):
        r = subprocess.run([str(build / "bin" / "properties_in1"), "--shard", f"{i}/{n}", "--seed", str(SEED),
                            "--cases", str(CASES), "--blocks", str(BLOCKS), "--summary-dir", str(out / f"properties-shard-{i}")],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stdout[-2000:]


def fuzz(n: int, out: Path) -> None:
    names = [ln.split("#", 1)[0].split()[0] for ln in (ROOT / "fuzz" / "targets.txt").read_text().splitlines()
             if ln.split("#", 1)[0].strip()]
    plan = fuzz_shards.plan([(t, 600) for t in names], n)
    for i, mine in enumerate(plan, 1):
        targets = [{"target": p["target"], "slice": p["slice"], "fuzz_seed": fuzz_shards.slice_seed(SEED, p["target"], p["slice"]),
                    "seconds": float(p["seconds"]), "execs": 1000 * p["seconds"], "coverage": 100, "features": 200,
                    "corpus_before": {"files": 10}, "corpus_after": {"files": 12}, "corpus_added": 0,
                    "findings": [], "known_open": []} for p in mine]
        d = out / f"fuzz-shard-{i}"
        d.mkdir(parents=True)
        (d / fuzz_shards.shard_report_name((i, n))).write_text(json.dumps(
            {"started": "2026-12-18T01:00:00+00:00", "finished": "2026-12-18T01:15:00+00:00", "jobs": 1,
             "shard": f"{i}/{n}", "shard_count": n, "night_seed": SEED, "targets": targets, "found_anything": False}))


def mutants(n: int, out: Path) -> None:
    store = ROOT / "reports" / "mutation"
    dirs = [out / f"mutants-shard-{i}" for i in range(1, n + 1)]
    for d in dirs:
        d.mkdir(parents=True)
    parts = [[] for _ in dirs]
    for line in (store / "results.jsonl").read_text().splitlines(True):
        try:
            parts[shard_of(json.loads(line)["id"], n) - 1].append(line)
        except (ValueError, KeyError):
            parts[0].append(line)
    for d, lines in zip(dirs, parts):
        (d / "results.jsonl").write_text("".join(lines))
        shutil.copy(store / "last_run_meta.json", d)


def bundle(build: Path, night: Path, out: Path) -> dict:
    r = subprocess.run([sys.executable, str(ROOT / "reports" / "evidence.py"), "--quick", "--skip", "survey,bench",
                        "--seed", str(SEED), "--build", str(build), "--from", str(night), "--out", str(out)],
                       capture_output=True, text=True, timeout=900)
    assert (out / "evidence.json").exists(), r.stdout[-2000:] + r.stderr[-3000:]
    return json.loads((out / "evidence.json").read_text())


# What says how the night was split, or when and where the bundle was written.
IGNORED = ("stamp", "elapsed_s", "night")


def same(value, bundle: Path) -> str:
    """A part of evidence.json without what depends on the shard count by design: the fuzz
    summary's slices and shard list (its sums stay), the mutation report's cost (the jobs and times
    of each shard's run, mutate.py's docstring) and time; the bundle's own path."""
    v = json.loads(json.dumps(value))
    if isinstance(v, dict) and "targets" in v and "night_seed" in v:
        for k in ("shards", "shard_count", "started", "finished"):
            v.pop(k, None)
        for t in v["targets"]:
            t.pop("slices", None)
    if isinstance(v, dict) and "overall" in v and "catalogue" in v:
        v.pop("cost", None)
        v.pop("generated", None)
    return json.dumps(v, sort_keys=True).replace(str(bundle), "BUNDLE")


def main() -> int:
    build = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build"
    failures = []
    with tempfile.TemporaryDirectory(prefix="sams-night-") as tmp:
        tmp = Path(tmp)
        ev = {}
        for n in (1, 4):
            night = tmp / f"night-{n}"
            properties(build, n, night)
            fuzz(n, night)
            mutants(n, night)
            ev[n] = bundle(build, night, tmp / f"bundle-{n}")
            page = (tmp / f"bundle-{n}" / "index.html").read_text()
            for pid in ("night-summary", "night-properties", "night-fuzz"):
                if f"id='{pid}'" not in page:
                    failures.append(f"{n} shard(s): the page has no #{pid}")
        one, four = ev[1], ev[4]
        rec1, rec4 = one["night"], four["night"]
        print(f"night of 1 shard: properties {json.dumps(rec1['properties'])[:160]}…; fuzz {rec1['fuzz']['shards']}, "
              f"mutation {rec1['mutation']['shards']} shard(s)")
        print(f"night of 4 shards: properties in1 {rec4['properties']['in1']['shards']} shards, seed {rec4['seed']}; "
              f"fuzz {rec4['fuzz']['shards']} shards, seed {rec4['fuzz']['seed']}; mutation {rec4['mutation']['shards']} shards")
        if (rec4["properties"]["in1"]["shards"], rec4["fuzz"]["shards"], rec4["mutation"]["shards"]) != (4, 4, 4):
            failures.append("the 4-shard bundle does not record 4 shards for each source")
        if (rec1["properties"]["in1"]["shards"], rec1["fuzz"]["shards"]) != (1, 1):
            failures.append("the 1-shard bundle does not record 1 shard")
        if rec4["seed"] != SEED or rec4["properties"]["in1"]["block_seeds"] != rec1["properties"]["in1"]["block_seeds"]:
            failures.append("the seeds of the 4-shard night are not the single machine's")
        if not one["properties"] or any(p["verdict"] != "pass" for p in one["properties"].values()):
            failures.append(f"the single night's properties: {one['properties']}")
        differ = [k for k in sorted(set(one) | set(four)) if k not in IGNORED
                  and same(one.get(k), tmp / "bundle-1") != same(four.get(k), tmp / "bundle-4")]
        print(f"evidence.json keys that differ between 1 and 4 shards (but {', '.join(IGNORED)}; the fuzz summary "
              f"but its slices, the mutation report but its cost and time): {differ or 'none'}")
        if differ:
            failures.append(f"the bundles differ in {differ}")
    for f in failures:
        print(f"FAIL: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
