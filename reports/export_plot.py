# SPDX-License-Identifier: MIT
"""The evidence bundle's export section (EXP-1): `sams export --format nav2` of the vehicle for the
bands of issue 19, and one small plot per band of its zone A(W; q) (the core's hull, the buffer
around each hull vertex) under the exported polygon. Only the Python standard library is used; the
YAML is the exporter's own layout, read back by a regular expression (the yaml-cpp test of EXP-1
reads it as Nav2 does)."""
from __future__ import annotations

import html
import json
import re
import subprocess
from pathlib import Path

V_BANDS = "0:0.5,0.5:1,1:1.5,1.5:2,-0.5:0"
W_BANDS = "-1:-0.2,-0.2:0.2,0.2:1"
SUB_POLYGON = re.compile(r'^\s+(v\d+_w\d+):\s+# v (\S+) m/s, w (\S+) rad/s, q = (\S+) m\n\s+points: "(\[.*\])"', re.M)
EXCESS = re.compile(r"lies within (\S+) m of it")


def step_export(sams: Path, config: Path, out: Path) -> dict:
    """Runs the exporter into out/nav2_polygons.yaml and the core's zone of every band."""
    yaml_file = out / "nav2_polygons.yaml"
    cmd = [str(sams), "export", "--format", "nav2", "--config", str(config), "--v-bands", V_BANDS,
           "--w-bands", W_BANDS, "--out", str(yaml_file)]
    r = subprocess.run(cmd, text=True, capture_output=True)
    result = {"command": " ".join(cmd[1:]), "exit": r.returncode, "bands": []}
    if r.returncode != 0 or not yaml_file.exists():
        result["error"] = (r.stderr or r.stdout).strip()[:400]
        return result
    text = yaml_file.read_text()
    result["file"] = yaml_file.name
    m = EXCESS.search(text)
    result["max_excess_m"] = float(m.group(1)) if m else None
    for name, v, w, q, points in SUB_POLYGON.findall(text):
        z = subprocess.run([str(sams), "zone", "--config", str(config), "--v", v, "--w", w], text=True,
                           capture_output=True)
        zone = json.loads(z.stdout) if z.returncode == 0 else {}
        result["bands"].append({"name": name, "v": v, "w": w, "q": float(q), "polygon": json.loads(points),
                                "hull": zone.get("hull", []), "status": zone.get("status", "error")})
    return result


def band_svg(band: dict, size: int = 150) -> str:
    """The zone (hull filled, buffer disks at its vertices) and the exported polygon (outline)."""
    pts = band["polygon"] + band["hull"]
    if not pts:
        return ""
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    span = max(max(xs) - min(xs), max(ys) - min(ys)) or 1.0
    scale = (size - 10) / span

    def sx(x: float) -> float:
        return 5 + (x - min(xs)) * scale

    def sy(y: float) -> float:
        return size - 5 - (y - min(ys)) * scale

    hull = " ".join(f"{sx(x):.2f},{sy(y):.2f}" for x, y in band["hull"])
    disks = "".join(f"<circle cx='{sx(x):.2f}' cy='{sy(y):.2f}' r='{band['q'] * scale:.2f}' class='buffer'/>"
                    for x, y in band["hull"])
    poly = " ".join(f"{sx(x):.2f},{sy(y):.2f}" for x, y in band["polygon"])
    return (f"<svg width='{size}' height='{size}' viewBox='0 0 {size} {size}' role='img' "
            f"aria-label='{html.escape(band['name'])}'><polygon points='{hull}' class='zone'/>{disks}"
            f"<polygon points='{poly}' class='exported'/></svg>")


def export_html(ex: dict) -> str:
    if not ex:
        return ""
    out = ["<h3 id='export'>Exported Nav2 velocity polygons (EXP-1)</h3>"]
    if ex.get("error"):
        return out[0] + f"<p class='fail'>sams {html.escape(ex['command'])} failed: {html.escape(ex['error'])}</p>"
    out.append(f"<p><code>sams {html.escape(ex['command'])}</code> wrote <a href='{html.escape(ex['file'])}'>"
               f"{html.escape(ex['file'])}</a>: {len(ex['bands'])} sub-polygons, each within "
               f"{ex['max_excess_m']:.3g} m of its zone (filled: the core's zone; outline: the exported polygon).</p>")
    out.append("<style>svg .zone{fill:#cde;stroke:none} svg .buffer{fill:#cde;stroke:none} "
               "svg .exported{fill:none;stroke:#c33;stroke-width:1} .bands figure{display:inline-block;margin:4px}</style><details><summary>the "
               f"{len(ex['bands'])} bands</summary><div class='bands'>")
    for b in ex["bands"]:
        out.append(f"<figure class='band'>{band_svg(b)}<figcaption>{html.escape(b['name'])}: v {b['v']}, w {b['w']}, "
                   f"q {b['q']:.3g} m, {len(b['polygon'])} vertices</figcaption></figure>")
    out.append("</div></details>")
    return "".join(out)
