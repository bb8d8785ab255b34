#!/usr/bin/env python3
"""Positive checks of `sams`: `check_cli.py SAMS CHECK`, run from the repository root.
Checks: help, demo_zone, roundtrip, no_scanner, svg, bench, bench_zero, physics."""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SAMS = sys.argv[1]
DEMO = ["zone", "--config", "scenes/demo.json", "--v", "1.9:2.1", "--w", "-0.1:0.1"]
SVG_IDS = ["footprint", "zone-points", "zone-hull", "zone-buffer", "motion-0", "motion-1", "motion-2",
           "motion-3", "legend", "scale-bar", "frame-c0"]


def run(args, code=0):
    r = subprocess.run([SAMS, *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == code, f"sams {' '.join(args)}: exit {r.returncode}, expected {code}\n{r.stdout[:500]}{r.stderr}"
    assert r.stderr == "", f"unexpected stderr: {r.stderr!r}"
    return r.stdout


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def zone(args, config):
    out = run(args)
    assert out.endswith("\n") and out.count("\n") == 1, "zone prints one line"
    doc = json.loads(out)
    with open(config) as f:
        cfg = json.load(f)
    n, L = len(cfg["shape"]), cfg.get("arc_segments", 8)
    assert doc["status"] == "safe"
    assert len(doc["points"]) == n + 4 * n * (L + 1), f"K = {len(doc['points'])}"
    assert all(len(p) == 2 for p in doc["points"] + doc["hull"])
    as_f32 = lambda pts: [[f32(x), f32(y)] for x, y in pts]
    assert as_f32(cfg["shape"]) == as_f32(doc["points"][:n]), "W starts with R"
    assert doc["s"][0] <= doc["s"][1] and doc["alpha"][0] <= doc["alpha"][1]
    parts = doc["buffer_parts"]
    assert doc["buffer_radius"] > 0 and min(parts.values()) >= 0
    assert math.isclose(doc["buffer_radius"], parts["q_a"] + parts["q_b"] + parts["q_num"], rel_tol=1e-6)
    points = {tuple(p) for p in doc["points"]}
    assert all(tuple(h) in points for h in doc["hull"]), "hull vertices are zone points"
    return doc, cfg, out


def check_help():
    for args in (["--help"], ["zone", "--help"], ["bench", "--help"], ["zone", "-h"]):
        assert run(args).startswith("usage: sams"), args


def check_demo_zone():
    doc, cfg, _ = zone(DEMO, "scenes/demo.json")
    scan = doc["scan"]
    assert len(scan) == cfg["scanner"]["sectors"] == 540
    assert all(isinstance(d, int) and 0 < d < 2**31 for d in scan)
    # The demo box is symmetric in w, so is the zone; the scanner is on the x axis.
    assert doc["alpha"][0] == -doc["alpha"][1]


def check_roundtrip():
    out = run(DEMO)
    assert "nan" not in out.lower() and "inf" not in out.lower()
    raw = json.loads(out, parse_float=str, parse_int=str)
    texts = [*raw["s"], *raw["alpha"], raw["buffer_radius"], *raw["buffer_parts"].values()]
    texts += [t for p in raw["points"] + raw["hull"] for t in p]
    for t in texts:
        value = f32(float(t))  # OverflowError if beyond float32
        # The text is the 9-digit form of the float32 it reads back as: printing that float32
        # again gives the same text, so text -> float32 -> text is the identity.
        assert "%.9g" % value == t, f"{t} reads back as {value!r}, which prints as {'%.9g' % value}"
    assert len(texts) > 300


def check_no_scanner():
    doc, _, _ = zone(["zone", "--config", "cli/testdata/no_scanner.json", "--v", "0.5:1", "--w", "-0.3:0.2"],
                     "cli/testdata/no_scanner.json")
    assert "scan" not in doc


def check_svg():
    with tempfile.TemporaryDirectory() as tmp:
        for config, ids in (("scenes/demo.json", SVG_IDS + ["scan-field", "scanner"]),
                            ("cli/testdata/no_scanner.json", SVG_IDS)):
            path = os.path.join(tmp, "zone.svg")
            args = ["zone", "--config", config, "--v", "1.9:2.1", "--w", "-0.1:0.1", "--svg", path]
            doc, _, _ = zone(args, config)
            root = ET.parse(path).getroot()
            assert root.tag == "{http://www.w3.org/2000/svg}svg", root.tag
            found = {e.get("id") for e in root.iter() if e.get("id")}
            missing = set(ids) - found
            assert not missing, f"{config}: missing ids {missing}"
            circles = [e for e in root.iter() if e.get("id") == "zone-points"][0]
            assert len(list(circles)) == len(doc["points"])


def check_bench():
    out = run(["bench", "--n", "8", "--cycles", "50"])
    assert out.count("\n") == 1
    doc = json.loads(out)
    assert doc["n"] == 8 and doc["cycles"] == 50
    assert 0 <= doc["min_us"] <= doc["median_us"] <= doc["max_us"]


def check_bench_zero():
    doc = json.loads(run(["bench", "--cycles", "0"]))
    assert doc["n"] == 8 and doc["cycles"] == 0 and doc["median_us"] is None


def check_physics():
    """A vehicle file with `physics` (the demo footprint, the demo AGV's brakes) is accepted and used:
    its zone is BM*'s, unlike the same file without physics; with "braking_model": "paper" it is
    exactly the paper's BM, byte for byte."""
    boxes = [("1.9:2.1", "-0.1:0.1"), ("0:0", "1:1.2"), ("1:1", "0:0")]
    with open("cli/testdata/physics_demo.json") as f:
        cfg = json.load(f)
    plain = dict(cfg)
    del plain["physics"]
    with tempfile.TemporaryDirectory() as d:
        plain_path = os.path.join(d, "plain.json")
        with open(plain_path, "w") as f:
            json.dump(plain, f)
        differs = False
        for v, w in boxes:
            box = ["--v", v, "--w", w]
            physics, _, physics_out = zone(["zone", "--config", "cli/testdata/physics_demo.json", *box],
                                           "cli/testdata/physics_demo.json")
            _, _, paper_out = zone(["zone", "--config", "cli/testdata/physics_paper.json", *box],
                                   "cli/testdata/physics_paper.json")
            _, _, plain_out = zone(["zone", "--config", plain_path, *box], plain_path)
            assert paper_out == plain_out, f"braking_model paper is not BM at {box}"
            differs = differs or physics_out != plain_out
            zone(["zone", "--config", "cli/testdata/physics_explicit.json", *box], "cli/testdata/physics_explicit.json")
        assert differs, "the physics changed no zone: BM* was not used"


if __name__ == "__main__":
    globals()["check_" + sys.argv[2]]()
    print("ok", sys.argv[2])
