# SPDX-License-Identifier: MIT
"""The result store: a directory with results.jsonl (one record per mutant run, appended and
fsynced after each, so an interrupted run resumes) and last_run_meta.json (the tier and cost of
the last run, by mode). The default store is reports/mutation/ itself; a shard of a run keeps its
own (WORKDIR/shard-I-of-N), and a report merges several stores into the results one machine
running every mutant would have. sanity.json, the record of the sanity mutants, stays in
reports/mutation/."""
from __future__ import annotations

import json
import os
import sys
import threading
from pathlib import Path

from .project import HERE


class Store:
    def __init__(self, directory, results=None):
        self.dir = Path(directory)
        self.results_path = Path(results) if results else self.dir / "results.jsonl"
        self.meta_path = self.dir / "last_run_meta.json"
        self._lock = threading.Lock()

    def load_results(self) -> dict:
        """(id, SHA-256 of the unmutated file, mode) -> record; a later line replaces an earlier one."""
        res = {}
        if self.results_path.exists():
            for line in self.results_path.read_text().splitlines():
                line = line.strip()
                if not line:
                    continue
                try:
                    r = json.loads(line)
                except json.JSONDecodeError:
                    continue  # an interrupted write
                if r.get("kind") == "meta":
                    continue
                # results written before the modes existed mutated core/include in place: common mode
                r.setdefault("mode", "common")
                res[(r["id"], r.get("src_sha"), r["mode"])] = r
        return res

    def load_meta(self) -> dict:
        """last_run_meta.json: the tier of the last run, by mode (an older file is common mode's)."""
        if not self.meta_path.exists():
            return {}
        data = json.loads(self.meta_path.read_text())
        if data.get("kind") == "meta":
            return {"common": data}
        return data

    def write_meta(self, all_meta: dict):
        self.dir.mkdir(parents=True, exist_ok=True)
        self.meta_path.write_text(json.dumps(all_meta, indent=2) + "\n")

    def append(self, rec):
        with self._lock:
            self.results_path.parent.mkdir(parents=True, exist_ok=True)
            with self.results_path.open("a") as f:
                f.write(json.dumps(rec, sort_keys=True) + "\n")
                f.flush()
                os.fsync(f.fileno())


def merge_results(stores: list[Store]) -> dict:
    """The results of several stores as one store's: a key in two stores takes the later store's
    record, as a later line of one results.jsonl would. Shards of one run share no key."""
    out: dict = {}
    seen: set = set()
    shared = []
    for s in stores:
        res = s.load_results()
        shared += [k for k in res if k in seen]
        seen.update(res)
        out.update(res)
    if shared and len(stores) > 1:
        print(f"{len(shared)} results are in more than one store (the later store's record is taken): "
              + ", ".join(sorted({k[0] for k in shared})[:10]), file=sys.stderr)
    return out


def merge_meta(metas: list[dict]) -> dict:
    """last_run_meta.json of several stores, by mode; a mode that one store has is taken as it is.
    Of several (the shards of one run): the tier, targets and symbol check of the first (every shard
    discovers the same tier from the same commit; one that differs is reported), the excluded tests
    of all, the jobs added up, the longest preparation, and last_run with its mutants and jobs added
    up, the longest time (shards run side by side) and the number of shards."""
    by_mode: dict[str, list[dict]] = {}
    for meta in metas:
        for mode, m in meta.items():
            by_mode.setdefault(mode, []).append(m)
    out = {}
    for mode, ms in by_mode.items():
        if len(ms) == 1:
            out[mode] = ms[0]
            continue
        merged = dict(ms[0])
        for m in ms[1:]:
            if m.get("tests") != merged.get("tests"):
                print(f"{mode} mode: the stores ran different tiers; the report shows the first store's",
                      file=sys.stderr)
        merged["excluded_tests"] = {k: v for m in ms for k, v in (m.get("excluded_tests") or {}).items()}
        merged["jobs"] = sum(m.get("jobs") or 0 for m in ms)
        merged["prepare_s"] = max(m.get("prepare_s") or 0 for m in ms)
        merged["shards"] = len(ms)
        runs = [m["last_run"] for m in ms if m.get("last_run")]
        if runs:
            merged["last_run"] = {"mutants": sum(r["mutants"] for r in runs), "jobs": sum(r["jobs"] for r in runs),
                                  "seconds": max(r["seconds"] for r in runs),
                                  "prepare_s": max(r["prepare_s"] for r in runs),
                                  "all_tests": any(r.get("all_tests") for r in runs), "shards": len(runs)}
        out[mode] = merged
    return out


def load_sanity() -> list:
    path = HERE / "sanity.json"
    if not path.exists():
        return []
    data = json.loads(path.read_text())
    for s in data:
        s.setdefault("mode", "common")  # written before the modes existed: in-place mutation
    return data
