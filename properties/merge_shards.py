#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Merges the shard summaries of a nightly property run into the summary one machine would write.

    properties/merge_shards.py DIR... [--out DIR]

Reads every properties-<group>-shard-I-of-N.json under the DIRs (recursively: one folder per
downloaded artifact is fine), checks per group that the shards belong to one run (same seed, case
count, block count, filter and N) and that each of 1..N is there exactly once, and writes
properties-<group>.json per group into --out (default: the first DIR): the blocks' seeds and cases
in block order, each property's cases and failing blocks summed, the plain tests of block 0. It
equals the --shard 1/1 summary of the same run but for "shard", "shard_count" and "seconds" (the
sum of the shards' times). Exit 0: merged, nothing failed; 1: merged, something failed (the
failing blocks, each with its replay command, are printed); 2: the shards do not make one run.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

SHARD_FILE = re.compile(r"^properties-(?P<group>[a-z0-9_]+)-shard-(?P<i>\d+)-of-(?P<n>\d+)\.json$")
RUN_KEYS = ("format", "group", "base_seed", "total_cases", "blocks", "filter", "shard_count")
# What differs between a merged summary and the single machine's (the test compares the rest).
SHARD_ONLY_KEYS = ("shard", "shard_count", "seconds")


class ShardError(Exception):
    pass


def shard_files(dirs: list[Path]) -> list[Path]:
    return sorted(p for d in dirs for p in Path(d).rglob("properties-*-shard-*-of-*.json") if SHARD_FILE.match(p.name))


def merge_group(summaries: list[dict]) -> dict:
    """One group's shard summaries -> the one-machine summary. Raises ShardError when they are not
    the shards of one run."""
    first = summaries[0]
    for s in summaries[1:]:
        for k in RUN_KEYS:
            if s.get(k) != first.get(k):
                raise ShardError(f"{first['group']}: shard {s['shard']} has {k} {s.get(k)!r}, "
                                 f"shard {first['shard']} {first.get(k)!r}: not one run")
    n = first["shard_count"]
    seen = sorted(int(s["shard"].split("/")[0]) for s in summaries)
    if seen != list(range(1, n + 1)):
        missing = sorted(set(range(1, n + 1)) - set(seen))
        twice = sorted({i for i in seen if seen.count(i) > 1})
        raise ShardError(f"{first['group']}: shards of {n}: " + "; ".join(
            filter(None, [f"missing {', '.join(f'{i}/{n}' for i in missing)}" if missing else "",
                          f"twice {', '.join(f'{i}/{n}' for i in twice)}" if twice else ""])))
    seeds = sorted((b for s in summaries for b in s["seeds"]), key=lambda b: b["block"])
    if [b["block"] for b in seeds] != list(range(first["blocks"])):
        raise ShardError(f"{first['group']}: the shards' blocks are not 0..{first['blocks'] - 1} once each")
    props: dict[str, dict] = {}
    for s in summaries:
        for name, p in s["properties"].items():
            m = props.setdefault(name, {"cases": 0, "failures": 0, "failed": []})
            m["cases"] += p["cases"]
            m["failures"] += p["failures"]
            m["failed"].extend(p["failed"])
    for m in props.values():
        m["failed"].sort(key=lambda f: f["block"])
    tests = {}
    for s in summaries:
        tests.update(s["tests"])
    merged = {k: first[k] for k in RUN_KEYS}
    merged.update({
        "shard": ",".join(f"{i}/{n}" for i in range(1, n + 1)),
        "cases": sum(s["cases"] for s in summaries),
        "failures": sum(s["failures"] for s in summaries),
        "seeds": seeds,
        "errors": sorted((e for s in summaries for e in s["errors"]), key=lambda e: e["block"]),
        "properties": dict(sorted(props.items())),
        "tests": dict(sorted(tests.items())),
        "seconds": round(sum(s["seconds"] for s in summaries), 3),
    })
    return merged


def merge_dirs(dirs: list[Path]) -> dict[str, dict]:
    """group -> merged summary, of every shard file under the dirs."""
    groups: dict[str, list[dict]] = {}
    files = shard_files(dirs)
    if not files:
        raise ShardError(f"no properties-<group>-shard-I-of-N.json under {', '.join(map(str, dirs))}")
    for f in files:
        s = json.loads(f.read_text())
        groups.setdefault(s["group"], []).append(s)
    return {g: merge_group(ss) for g, ss in sorted(groups.items())}


def comparable(summary: dict) -> dict:
    """A summary without what only says how it was sharded (for comparing with the 1/1 run)."""
    return {k: v for k, v in summary.items() if k not in SHARD_ONLY_KEYS}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+", type=Path)
    ap.add_argument("--out", type=Path, help="folder for properties-<group>.json (default: the first DIR)")
    a = ap.parse_args(argv)
    try:
        merged = merge_dirs(a.dirs)
    except ShardError as e:
        print(f"merge_shards: {e}", file=sys.stderr)
        return 2
    out = a.out or a.dirs[0]
    out.mkdir(parents=True, exist_ok=True)
    failed = False
    for group, m in merged.items():
        (out / f"properties-{group}.json").write_text(json.dumps(m, indent=1) + "\n")
        print(f"{group}: {m['shard_count']} shard(s), {m['blocks']} blocks, seed {m['base_seed']}: "
              f"{m['cases']} cases, {m['failures']} failure(s)")
        for name, p in m["properties"].items():
            for f in p["failed"]:
                failed = True
                print(f"  FAILED {name} in block {f['block']} (seed {f['seed']}): {f['replay']}")
        failed = failed or m["failures"] > 0
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
