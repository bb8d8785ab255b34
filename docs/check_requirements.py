#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""docs/requirements.md stays complete (ctest docs_requirements_complete).

Fails when
- a requirement ID that the code base uses is not a row of the §4 table: IDs in ctest labels
  (`REQ:XX-N` in CMakeLists.txt / *.cmake), IDs quoted in the evidence and the judges
  (`"XX-N"` in reports/**/*.py and judge/), and property suites (`RC_GTEST_PROP(XXN, …)` is XX-N);
- a §4 row is not `| ID | requirement | bound |` with three non-empty cells;
- a status of core/include/sams/status.hpp that names a domain rule (every one but `safe`) is not
  mentioned in §3, or §3 names a status that status.hpp does not have (a typo), except the ones
  being added in parallel work, which are checked once status.hpp has them;
- one of the sections §1–§5 that code cites as "SPEC §N" is missing.

`--self-test` shows that the checks can fail: it deletes a §4 row and a §3 status mention from
the document text and expects each mutation to be reported.

Only the Python standard library is used.
"""
from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

ID = r"[A-Z]{2,5}-[0-9]+"
# Quoted strings that look like IDs but are not requirements.
NOT_REQUIREMENTS = {"UTF-8", "UTF-16", "SHA-1", "SHA-256", "ISO-8601"}
# `safe` is success, not a rule.
NOT_A_RULE = {"safe"}
# Statuses the core is getting in parallel work: §3 may name them before status.hpp has them.
PENDING_STATUSES = {"shape_too_small", "braking_speed_too_low"}
SKIP_DIRS = {".git", "corpus", "out"}


def section(text: str, number: int) -> str:
    """The body of `## N.` up to the next `## ` heading ('' if absent)."""
    m = re.search(rf"^## {number}\. .*?$(.*?)(?=^## |\Z)", text, re.M | re.S)
    return m.group(1) if m else ""


def split_row(line: str) -> list[str]:
    """Cells of a Markdown table row; `\\|` inside a cell is not a separator."""
    inner = line.strip()[1:-1]
    return [c.strip() for c in re.split(r"(?<!\\)\|", inner)]


def table_ids(text: str) -> tuple[set[str], list[str]]:
    """IDs of the §4 table and the problems of its rows."""
    problems, ids = [], set()
    body = section(text, 4)
    if not body:
        return ids, ["§4 (requirements) is missing"]
    if "| ID | requirement | bound |" not in body:
        problems.append("§4: header `| ID | requirement | bound |` is missing")
    for line in body.splitlines():
        if not re.match(rf"^\| {ID} \|", line):
            continue
        cells = split_row(line)
        if len(cells) != 3 or not all(cells) or not line.rstrip().endswith("|"):
            problems.append(f"§4: row is not `| ID | requirement | bound |`: {line[:80]}")
            continue
        if cells[0] in ids:
            problems.append(f"§4: {cells[0]} has two rows")
        ids.add(cells[0])
    return ids, problems


def files(root: Path, under: str, suffixes: tuple[str, ...]) -> list[Path]:
    """Files below `under` ('' for the whole tree) whose names end with one of `suffixes`; build
    trees, corpora and report output are skipped."""
    found = []
    for folder, dirs, names in os.walk(root / under):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("build"))
        found += [Path(folder, n) for n in sorted(names) if n.endswith(suffixes)]
    return found


def used_ids(root: Path) -> dict[str, str]:
    """Requirement ID -> where it is first used (file and kind)."""
    used: dict[str, str] = {}

    def add(rid: str, where: str) -> None:
        if rid not in NOT_REQUIREMENTS:
            used.setdefault(rid, where)

    for path in files(root, "", ("CMakeLists.txt", ".cmake")):
        for rid in re.findall(rf"REQ:({ID})", path.read_text(errors="replace")):
            add(rid, f"{path.relative_to(root)} (ctest label)")
    for path in files(root, "reports", (".py",)) + files(root, "judge", (".hpp", ".cpp")):
        for rid in re.findall(rf"\"({ID})\"", path.read_text(errors="replace")):
            add(rid, f"{path.relative_to(root)} (evidence)")
    for path in files(root, "properties", (".cpp", ".hpp")):
        for prefix, number in re.findall(r"RC_GTEST_PROP\(\s*([A-Z]{2,5})([0-9]+)\s*,", path.read_text(errors="replace")):
            add(f"{prefix}-{number}", f"{path.relative_to(root)} (property suite)")
    return used


def statuses(status_hpp: Path) -> list[str]:
    """Enumerator names of `enum class Status`."""
    text = status_hpp.read_text()
    m = re.search(r"enum\s+class\s+Status\b[^{]*\{(.*?)\};", text, re.S)
    if not m:
        raise SystemExit(f"{status_hpp}: enum class Status not found")
    body = re.sub(r"//[^\n]*", "", m.group(1))
    names = re.findall(r"^\s*([a-z_][a-z0-9_]*)\s*(?:=|,)", body, re.M)
    if not names:
        raise SystemExit(f"{status_hpp}: no enumerators parsed")
    return names


def status_problems(text: str, names: list[str]) -> list[str]:
    problems = []
    body = section(text, 3)
    if not body:
        return ["§3 (input domain) is missing"]
    mentioned = set(re.findall(r"`([a-z_][a-z0-9_]*)`", body))
    for name in names:
        if name not in NOT_A_RULE and name not in mentioned:
            problems.append(f"§3 does not mention the status `{name}` of status.hpp")
    # Status column (third cell) of the §3 table: each must be a real status (or a pending one).
    for line in body.splitlines():
        if not line.startswith("| ") or line.startswith("| ---") or line.startswith("| input"):
            continue
        cells = split_row(line)
        if len(cells) < 3:
            continue
        for name in re.findall(r"`([a-z_][a-z0-9_]*)`", cells[2]):
            if name not in names and name not in PENDING_STATUSES:
                problems.append(f"§3 names the status `{name}`, which status.hpp does not have")
    return problems


def check(text: str, root: Path, names: list[str]) -> list[str]:
    problems = []
    for n in range(1, 6):
        if not section(text, n):
            problems.append(f"§{n} is missing (code cites it as SPEC §{n})")
    ids, row_problems = table_ids(text)
    problems += row_problems
    for rid, where in sorted(used_ids(root).items()):
        if rid not in ids:
            problems.append(f"{rid} is used in {where} but has no row in §4")
    problems += status_problems(text, names)
    return problems


def self_test(text: str, root: Path, names: list[str]) -> list[str]:
    """Each mutation of a complete document must be reported; returns the ones that were not."""
    missed = []
    if check(text, root, names):
        return ["the document itself is not complete; fix it before the self-test"]
    ids, _ = table_ids(text)
    used = used_ids(root)
    victim = next((rid for rid in sorted(ids) if rid in used), None)
    if victim is None:
        missed.append("no §4 ID is used in the code base, so a deleted row cannot be detected")
    else:
        without_row = re.sub(rf"^\| {re.escape(victim)} \|.*\n", "", text, flags=re.M)
        if not any(victim in p for p in check(without_row, root, names)):
            missed.append(f"deleting the §4 row of {victim} went unnoticed")
    status = next(n for n in names if n not in NOT_A_RULE)
    without_status = text.replace(f"`{status}`", "status")
    if not any(status in p for p in check(without_status, root, names)):
        missed.append(f"deleting every §3 mention of `{status}` went unnoticed")
    bad_row = re.sub(r"^(\| BM-1 \|[^|]*)\|[^|]*\|$", r"\1|", text, count=1, flags=re.M)
    if bad_row != text and not any("row is not" in p for p in check(bad_row, root, names)):
        missed.append("a §4 row without its bound went unnoticed")
    return missed


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=ROOT, help="repository root (default: this checkout)")
    parser.add_argument("--self-test", action="store_true", help="show that each check can fail")
    args = parser.parse_args()
    root = args.root.resolve()
    text = (root / "docs" / "requirements.md").read_text()
    names = statuses(root / "core" / "include" / "sams" / "status.hpp")
    if args.self_test:
        missed = self_test(text, root, names)
        for m in missed:
            print(f"check_requirements self-test: {m}", file=sys.stderr)
        print(f"check_requirements self-test: {'FAILED' if missed else 'every mutation was detected'}")
        return 1 if missed else 0
    problems = check(text, root, names)
    for p in problems:
        print(f"docs/requirements.md: {p}", file=sys.stderr)
    ids, _ = table_ids(text)
    print(f"docs/requirements.md: {len(ids)} requirements in §4, {len(used_ids(root))} IDs used in the code base, "
          f"{len(names)} statuses; {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
