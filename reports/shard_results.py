# SPDX-License-Identifier: MIT
"""The results of a sharded night for the evidence bundle (`sams evidence --from DIR`).

DIR holds what the night's shards produced, merged or not (one folder per downloaded artifact is
fine; everything is searched recursively):
  properties  properties-<group>.json (properties/merge_shards.py), else the shard files
              properties-<group>-shard-I-of-N.json, merged here the same way
  fuzzing     a merged fuzz summary (fuzz/nightly --merge: a JSON with "shard_count" and
              "targets"), else the shard files fuzz-shard-I-of-N.json, merged here
  mutation    report.json (mutate.py report --merge DIR... --out), else the shard stores
              (folders with results.jsonl), reported here with mutate.py report --merge
load() returns the evidence's property results (in step_properties' form), the fuzz summary and
the mutation report, and the record of the night: per source the shard count and the seeds.
"""
from __future__ import annotations

import html
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "properties"))
sys.path.insert(0, str(ROOT / "fuzz"))
import merge_shards  # noqa: E402 - properties/merge_shards.py
import shards as fuzz_shards  # noqa: E402 - fuzz/shards.py


def _properties(d: Path) -> dict[str, dict]:
    merged = {}
    for f in sorted(d.rglob("properties-*.json")):
        if "-shard-" not in f.name:
            s = json.loads(f.read_text())
            if s.get("format") == "sams-property-shard/1":
                merged[s["group"]] = s
    if merged:
        return merged
    try:
        return merge_shards.merge_dirs([d])
    except merge_shards.ShardError:
        return {}


def property_results(groups: dict[str, dict]) -> dict[str, dict]:
    """The merged groups as evidence.py's step_properties writes them: 'Suite_name' -> verdict,
    cases, seed (the night's), the first failing block's message and its replay command."""
    out = {}
    for g in groups.values():
        for name, p in g["properties"].items():
            suite, test = name.split(".", 1)
            first = p["failed"][0] if p["failed"] else {}
            out[f"{suite}_{test}"] = {
                "suite": suite, "cases": p["cases"], "seed": g["base_seed"], "classes": [],
                "verdict": "fail" if p["failures"] else ("pass" if p["cases"] else "not-run"),
                "reproduce": first.get("replay"), "message": first.get("message", ""),
                "failed_blocks": len(p["failed"])}
        for name, t in g["tests"].items():
            suite, test = name.split(".", 1)
            out[f"{suite}_{test}"] = {"suite": suite, "cases": 1, "seed": g["base_seed"], "classes": [],
                                      "verdict": t["verdict"], "reproduce": None, "message": t.get("message", "")}
        for e in g["errors"]:  # a block that died: every property of the group lacks its cases
            for name in g["properties"]:
                key = name.replace(".", "_", 1)
                out[key]["verdict"] = "fail"
                out[key]["message"] = out[key]["message"] or f"block {e['block']}: {e['error']}"
    return out


def _fuzz(d: Path) -> dict | None:
    for f in sorted(d.rglob("*.json")):
        if f.name.startswith("fuzz-shard-"):
            continue
        try:
            s = json.loads(f.read_text())
        except (ValueError, UnicodeDecodeError):
            continue
        if isinstance(s, dict) and "shard_count" in s and isinstance(s.get("targets"), list) and "night_seed" in s:
            return s
    try:
        return fuzz_shards.merge_dirs([d])
    except fuzz_shards.ShardError:
        return None


def _mutation(d: Path) -> dict | None:
    for f in sorted(d.rglob("report.json")):
        r = json.loads(f.read_text())
        if "overall" in r and "catalogue" in r:
            return r
    stores = sorted({f.parent for f in d.rglob("results.jsonl")})
    if not stores:
        return None
    with tempfile.TemporaryDirectory(prefix="sams-mutation-merge-") as tmp:
        r = subprocess.run([sys.executable, str(ROOT / "reports" / "mutation" / "mutate.py"), "report", "--merge",
                            *map(str, stores), "--out", tmp], capture_output=True, text=True)
        report = Path(tmp) / "report.json"
        return json.loads(report.read_text()) if r.returncode in (0, 1) and report.exists() else None


def load(d: Path) -> dict:
    """{"properties", "fuzz", "mutation", "night"}: night records, per source, the shard count and seeds."""
    groups = _properties(d)
    fuzz = _fuzz(d)
    mutation = _mutation(d)
    if mutation:
        mutation.pop("mutants", None)  # as evidence.py does: the per-mutant list stays in report.json
    last = ((mutation or {}).get("cost") or {}).get("last_run") or {}  # mutate.py's merged meta counts the shards
    night = {
        "from": str(d),
        "properties": {g: {"shards": s["shard_count"], "seed": s["base_seed"], "cases_per_property": s["total_cases"],
                           "blocks": s["blocks"], "cases": s["cases"], "failures": s["failures"],
                           "block_seeds": [b["seed"] for b in s["seeds"]]} for g, s in groups.items()},
        "fuzz": {"shards": fuzz.get("shard_count"), "seed": fuzz.get("night_seed"),
                 "slices": {t["target"]: [{"shard": x["shard"], "seed": x["seed"], "seconds": x["seconds"]}
                                          for x in t.get("slices", [])] for t in fuzz["targets"]}} if fuzz else None,
        "mutation": {"shards": last.get("shards", 1), "mutants": last.get("mutants")} if mutation else None,
    }
    seeds = {s["base_seed"] for s in groups.values()}
    night["seed"] = seeds.pop() if len(seeds) == 1 else None
    return {"properties": property_results(groups), "fuzz": fuzz, "mutation": mutation, "night": night}


def night_html(night: dict | None) -> str:
    """The page's section on the sharded night (empty for a single-machine bundle)."""
    if not night:
        return ""
    p = ["<h2 id='night'>The night's shards</h2>",
         f"<p id='night-summary'>Merged from the shard results in <code>{html.escape(night['from'])}</code>: "
         f"properties seed {html.escape(str(night.get('seed')))}"
         + (f", fuzzing seed {night['fuzz']['seed']} on {night['fuzz']['shards']} shard(s)" if night.get("fuzz") else "")
         + (f", mutants on {night['mutation']['shards']} shard(s)" if night.get("mutation") else "") + ".</p>",
         "<table id='night-properties'><tr><th>group</th><th>shards</th><th>seed</th><th>blocks</th>"
         "<th>cases per property</th><th>cases</th><th>failures</th><th>block seeds</th></tr>"]
    for g, s in night["properties"].items():
        seeds = ", ".join(map(str, s["block_seeds"][:4])) + (f", … ({len(s['block_seeds'])})" if len(s["block_seeds"]) > 4 else "")
        p.append(f"<tr><td>{html.escape(g)}</td><td>{s['shards']}</td><td>{s['seed']}</td><td>{s['blocks']}</td>"
                 f"<td>{s['cases_per_property']}</td><td>{s['cases']}</td><td>{s['failures']}</td><td>{seeds}</td></tr>")
    p.append("</table>")
    if night.get("fuzz"):
        p.append("<table id='night-fuzz'><tr><th>target</th><th>slices (shard, -seed, seconds)</th></tr>" + "".join(
            f"<tr><td>{html.escape(t)}</td><td>" + "; ".join(f"{x['shard']}, {x['seed']}, {x['seconds']}" for x in xs) +
            "</td></tr>" for t, xs in night["fuzz"]["slices"].items()) + "</table>")
    return "\n".join(p)
