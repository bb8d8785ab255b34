#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The shard plan of fuzz/nightly and the merge of its shard summaries, without fuzzing: every
target gets its single-machine budget over the shards, every shard the same time, the seeds are
fixed by the night and the slice, and N shard summaries merge into one latest.json (a finding
filed on two shards counted once; a missing shard refused)."""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

FUZZ = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(FUZZ))
import shards  # noqa: E402


def targets_txt() -> list[str]:
    names = []
    for line in (FUZZ / "targets.txt").read_text().splitlines():
        line = line.split("#", 1)[0].split()
        if line:
            names.append(line[0])
    return names


class Plan(unittest.TestCase):
    def check(self, budgets, n):
        plan = shards.plan(budgets, n)
        self.assertEqual(len(plan), n)
        total = sum(s for _, s in budgets)
        for name, s in budgets:  # each target: its budget, in slices 0, 1, ... over the shards
            pieces = [p for shard in plan for p in shard if p["target"] == name]
            self.assertEqual(sum(p["seconds"] for p in pieces), s, f"{name} at {n} shards")
            self.assertEqual([p["slice"] for p in pieces], list(range(len(pieces))))
        for shard in plan:  # each shard: total / n, give or take a moved cut
            self.assertLessEqual(abs(sum(p["seconds"] for p in shard) - total / n), 2 * shards.MIN_SLICE + 1)
            if total / n >= 3 * shards.MIN_SLICE:
                self.assertTrue(all(p["seconds"] >= shards.MIN_SLICE for p in shard), shard)
        return plan

    def test_the_real_targets_over_1_to_8_shards(self):
        names = targets_txt()
        self.assertGreaterEqual(len(names), 6)
        for minutes in (32, 60, 480):
            budget = int(minutes * 60 / len(names))
            for n in range(1, 9):
                self.check([(t, budget) for t in names], n)

    def test_uneven_budgets_and_target_counts(self):
        for t in range(1, 8):
            budgets = [(f"t{i}", 60 * (i + 1) + 7 * i) for i in range(t)]
            for n in range(1, 10):
                self.check(budgets, n)

    def test_one_shard_is_the_single_machine_run(self):
        budgets = [(t, 600) for t in targets_txt()]
        self.assertEqual(shards.plan(budgets, 1), [[{"target": t, "slice": 0, "seconds": 600} for t, _ in budgets]])

    def test_four_shards_of_six_targets_for_an_hour(self):
        plan = shards.plan([(t, 600) for t in targets_txt()], 4)
        print("\n60 minutes, 6 targets, 4 shards:")
        for i, shard in enumerate(plan, 1):
            print(f"  shard {i}/4: " + ", ".join(f"{p['target']}#{p['slice']} {p['seconds']} s" for p in shard))
        self.assertEqual([sum(p["seconds"] for p in s) for s in plan], [900, 900, 900, 900])

    def test_seeds_depend_on_night_target_and_slice_only(self):
        a = shards.slice_seed(20261218, "hull", 0)
        self.assertEqual(a, shards.slice_seed(20261218, "hull", 0))
        self.assertNotEqual(a, shards.slice_seed(20261218, "hull", 1))
        self.assertNotEqual(a, shards.slice_seed(20261219, "hull", 0))
        self.assertTrue(1 <= a < 2**31)

    def test_the_flag_wins_over_sams_shard(self):
        self.assertEqual(shards.resolve_shard("2/4", {"SAMS_SHARD": "3/4"}), (2, 4))
        self.assertEqual(shards.resolve_shard(None, {"SAMS_SHARD": "3/4"}), (3, 4))
        self.assertIsNone(shards.resolve_shard(None, {}))
        with self.assertRaises(ValueError):
            shards.resolve_shard("5/4", {})


def fake_summary(plan, i, n, seed=20261218):
    """What fuzz/nightly writes for shard i of n: 100 execs a second, one finding of hull's first
    slice, found 'new' by each shard that fuzzes hull."""
    targets = []
    for p in plan[i - 1]:
        r = {"target": p["target"], "tier": "fast", "slice": p["slice"], "fuzz_seed": shards.slice_seed(seed, p["target"], p["slice"]),
             "execs": 100 * p["seconds"], "seconds": float(p["seconds"]), "coverage": 10 + p["slice"], "features": 20,
             "corpus_added": 1, "crashes": 0, "timeouts": 0, "ooms": 0, "findings": [], "known_open": [], "open_now_passing": [],
             "libfuzzer_exit": 0}
        if p["target"] == "hull":
            r["findings"] = [{"artifact": f"a{i}", "signature": "FINDING SZ-2: x", "status": "new"}]
            r["crashes"] = 1
        targets.append(r)
    return {"started": f"2026-12-18T0{i}:00:00", "finished": f"2026-12-18T0{i}:15:00", "jobs": 1, "shard": f"{i}/{n}",
            "shard_count": n, "night_seed": seed, "targets": targets, "found_anything": any(t["findings"] for t in targets)}


class Merge(unittest.TestCase):
    def test_four_shards_merge_into_the_budgets_of_one_machine(self):
        names = targets_txt()
        plan = shards.plan([(t, 600) for t in names], 4)
        merged = shards.merge([fake_summary(plan, i, 4) for i in range(1, 5)])
        single = shards.merge([fake_summary(shards.plan([(t, 600) for t in names], 1), 1, 1)])
        self.assertEqual([t["target"] for t in merged["targets"]], names)
        for m, s in zip(merged["targets"], single["targets"]):
            for k in ("execs", "seconds", "findings_new"):
                self.assertEqual(m[k], s[k], f"{m['target']} {k}")
        hull = next(t for t in merged["targets"] if t["target"] == "hull")
        self.assertEqual((hull["findings_new"], hull["findings_known"]), (1, len(hull["slices"]) - 1))
        self.assertEqual(merged["shard_count"], 4)
        self.assertTrue(merged["found_anything"])

    def test_a_missing_shard_or_another_night_is_refused(self):
        plan = shards.plan([(t, 600) for t in targets_txt()], 4)
        with self.assertRaises(shards.ShardError):
            shards.merge([fake_summary(plan, i, 4) for i in (1, 2, 4)])
        with self.assertRaises(shards.ShardError):
            shards.merge([fake_summary(plan, i, 4, seed=1 if i == 3 else 2) for i in range(1, 5)])

    def test_nightly_merge_command_writes_latest_json(self):
        plan = shards.plan([(t, 600) for t in targets_txt()], 4)
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            for i in range(1, 5):
                d = tmp / f"fuzz-shard-{i}"
                d.mkdir()
                (d / shards.shard_report_name((i, 4))).write_text(json.dumps(fake_summary(plan, i, 4)))
            out = tmp / "latest.json"
            r = subprocess.run([sys.executable, str(FUZZ / "nightly"), "--merge", str(tmp), "--report", str(out)],
                               text=True, capture_output=True)
            self.assertEqual(r.returncode, 1, r.stderr)  # hull's finding: exit 1, as one machine's run
            self.assertEqual(json.loads(out.read_text())["shards"], ["1/4", "2/4", "3/4", "4/4"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
