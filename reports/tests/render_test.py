#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The evidence page really renders: evidence.py --quick writes a bundle into a temporary folder,
headless Chromium loads index.html, dumps the DOM after rendering and takes a screenshot; the test
checks the first-screen panel (requirement verdicts, hazard table, coverage summary), the requirement table and the traceability matrix (a row per SPEC §4 ID in each), every plot
and every zone drawing by element id, and that the screenshot is a real picture (PNG signature, size, more than one colour in it)."""
import json
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "cmake"))
import req_marks  # noqa: E402 - the requirement list
IDS = ["export", "overall", "assumptions", "domain", "requirements", "findings-table", "cases", "plot-cycle-time",
       "plot-num1-histogram", "plot-overestimation", "plot-buffer-radius", "zone-straight", "zone-curve",
       "zone-spin", "zone-reverse", "bench-table", "tools", "traceability", "traceability-matrix",
       "first-screen", "req-summary", "hazards", "coverage-panel"]
REQS = [rid for rid, _ in req_marks.requirements(ROOT)]


def chromium(*args):
    profile = tempfile.mkdtemp(prefix="sams-chromium-")
    cmd = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-quic",
           f"--user-data-dir={profile}", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def png_colours(data: bytes) -> int:
    """Distinct byte values in the first decompressed rows: 1 means a blank page."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        if kind == b"IDAT":
            idat += data[pos + 8:pos + 8 + length]
        pos += 12 + length
    raw = zlib.decompress(idat)
    return len(set(raw[: 4 * 1280 * 200]))


def main() -> int:
    build = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build"
    out = Path(tempfile.mkdtemp(prefix="sams-evidence-"))
    r = subprocess.run([sys.executable, str(ROOT / "reports" / "evidence.py"), "--quick", "--out", str(out),
                        "--build", str(build)], capture_output=True, text=True, timeout=600)
    page = out / "index.html"
    assert page.exists(), f"no page: {r.stdout[-2000:]} {r.stderr[-2000:]}"
    dom = chromium("--dump-dom", page.as_uri())
    assert dom.returncode == 0 and "<html" in dom.stdout, f"chromium failed: {dom.stderr[-1500:]}"
    missing = [i for i in IDS if f'id="{i}"' not in dom.stdout]
    missing += [f"{kind}-{r}" for r in REQS for kind in ("req", "trace") if f'id="{kind}-{r}"' not in dom.stdout]
    assert not missing, f"rendered page lacks ids: {missing}"
    notes = sorted((out / "notes").glob("*.md"))
    assert notes, "the bundle has no notes/ for the findings table's links"
    exported = json.loads((out / "evidence.json").read_text()).get("export") or {}
    assert (out / "nav2_polygons.yaml").exists() and len(exported.get("bands", [])) == 15, \
        f"the bundle lacks the 15 exported Nav2 polygons (EXP-1): {str(exported)[:300]}"
    shot = out / "screenshot.png"
    s = chromium("--window-size=1280,2400", f"--screenshot={shot}", page.as_uri())
    assert shot.exists(), f"no screenshot: {s.stderr[-1500:]}"
    data = shot.read_bytes()
    assert len(data) > 50_000, f"screenshot of {len(data)} bytes is too small for the page"
    colours = png_colours(data)
    assert colours > 8, f"screenshot has {colours} distinct byte values: blank"
    print(f"rendered {page}: {len(IDS) + len(REQS)} ids present, screenshot {shot} ({len(data)} bytes, "
          f"{colours} byte values)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
