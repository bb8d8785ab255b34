# SPDX-License-Identifier: MIT
"""The hazard table (docs/hazards.md) joined to the evidence: hazard → the requirements that
control it → the tests and judges giving the evidence (the traceability matrix, from the REQ:<ID>
labels) → their verdicts. The page shows it near the top (issue 18)."""
from __future__ import annotations

import html
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HAZARDS = ROOT / "docs" / "hazards.md"


def read_hazards(path: Path = HAZARDS) -> list[dict]:
    rows = []
    for line in path.read_text().splitlines() if path.exists() else []:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0].startswith("H") and cells[0][1:].isdigit():
            rows.append({"id": cells[0], "hazard": cells[1], "cause": cells[2], "requirements": cells[3].split()})
    return rows


def hazard_evidence(matrix: dict[str, list[dict]], reqs: list[dict]) -> list[dict]:
    """Per hazard: its requirements with their verdicts, the number of tests and judges behind
    them and how many of those failed, and the hazard's verdict."""
    verdicts = {r["id"]: r["verdict"] for r in reqs}
    out = []
    for h in read_hazards():
        tests = [t for rid in h["requirements"] for t in matrix.get(rid, [])]
        vs = [verdicts.get(rid, "unknown") for rid in h["requirements"]]
        verdict = "fail" if "fail" in vs else "pass" if vs and all(v == "pass" for v in vs) else "not-judged"
        out.append({**h, "verdicts": dict(zip(h["requirements"], vs)), "tests": len(tests),
                    "tests_failed": sum(t["result"] == "fail" for t in tests),
                    "evidence": sorted({t["test"] for t in tests})[:400], "verdict": verdict})
    return out


def hazard_html(hazards: list[dict]) -> str:
    if not hazards:
        return "<p id='hazards'>no hazard table (docs/hazards.md)</p>"
    rows = []
    for h in hazards:
        reqs = " ".join(f"<span class='{v}'>{html.escape(r)}</span>" for r, v in h["verdicts"].items())
        listing = "".join(f"<li>{html.escape(t)}</li>" for t in h["evidence"])
        rows.append(f"<tr id='hazard-{h['id']}'><td>{h['id']}</td><td>{html.escape(h['hazard'])}</td>"
                    f"<td>{reqs}</td><td><details><summary>{h['tests']} tests, {h['tests_failed']} failed</summary>"
                    f"<ul>{listing}</ul></details></td><td class='{h['verdict']}'>{h['verdict']}</td></tr>")
    return ("<table id='hazards'><tr><th>hazard</th><th>what happens</th><th>controlled by</th>"
            "<th>evidence (tests, judges)</th><th>verdict</th></tr>" + "".join(rows) + "</table>")
