#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""MC/DC summary of core/ (COV-1) from `llvm-cov-19 export` of the coverage build (scripts/mcdc.sh).

Per file: decisions, conditions, conditions shown (an independence pair executed), justified
(listed in core/MCDC-JUSTIFICATIONS.md with the argument why no input shows them), unexplained
(neither), MC/DC %, lines and branches. Every condition not shown is listed with its decision's
source text, so a new one is visible at once. A justification names the file, the decision's source
text (whitespace-normalised) and line, the condition's number (C1 = the leftmost) and its source
text; a justification that matches no unshown condition there is reported as stale. Exit status 1
when a condition is unexplained or a justification stale (COV-1: 0 unexplained).

  python3 reports/mcdc.py --export build-mcdc/llvm-cov-export.json --out build-mcdc/mcdc.json
  python3 reports/mcdc.py --check-justifications   # without a coverage build: every row still
                                                   # names its decision's file:line and condition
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
    """The table rows of the justification file:
    | file:line | decision | condition | condition text | argument |."""
    rows = []
    if not path.exists():
        return rows
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.startswith("|"):
            continue
        # A cell's own "|" is written "\|" (markdown); split on the others.
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
        if len(cells) != 5 or cells[0] in {"file:line", ""} or set(cells[0]) <= {"-", " "}:
            continue
        file, _, at = cells[0].strip("`").rpartition(":")
        rows.append({"file": file, "source_line": int(at) if at.isdigit() else None,
                     "decision": norm(cells[1].strip("`")), "condition": cells[2].strip(),
                     "condition_text": norm(cells[3].strip("`")), "argument": cells[4], "line": n})
    return rows


def split_conditions(expr: str) -> list[str]:
    """The leaf conditions of a decision, left to right: the operands of top-level && and ||,
    and recursively of a parenthesised operand that is itself such a chain (clang's numbering)."""
    expr = expr.strip()
    depth = 0
    parts, start, i = [], 0, 0
    while i < len(expr):
        c = expr[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif depth == 0 and expr[i:i + 2] in {"&&", "||"}:
            parts.append(expr[start:i])
            start = i + 2
            i += 1
        i += 1
    parts.append(expr[start:])
    if len(parts) > 1:
        return [leaf for part in parts for leaf in split_conditions(part)]
    if expr.startswith("(") and expr.endswith(")") and _balanced(expr[1:-1]):
        inner = split_conditions(expr[1:-1])
        if len(inner) > 1:
            return inner
    return [norm(expr)]


def _balanced(text: str) -> bool:
    depth = 0
    for c in text:
        depth += c in "([{"
        depth -= c in ")]}"
        if depth < 0:
            return False
    return depth == 0


def check_row_source(row: dict, root: Path = ROOT) -> str | None:
    """None when the row's decision begins on its file:line and its condition text is the named
    leaf of that decision; else what is wrong (the row is stale)."""
    path = root / row["file"]
    if not path.is_file():
        return f"{row['file']} does not exist"
    lines = path.read_text().splitlines()
    at = row["source_line"]
    if at is None or not 1 <= at <= len(lines):
        return f"line {at} is not a line of {row['file']}"
    here = norm(lines[at - 1])
    k = norm(" ".join(lines[at - 1:at + 8])).find(row["decision"])
    if k < 0 or k >= len(here):
        return f"{row['file']}:{at} does not begin the decision `{row['decision']}`"
    leaves = split_conditions(row["decision"])
    m = re.fullmatch(r"C?(\d+)", row["condition"])
    if not m or not 1 <= int(m.group(1)) <= len(leaves):
        return f"the decision has {len(leaves)} conditions, no {row['condition']}"
    if leaves[int(m.group(1)) - 1] != row["condition_text"]:
        return f"{row['condition']} of the decision is `{leaves[int(m.group(1)) - 1]}`, not `{row['condition_text']}`"
    return None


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
                                  and j["condition"] in {f"C{i}", str(i)} and j["source_line"] == region[0]
                                  and (not cond_text or j["condition_text"] == cond_text)), None)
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
    stale += [dict(j, problem=p) for k, j in enumerate(just) if k in used and (p := check_row_source(j, root))]
    # COV-1's criterion, here only: 0 unexplained conditions, and a stale row justifies nothing.
    holds = total["unexplained"] == 0 and not stale
    return {"tool": "clang 19 -fcoverage-mcdc, llvm-cov-19 export", "command": "bash scripts/mcdc.sh",
            "total": total, "files": files, "stale_justifications": stale, "holds": holds}


def check_justifications() -> int:
    """The fast tier's check (ctest mcdc_justifications): every row still names its decision at
    its file:line and the source text of its condition number."""
    rows = justifications()
    bad = 0
    for j in rows:
        if problem := check_row_source(j):
            bad += 1
            print(f"{JUSTIFICATIONS.relative_to(ROOT)}:{j['line']}: stale: {problem}")
    print(f"{len(rows)} justifications, {bad} stale")
    return 1 if bad or not rows else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--export")
    ap.add_argument("--out")
    ap.add_argument("--check-justifications", action="store_true")
    a = ap.parse_args()
    if a.check_justifications:
        return check_justifications()
    if not a.export or not a.out:
        ap.error("--export and --out are required (or --check-justifications)")
    summary = summarise(json.loads(Path(a.export).read_text()))
    Path(a.out).write_text(json.dumps(summary, indent=1))
    t = summary["total"]
    print(f"{'file':48} {'dec':>4} {'cond':>5} {'shown':>5} {'just':>4} {'unexpl':>6} {'MC/DC %':>8} {'lines %':>8}")
    for name, f in sorted(summary["files"].items()):
        if f["conditions"] or f["lines"]["count"]:
            print(f"{name:48} {f['decisions']:>4} {f['conditions']:>5} {f['shown']:>5} {f['justified']:>4} "
                  f"{f['unexplained']:>6} {f['mcdc_percent'] if f['mcdc_percent'] is not None else '-':>8} "
                  f"{f['lines']['percent'] if f['lines']['percent'] is not None else '-':>8}")
    for name, f in sorted(summary["files"].items()):
        for e in f["not_shown"]:
            if "justified" not in e:
                print(f"unexplained: {name}:{e['line']} {e['condition']} `{e['condition_text']}` of `{e['decision']}`")
    for j in summary["stale_justifications"]:
        print(f"stale justification: {j['file']}:{j['source_line']} {j['condition']}: "
              f"{j.get('problem', 'matches no unshown condition')}")
    print(f"core/: {t['decisions']} decisions, {t['conditions']} conditions, {t['shown']} shown "
          f"({t['shown_percent']} %), {t['justified']} justified, {t['unexplained']} unexplained; "
          f"{len(summary['stale_justifications'])} stale justifications -> {a.out}")
    return 0 if summary["holds"] else 1


if __name__ == "__main__":
    sys.exit(main())
