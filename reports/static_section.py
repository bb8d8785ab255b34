# SPDX-License-Identifier: MIT
"""COV-1 in the evidence: the static analysis summary (build/static-analysis.json, written by
ctest static_analysis) and the MC/DC summary (build-mcdc/mcdc.json, scripts/mcdc.sh), as
evidence.json's `static_analysis` and `coverage.mcdc`, and the first-screen panel of the page:
requirement verdicts, hazards and the coverage summary side by side."""
from __future__ import annotations

import html
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _load(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None


def static_summary(build: Path) -> dict | str:
    """`static_analysis`: finding counts per tool and the in-code suppressions, or "not measured"."""
    s = _load(build / "static-analysis.json")
    if not s:
        return "not measured"
    return {"clang_tidy": (s.get("clang_tidy") or {}).get("findings"), "cppcheck": (s.get("cppcheck") or {}).get("findings"),
            "suppressions": s.get("suppressions"), "unreasoned_suppressions": s.get("unreasoned_suppressions"),
            "pending": s.get("pending", 0), "files": len(s.get("files", [])),
            "tools": {t: (s.get(t) or {}).get("version") for t in ("clang_tidy", "cppcheck")},
            "command": "python3 scripts/static_analysis.py --build build (ctest -L static)"}


def mcdc_summary(mcdc_json: Path = ROOT / "build-mcdc" / "mcdc.json") -> dict | str:
    """`coverage.mcdc`: conditions, shown, justified, unexplained (and per file), or "not measured"."""
    m = _load(mcdc_json)
    if not m:
        return "not measured"
    t = m["total"]
    return {"conditions": t["conditions"], "shown": t["shown"], "justified": t["justified"],
            "unexplained": t["unexplained"], "decisions": t["decisions"], "shown_percent": t["shown_percent"],
            "stale_justifications": len(m.get("stale_justifications", [])), "holds": m.get("holds"),
            "command": m.get("command"),
            "files": {f: {k: v[k] for k in ("decisions", "conditions", "shown", "justified", "unexplained", "mcdc_percent")}
                      for f, v in m["files"].items() if v["conditions"]}}


def _fmt(v) -> str:
    return "—" if v is None else html.escape(str(v))


def coverage_panel(ev: dict) -> str:
    cov = ev.get("coverage") or {}
    rows = []
    if "line_percent" in cov:
        rows.append(("lines (gcovr)", f"{cov['line_percent']:.1f} % ({cov.get('line_covered')}/{cov.get('line_total')})"))
        rows.append(("branches (gcovr)", f"{cov.get('branch_percent', 0):.1f} % ({cov.get('branch_covered')}/{cov.get('branch_total')})"))
    else:
        rows.append(("lines, branches", "not measured in this run"))
    m = cov.get("mcdc", "not measured")
    if isinstance(m, dict):
        rows.append(("MC/DC conditions", f"{m['conditions']} in {m['decisions']} decisions"))
        rows.append(("shown", f"{m['shown']} ({_fmt(m['shown_percent'])} %)"))
        rows.append(("justified", f"{m['justified']} (core/MCDC-JUSTIFICATIONS.md)"))
        rows.append(("unexplained", str(m["unexplained"])))
    else:
        rows.append(("MC/DC", f"{html.escape(str(m))} (bash scripts/mcdc.sh)"))
    s = ev.get("static_analysis", "not measured")
    if isinstance(s, dict):
        rows.append(("clang-tidy findings", _fmt(s["clang_tidy"])))
        rows.append(("cppcheck findings", _fmt(s["cppcheck"])))
        rows.append(("suppressions (reasoned)", f"{_fmt(s['suppressions'])} ({_fmt(s['unreasoned_suppressions'])} without reason)"))
        if s.get("pending"):
            rows.append(("pending (files under rewrite)", _fmt(s["pending"])))
    else:
        rows.append(("static analysis", f"{html.escape(str(s))} (ctest -L static)"))
    per_file = ""
    if isinstance(m, dict) and m.get("files"):
        per_file = ("<details id='mcdc-files'><summary>MC/DC per file</summary><table><tr><th>file</th><th>decisions</th>"
                    "<th>conditions</th><th>shown</th><th>justified</th><th>unexplained</th><th>MC/DC %</th></tr>" +
                    "".join(f"<tr><td>{html.escape(f)}</td><td>{v['decisions']}</td><td>{v['conditions']}</td><td>{v['shown']}</td>"
                            f"<td>{v['justified']}</td><td>{v['unexplained']}</td><td>{_fmt(v['mcdc_percent'])}</td></tr>"
                            for f, v in sorted(m["files"].items())) + "</table></details>")
    return ("<table id='coverage-panel'><tr><th colspan='2'>Coverage and static analysis of core/ (COV-1)</th></tr>" +
            "".join(f"<tr><td>{html.escape(k)}</td><td>{v}</td></tr>" for k, v in rows) + "</table>" + per_file)


def first_screen(ev: dict, hazard_table: str) -> str:
    """Requirement verdicts, the hazard table and the coverage summary, side by side."""
    reqs = "".join(f"<tr><td>{r['id']}</td><td class='{r['verdict']}'>{r['verdict']}</td><td>{r['tests']}</td>"
                   f"<td>{r['cases']}</td></tr>" for r in ev["requirements"])
    return ("<div id='first-screen' style='display:flex;gap:16px;align-items:flex-start;flex-wrap:wrap'>"
            "<table id='req-summary'><tr><th>requirement</th><th>verdict</th><th>tests</th><th>cases</th></tr>" + reqs +
            "</table><div style='flex:1;min-width:420px'>" + hazard_table + coverage_panel(ev) + "</div></div>")
