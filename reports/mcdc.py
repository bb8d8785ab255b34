#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""MC/DC summary of core/ (COV-1) from `llvm-cov-19 export` of the coverage build (scripts/mcdc.sh).

Per file: decisions, conditions, conditions shown (an independence pair executed), justified
(listed in core/MCDC-JUSTIFICATIONS.md with the argument why no input shows them), unexplained
(neither), MC/DC %, lines and branches. Every condition not shown is listed with its decision's
source text, so a new one is visible at once. A justification names the file, the decision's source
text (whitespace-normalised, so that moving code does not break it) and the condition's number
(C1 = the leftmost); a justification that matches no unshown condition is reported as stale.

  python3 reports/mcdc.py --export build-mcdc/llvm-cov-export.json --out build-mcdc/mcdc.json
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
JUSTIFICATIONS = ROOT / "core" / "MCDC-JUSTIFICATIONS.md"


def norm(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


def region_text(lines: list[str], l0: int, c0: int, l1: int, c1: int) -> str:
    """Source text of a region (1-based lines and columns, end column exclusive)."""
    if l0 == l1:
        return lines[l0 - 1][c0 - 1:c1 - 1]
    parts = [lines[l0 - 1][c0 - 1:]] + lines[l0:l1 - 1] + [lines[l1 - 1][:c1 - 1]]
    return " ".join(parts)


def justifications(path: Path = JUSTIFICATIONS) -> list[dict]:
    """The table rows of the justification file: | file | decision | condition | argument |."""
    rows = []
    if not path.exists():
        return rows
    for n, line in enumerate(path.read_text().splitlines(), 1):
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        if len(cells) != 4 or cells[0] in {"file", ""} or set(cells[0]) <= {"-", " "}:
            continue
        decision = cells[1].strip("`").replace("\\|", "|")
        rows.append({"file": cells[0].strip("`"), "decision": norm(decision), "condition": cells[2].strip(),
                     "argument": cells[3], "line": n})
    return rows


def parse_record(rec: list) -> tuple[tuple[int, int, int, int], list[bool]]:
    """An llvm-cov export MC/DC record: the decision's region first, its conditions' independence
    (true: shown) as the one list in it."""
    region = tuple(int(x) for x in rec[:4])
    conds = next((x for x in rec if isinstance(x, list)), [])
    return region, [bool(c) for c in conds]


def summarise(export: dict, root: Path = ROOT) -> dict:
    just = justifications()
    used = set()
    files = {}
    for data in export.get("data", []):
        for f in data.get("files", []):
            try:
                rel = str(Path(f["filename"]).resolve().relative_to(root))
            except ValueError:
                continue
            if not rel.startswith("core/"):
                continue
            src = Path(f["filename"]).read_text().splitlines()
            decisions: dict[tuple, list[bool]] = {}
            for rec in f.get("mcdc_records", []):
                region, conds = parse_record(rec)
                old = decisions.get(region)
                decisions[region] = conds if old is None else [a or b for a, b in zip(old, conds)]
            branches = sorted((tuple(int(x) for x in b[:4]) for b in f.get("branches", [])))
            unshown = []
            shown = justified = 0
            for region, conds in sorted(decisions.items()):
                text = norm(region_text(src, *region))
                inside = [b for b in branches if (b[0], b[1]) >= region[:2] and (b[2], b[3]) <= region[2:]]
                for i, ok in enumerate(conds, 1):
                    if ok:
                        shown += 1
                        continue
                    cond_text = norm(region_text(src, *inside[i - 1])) if len(inside) == len(conds) else ""
                    match = next((k for k, j in enumerate(just) if j["file"] == rel and j["decision"] == text
                                  and j["condition"] in {f"C{i}", str(i)}), None)
                    entry = {"line": region[0], "decision": text, "condition": f"C{i}", "condition_text": cond_text}
                    if match is not None:
                        used.add(match)
                        justified += 1
                        entry["justified"] = just[match]["argument"]
                    unshown.append(entry)
            s = f.get("summary", {})
            conditions = sum(len(c) for c in decisions.values())
            files[rel] = {"decisions": len(decisions), "conditions": conditions, "shown": shown,
                          "justified": justified, "unexplained": conditions - shown - justified,
                          "mcdc_percent": round(100.0 * shown / conditions, 2) if conditions else None,
                          "lines": {k: s.get("lines", {}).get(k) for k in ("count", "covered", "percent")},
                          "branches": {k: s.get("branches", {}).get(k) for k in ("count", "covered", "percent")},
                          "not_shown": unshown}
    total = {k: sum(v[k] for v in files.values()) for k in ("decisions", "conditions", "shown", "justified", "unexplained")}
    total["shown_percent"] = round(100.0 * total["shown"] / total["conditions"], 2) if total["conditions"] else None
    lines = [sum((v["lines"][k] or 0) for v in files.values()) for k in ("count", "covered")]
    branches = [sum((v["branches"][k] or 0) for v in files.values()) for k in ("count", "covered")]
    total["lines"] = {"count": lines[0], "covered": lines[1]}
    total["branches"] = {"count": branches[0], "covered": branches[1]}
    stale = [j for k, j in enumerate(just) if k not in used]
    return {"tool": "clang 19 -fcoverage-mcdc, llvm-cov-19 export", "command": "bash scripts/mcdc.sh",
            "total": total, "files": files, "stale_justifications": stale}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--export", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    summary = summarise(json.loads(Path(a.export).read_text()))
    Path(a.out).write_text(json.dumps(summary, indent=1))
    t = summary["total"]
    print(f"{'file':48} {'dec':>4} {'cond':>5} {'shown':>5} {'just':>4} {'unexpl':>6} {'MC/DC %':>8} {'lines %':>8}")
    for name, f in sorted(summary["files"].items()):
        if f["conditions"] or f["lines"]["count"]:
            print(f"{name:48} {f['decisions']:>4} {f['conditions']:>5} {f['shown']:>5} {f['justified']:>4} "
                  f"{f['unexplained']:>6} {f['mcdc_percent'] if f['mcdc_percent'] is not None else '-':>8} "
                  f"{f['lines']['percent'] if f['lines']['percent'] is not None else '-':>8}")
    print(f"core/: {t['decisions']} decisions, {t['conditions']} conditions, {t['shown']} shown "
          f"({t['shown_percent']} %), {t['justified']} justified, {t['unexplained']} unexplained; "
          f"{len(summary['stale_justifications'])} stale justifications -> {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
