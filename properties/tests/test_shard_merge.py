#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A property group at 4 shards against the same run on one machine (--shard 1/1): the shards'
RapidCheck runs (seed, case count: RapidCheck is deterministic in them) partition the single run's,
the merged summary equals the single run's (printed as a diff, empty), SAMS_SHARD is the same as
--shard, and the merge refuses shards that are not one run.

    test_shard_merge.py build/bin/properties_in1 [--cases 400 --blocks 8]
"""
from __future__ import annotations

import argparse
import collections
import difflib
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import merge_shards  # noqa: E402

RC_CONFIG = re.compile(r"^Using configuration: (.*)$", re.M)


def run(exe: str, shard: str, out: Path, args, via_env=False) -> collections.Counter:
    """Runs one shard; returns the multiset of RapidCheck runs it made (seed, max_success)."""
    cmd = [exe, "--seed", str(args.seed), "--cases", str(args.cases), "--blocks", str(args.blocks),
           "--summary-dir", str(out)]
    env = dict(os.environ)
    env.pop("SAMS_SHARD", None)
    if via_env:
        env["SAMS_SHARD"] = shard
    else:
        cmd[1:1] = ["--shard", shard]
    r = subprocess.run(cmd, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {r.returncode}\n{r.stdout[-3000:]}")
    runs = collections.Counter()
    for cfg in RC_CONFIG.findall(r.stdout):
        kv = dict(tok.split("=", 1) for tok in cfg.split())
        runs[(kv["seed"], kv["max_success"])] += 1
    return runs


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--cases", type=int, default=400)
    ap.add_argument("--blocks", type=int, default=8)
    ap.add_argument("--seed", type=int, default=20261218)
    args = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory(prefix="sams-prop-shards-") as tmp:
        tmp = Path(tmp)
        single_runs = run(args.exe, "1/1", tmp / "single", args)
        shard_runs = [run(args.exe, f"{i}/4", tmp / "shards" / f"artifact-{i}", args, via_env=(i == 3))
                      for i in range(1, 5)]
        single = json.loads(next((tmp / "single").glob("properties-*-shard-1-of-1.json")).read_text())
        print(f"single run: {single['group']}, {single['cases']} cases in {len(single['seeds'])} blocks, "
              f"{sum(single_runs.values())} block runs (one RapidCheck configuration each)")
        if not single_runs or not single["cases"]:
            failures.append("the single run made no RapidCheck run")
        # Partition: every RapidCheck run of the single machine in exactly one shard, none added.
        union = collections.Counter()
        for i, r in enumerate(shard_runs, 1):
            print(f"shard {i}/4: {sum(r.values())} block runs, blocks "
                  f"{[b['block'] for b in json.loads(next((tmp / 'shards' / f'artifact-{i}').glob('*.json')).read_text())['seeds']]}")
            overlap = union & r
            if overlap:
                failures.append(f"shard {i}/4 repeats runs of another shard: {sorted(overlap)[:3]}")
            union += r
        if union != single_runs:
            failures.append(f"the shards' RapidCheck runs are not the single run's: "
                            f"missing {sorted(single_runs - union)[:3]}, extra {sorted(union - single_runs)[:3]}")
        else:
            print(f"partition: the 4 shards' {sum(union.values())} block runs (RapidCheck seed, cases) are the single run's, "
                  f"none twice, none missing")
        merged = merge_shards.merge_dirs([tmp / "shards"])[single["group"]]
        a = json.dumps(merge_shards.comparable(single), indent=1, sort_keys=True).splitlines()
        b = json.dumps(merge_shards.comparable(merged), indent=1, sort_keys=True).splitlines()
        diff = list(difflib.unified_diff(a, b, "single-machine", "merged-4-shards", lineterm=""))
        print(f"diff single-machine merged-4-shards (but for {', '.join(merge_shards.SHARD_ONLY_KEYS)}): "
              f"{len(diff)} lines")
        for line in diff:
            print(line)
        if diff:
            failures.append("the merged summary differs from the single run's")
        if merged["shard_count"] != 4 or merged["cases"] != single["cases"] or not single["cases"]:
            failures.append(f"merged: {merged['shard_count']} shards, {merged['cases']} cases")
        # The merge refuses what is not one run: a missing shard, a shard of another seed.
        (tmp / "shards" / "artifact-2" / f"properties-{single['group']}-shard-2-of-4.json").rename(tmp / "away.json")
        try:
            merge_shards.merge_dirs([tmp / "shards"])
            failures.append("a merge without shard 2/4 was accepted")
        except merge_shards.ShardError as e:
            print(f"refused as expected: {e}")
        other = json.loads((tmp / "away.json").read_text())
        other["base_seed"] += 1
        (tmp / "shards" / "artifact-2" / f"properties-{single['group']}-shard-2-of-4.json").write_text(json.dumps(other))
        try:
            merge_shards.merge_dirs([tmp / "shards"])
            failures.append("a shard of another seed was merged")
        except merge_shards.ShardError as e:
            print(f"refused as expected: {e}")
    for f in failures:
        print(f"FAIL: {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
