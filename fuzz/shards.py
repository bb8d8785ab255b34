# SPDX-License-Identifier: MIT
"""Sharding of fuzz/nightly: which targets, for how long, on which shard; and the merge of the
shards' summaries into one reports/fuzz/latest.json.

The plan: the selected targets' budgets (each M / T minutes, or --minutes-per-target) are laid end
to end in fuzz/targets.txt order on one timeline, which is cut into N equal segments; shard I
fuzzes the pieces of segment I. Every shard gets the same time (the total / N), every target gets
exactly its single-machine budget (a target on a cut is fuzzed on two shards, one slice each),
and the plan depends only on the targets, budgets and N. A cut closer than MIN_SLICE seconds to
a target boundary moves onto it (no slice shorter than libFuzzer's useful minimum). Each slice's
libFuzzer -seed derives from the night's seed, the target and the slice index (slice_seed), so
one shard's fuzzing replays alone with the same command.

The shard convention (I/N, 1-based, SAMS_SHARD=I/N, the flag wins) is mutate.py's.
"""
from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "reports" / "mutation"))
from mutation.catalogue import parse_shard  # noqa: E402,F401 - the one I/N parser of the project

MIN_SLICE = 10  # seconds; fuzz/nightly's shortest fuzzing time


def resolve_shard(flag: str | None, environ=os.environ) -> tuple[int, int] | None:
    """--shard I/N, else SAMS_SHARD, else None (no sharding). Raises ValueError on a bad I/N."""
    text = flag or environ.get("SAMS_SHARD")
    return parse_shard(text) if text else None


def plan(budgets: list[tuple[str, int]], n: int) -> list[list[dict]]:
    """budgets: (target, seconds) in order -> per shard (index 0 = shard 1) the slices
    {"target", "slice", "seconds"}; slice k is the target's k-th piece on the timeline."""
    total = sum(s for _, s in budgets)
    bounds, t = [], 0
    for _, s in budgets:
        t += s
        bounds.append(t)
    cuts = []
    for i in range(1, n):
        c = round(total * i / n)
        near = min([0, *bounds], key=lambda b: abs(b - c))
        cuts.append(near if abs(near - c) < MIN_SLICE else c)
    edges = [0, *cuts, total]
    shards: list[list[dict]] = [[] for _ in range(n)]
    start = 0
    slices_so_far: dict[str, int] = {}
    for name, s in budgets:
        end = start + s
        for i in range(n):
            lo, hi = max(start, edges[i]), min(end, edges[i + 1])
            if hi > lo:
                k = slices_so_far.get(name, 0)
                slices_so_far[name] = k + 1
                shards[i].append({"target": name, "slice": k, "seconds": hi - lo})
        start = end
    return shards


def slice_seed(night_seed: int, target: str, k: int) -> int:
    """libFuzzer's -seed of one slice (1..2^31-1; 0 would make libFuzzer pick one)."""
    h = hashlib.sha256(f"{night_seed}:{target}:{k}".encode()).digest()
    return int.from_bytes(h[:4], "big") % (2**31 - 1) + 1


def shard_report_name(shard: tuple[int, int]) -> str:
    return f"fuzz-shard-{shard[0]}-of-{shard[1]}.json"


class ShardError(Exception):
    pass


def merge(summaries: list[dict]) -> dict:
    """The shards' summaries of one night -> one summary in latest.json's form: one entry per
    target, its slices' execs, seconds, crashes and corpus additions summed, coverage and features
    the largest slice's (the shards' corpora are merged by the next run, not here), findings of
    one signature counted once (new on two shards is one new finding)."""
    if not summaries:
        raise ShardError("no fuzz-shard-I-of-N.json")
    n = summaries[0].get("shard_count")
    seeds = {s.get("night_seed") for s in summaries}
    if any(s.get("shard_count") != n for s in summaries) or len(seeds) != 1:
        raise ShardError("the summaries are not the shards of one night (shard count or seed differ)")
    got = sorted(int(s["shard"].split("/")[0]) for s in summaries)
    if got != list(range(1, n + 1)):
        raise ShardError(f"shards of {n}: have {', '.join(f'{i}/{n}' for i in got)}")
    by_target: dict[str, dict] = {}
    order: list[str] = []
    for s in sorted(summaries, key=lambda s: int(s["shard"].split("/")[0])):
        for r in s["targets"]:
            name = r["target"]
            if name not in by_target:
                order.append(name)
                by_target[name] = {"target": name, "tier": r.get("tier"), "slices": [], "execs": 0, "seconds": 0.0,
                                   "coverage": 0, "features": 0, "corpus_added": 0, "crashes": 0, "timeouts": 0,
                                   "ooms": 0, "findings": [], "known_open": set(), "open_now_passing": set(),
                                   "corpus_before": r.get("corpus_before"), "libfuzzer_exit": 0}
            m = by_target[name]
            m["slices"].append({"shard": s["shard"], "slice": r.get("slice", 0), "seed": r.get("fuzz_seed"),
                                "seconds": r.get("seconds", 0)})
            for k in ("execs", "corpus_added", "crashes", "timeouts", "ooms"):
                m[k] += r.get(k, 0)
            m["seconds"] = round(m["seconds"] + r.get("seconds", 0), 1)
            m["coverage"] = max(m["coverage"], r.get("coverage", 0))
            m["features"] = max(m["features"], r.get("features", 0))
            m["corpus_after"] = r.get("corpus_after")
            m["libfuzzer_exit"] = max(m["libfuzzer_exit"], r.get("libfuzzer_exit") or 0)
            m["known_open"] |= set(r.get("known_open", []))
            m["open_now_passing"] |= set(r.get("open_now_passing", []))
            m["findings"].extend(r.get("findings", []))
    targets = []
    for name in order:
        m = by_target[name]
        seen, findings = set(), []
        for f in m["findings"]:
            sig = f.get("signature")
            if f.get("status") == "new" and sig in seen:
                f = dict(f, status="known")  # the other shard filed it first
            if sig:
                seen.add(sig)
            findings.append(f)
        m["findings"] = findings
        m["findings_new"] = sum(1 for f in findings if f.get("status") == "new")
        m["findings_known"] = sum(1 for f in findings if f.get("status") == "known")
        m["exec_per_s"] = round(m["execs"] / max(m["seconds"], 1))
        m["known_open"] = sorted(m["known_open"])
        m["open_now_passing"] = sorted(m["open_now_passing"])
        targets.append(m)
    anything = any(s.get("found_anything") for s in summaries)
    return {"started": min(s.get("started", "") for s in summaries),
            "finished": max(s.get("finished", "") for s in summaries),
            "root": summaries[0].get("root"), "jobs": summaries[0].get("jobs"),
            "night_seed": seeds.pop(), "shard_count": n, "shards": [s["shard"] for s in summaries],
            "seconds_per_target": {t["target"]: t["seconds"] for t in targets},
            "targets": targets, "found_anything": anything, "exit_code": 1 if anything else 0}


def merge_dirs(dirs: list[Path]) -> dict:
    import json
    files = sorted(p for d in dirs for p in Path(d).rglob("fuzz-shard-*-of-*.json"))
    return merge([json.loads(f.read_text()) for f in files])
