"""The physics section of the evidence page (BM-3): the configured vehicle's verdict under BM*
(or the paper's BM when the file asks for it) over its velocity domain, its table against the
simulator's, and the survey of random layouts with the paper's BM next to BM*. Every figure comes
from sams_physics_check's JSON (judge/bm3.hpp, judge/bm3_survey.hpp)."""
from __future__ import annotations

import html


def _num(x, fmt: str = ".4f") -> str:
    return format(x, fmt) if isinstance(x, (int, float)) else "—"


def cost_html(avail: dict | None) -> str:
    """AV-1 of BM* next to BM on the availability study's vehicle (reference/availability.cpp)."""
    star = (avail or {}).get("bm_star")
    if not star:
        return ""
    rows = []
    for m, motions in sorted(star.get("motions", {}).items(), key=lambda kv: int(kv[0])):
        for name, r in motions.items():
            rows.append(f"<tr><td>{m}</td><td>{html.escape(name)} (v {r['v']:.3g}, w {r['w']:.3g})</td>"
                        f"<td>{_num(r.get('bm'))}</td><td>{_num(r.get('bm_star'))}</td></tr>")
    g = star.get("straight_encoder_growth", {})
    return ("<p>What BM* costs (AV-1, zone area over the true braking area of the study's vehicle, "
            "the same measured table for both models):</p><table id='physics-cost'><tr><th>measurements</th>"
            "<th>motion</th><th>BM</th><th>BM*</th></tr>" + "".join(rows) + "</table>"
            f"<p>Straight driving with ±{_num(g.get('error'), '.0%')} encoder error ({g.get('measurements')} "
            f"measurements): BM*'s zone is at most {_num(g.get('max'), '.5f')} × BM's in area "
            f"(at v = {_num(g.get('v'), '.3g')} m/s).</p>")


def physics_html(ph: dict | None, avail: dict | None = None) -> str:
    if not ph:
        return ("<h3 id='physics'>Physics (BM-3)</h3><p class='fail'>sams_physics_check did not run: BM-3 has no "
                "per-vehicle evidence.</p>")
    out = ["<h3 id='physics'>Physics (BM-3): the simulated stop against the braking model</h3>"]
    if "error" in ph:
        return out[0] + f"<p class='fail'>sams_physics_check failed: <code>{html.escape(ph['error'])}</code></p>"
    v = ph.get("vehicle") or {}
    if v.get("verdict") == "not judged":
        out.append(f"<p class='not-judged'>BM-3 not judged for <code>{html.escape(str(v.get('config')))}</code>: "
                   f"{html.escape(str(v.get('reason')))}. Give the vehicle file a <code>physics</code> object "
                   "(docs/requirements.md §5) to judge it.</p>")
    elif v:
        cls = "pass" if v.get("verdict") == "pass" else "fail"
        out.append(f"<p class='{cls}'>{html.escape(str(v.get('model')))} of <code>{html.escape(str(v.get('config')))}"
                   f"</code>: {v.get('verdict')} — {v.get('cases')} motions of its velocity domain ({v.get('grid')} on "
                   f"a grid of directions × energy levels, {v.get('random')} random, {v.get('search')} by directed "
                   f"search); worst simulated stop / model {_num(v.get('worst_ratio'), '.6f')} at (v, w) = "
                   f"{html.escape(str(v.get('worst_at')))}. Derivation: docs/braking-model.md.</p>")
        rows = "".join(f"<tr><td>{_num(t['v'], '.4g')}</td><td>{_num(t['configured'], '.6g')}</td>"
                       f"<td>{_num(t['measured'], '.6g')}</td></tr>" for t in v.get("table", []))
        cover = ("every configured distance covers the simulator's: the zone of the file is at least the one judged"
                 if v.get("table_covers") else "a configured distance is below the simulator's: the file's table is "
                 "not conservative for this physics")
        out.append("<table id='physics-table'><tr><th>v (m/s)</th><th>s in the file (m)</th><th>s simulated (m)</th>"
                   f"</tr>{rows}</table><p>{cover}.</p>")
    s = ph.get("survey") or {}
    if s.get("rows"):
        out.append(f"<p>Survey of random layouts (seed {ph.get('seed')}, {s.get('motions')} motions judged under BM*): "
                   "the paper's BM fails where A3a fails; BM* must hold in every row. Viscous braking is the "
                   "negative control: BM* refuses it, the paper's BM is exceeded.</p>")
        body = "".join(
            f"<tr><td>{html.escape(r['kind'])}</td><td>{html.escape(r['layout'])}</td><td>{r['vehicles']}</td>"
            f"<td>{r['motions']}</td><td class='{'fail' if r['bm_violations'] else 'pass'}'>{_num(r['worst_bm'])}"
            f" ({r['bm_violations']})</td><td class='{'fail' if r['bm_star_violations'] and 'control' not in r['kind'] else 'pass'}'>"
            f"{_num(r['worst_bm_star']) if r['motions'] else 'refused'} ({r['bm_star_violations']})</td>"
            f"<td>{r['bm_star_refused']}</td></tr>" for r in s["rows"])
        out.append("<table id='physics-survey'><tr><th>brakes</th><th>layout</th><th>vehicles</th><th>motions</th>"
                   "<th>worst stop / BM (violations)</th><th>worst stop / BM* (violations)</th><th>refused by BM*</th>"
                   f"</tr>{body}</table>")
    out.append(cost_html(avail))
    return "".join(out)
