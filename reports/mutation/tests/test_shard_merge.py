#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Sharding and merging of mutate.py, without a build: the N shards of a selection partition it,
the flag wins over SAMS_SHARD, and the committed results split into shard stores and merged give
the report of the committed store."""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import shutil
import sys
import tempfile
import unittest
from pathlib import Path
from unittest import mock

HERE = Path(__file__).resolve().parent.parent  # reports/mutation/
sys.path.insert(0, str(HERE))

from mutation.catalogue import catalogue, in_shard, parse_shard, select, shard_of  # noqa: E402
from mutation.cli import main  # noqa: E402
from mutation.render import render_md  # noqa: E402
from mutation.report import build_report  # noqa: E402
from mutation.store import Store, merge_meta  # noqa: E402


def selection(**kw):
    args = argparse.Namespace(file=None, operator=None, ids=None, limit=None, sample=None, stratify="file",
                              seed=7, exclude_file=None, shard=None)
    for k, v in kw.items():
        setattr(args, k, v)
    return args


class Partition(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.muts = catalogue()

    def test_the_shards_partition_the_selection(self):
        for kw in ({}, {"sample": 40, "seed": 1}, {"file": ["core/src/*.cpp"]}, {"operator": ["delete"], "limit": 9}):
            whole = [m.id for m in select(self.muts, selection(**kw))]
            for n in (1, 2, 4, 7):
                parts = [[m.id for m in select(self.muts, selection(shard=(i, n), **kw))] for i in range(1, n + 1)]
                ids = [x for p in parts for x in p]
                self.assertEqual(len(ids), len(set(ids)), f"{kw} {n}: an id in two shards")
                self.assertEqual(sorted(ids), sorted(whole), f"{kw} {n}: the shards are not the selection")
                for p in parts:  # each in the selection's order
                    self.assertEqual(p, [x for x in whole if x in set(p)])

    def test_a_mutant_keeps_its_shard_whatever_else_is_selected(self):
        full = {m.id: i for i in range(1, 5) for m in in_shard(self.muts, (i, 4))}
        for i in range(1, 5):
            for m in select(self.muts, selection(sample=40, seed=3, shard=(i, 4))):
                self.assertEqual(full[m.id], i)

    def test_the_hash_is_stable_across_processes_and_machines(self):
        # SHA-256 of the id; Python's hash() of a str changes with PYTHONHASHSEED
        self.assertEqual([shard_of(x, 4) for x in ("a", "b", "core/src/status.cpp:1:1:x")], [3, 3, 2])
        self.assertEqual(shard_of("core/include/sams/limits.hpp:10:5:constant.up", 7), 2)

    def test_the_shards_of_the_catalogue_are_of_similar_size(self):
        sizes = [len(in_shard(self.muts, (i, 4))) for i in range(1, 5)]
        self.assertGreater(min(sizes), 0.8 * len(self.muts) / 4, sizes)

    def test_shard_syntax(self):
        self.assertEqual(parse_shard("2/4"), (2, 4))
        self.assertEqual(parse_shard("1/1"), (1, 1))
        for bad in ("0/4", "5/4", "4", "a/b", "1/0", "1/2/3"):
            with self.assertRaises(ValueError, msg=bad):
                parse_shard(bad)

    def listed(self, argv, env):
        out = io.StringIO()
        with mock.patch.dict(os.environ, env), contextlib.redirect_stdout(out), \
                contextlib.redirect_stderr(io.StringIO()):
            self.assertEqual(main(argv), 0)
        return out.getvalue().split()

    def test_the_flag_wins_over_the_environment(self):
        want1 = [m.id for m in select(self.muts, selection(sample=40, seed=1, shard=(1, 4)))]
        want2 = [m.id for m in select(self.muts, selection(sample=40, seed=1, shard=(2, 4)))]
        argv = ["list", "--id-only", "--sample", "40", "--seed", "1"]
        self.assertEqual(self.listed(argv, {"SAMS_SHARD": "2/4"}), want2)
        self.assertEqual(self.listed(argv + ["--shard", "1/4"], {"SAMS_SHARD": "2/4"}), want1)
        self.assertNotEqual(want1, want2)


class Merge(unittest.TestCase):
    def test_the_shards_of_the_committed_store_merge_into_its_report(self):
        whole = build_report([Store(HERE)])
        with tempfile.TemporaryDirectory() as tmp:
            n = 4
            dirs = [Path(tmp) / f"shard-{i}-of-{n}" for i in range(1, n + 1)]
            for d in dirs:
                d.mkdir()
            files = [(d / "results.jsonl").open("w") for d in dirs]
            for line in (HERE / "results.jsonl").read_text().splitlines(True):
                try:
                    k = shard_of(json.loads(line)["id"], n) - 1
                except (ValueError, KeyError):
                    k = 0  # a meta line or an interrupted write: the loader skips it in either store
                files[k].write(line)
            for f in files:
                f.close()
            shutil.copy(HERE / "last_run_meta.json", dirs[0])
            self.assertTrue(all((d / "results.jsonl").stat().st_size for d in dirs))
            merged = build_report([Store(d) for d in dirs])
        for r in (whole, merged):
            r.pop("generated")
        self.assertEqual(merged["overall"], whole["overall"])
        self.assertEqual(merged, whole)

    def test_a_shard_store_without_meta_renders(self):
        # a shard that was interrupted before its first job was ready has results but no meta
        with tempfile.TemporaryDirectory() as tmp:
            lines = (HERE / "results.jsonl").read_text().splitlines(True)[-5:]
            (Path(tmp) / "results.jsonl").write_text("".join(lines))
            md = render_md(build_report([Store(tmp)]))
        self.assertIn("## Cost", md)
        self.assertNotIn("Last run:", md)

    def test_one_store_meta_is_kept_and_shards_add_up(self):
        a = {"overlay": {"tests": ["t"], "jobs": 1, "prepare_s": 5.0, "excluded_tests": {"x": "fail"},
                         "last_run": {"mutants": 10, "jobs": 1, "seconds": 50.0, "prepare_s": 5.0, "all_tests": False}}}
        b = {"overlay": {"tests": ["t"], "jobs": 2, "prepare_s": 7.0, "excluded_tests": {"y": "timeout"},
                         "last_run": {"mutants": 4, "jobs": 2, "seconds": 30.0, "prepare_s": 7.0, "all_tests": False}},
             "common": {"tests": ["c"]}}
        self.assertEqual(merge_meta([a]), a)
        m = merge_meta([a, b])
        self.assertEqual(m["common"], b["common"])
        o = m["overlay"]
        self.assertEqual((o["jobs"], o["prepare_s"], o["shards"], o["excluded_tests"]),
                         (3, 7.0, 2, {"x": "fail", "y": "timeout"}))
        self.assertEqual(o["last_run"], {"mutants": 14, "jobs": 3, "seconds": 50.0, "prepare_s": 7.0,
                                         "all_tests": False, "shards": 2})


if __name__ == "__main__":
    unittest.main()
