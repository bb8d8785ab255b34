#!/usr/bin/env python3
"""`sams simulate` (SPEC §5): check_simulate.py SAMS CHECK, run from the repository root.
Checks: demo (fields, closed form, BM inside the zone's braking box), table, errors, help,
zone_physics (a zone vehicle file with physics)."""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

SAMS = sys.argv[1]
DEMO = "scenes/sim_demo.json"


def run(args, code=0):
    r = subprocess.run([SAMS, *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == code, f"sams {' '.join(args)}: exit {r.returncode}, expected {code}\n{r.stdout}{r.stderr}"
    if code == 0:
        assert r.stderr == "", f"unexpected stderr: {r.stderr!r}"
    return r


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def simulate(v, w, table=None):
    args = ["simulate", "--vehicle", DEMO, "--v", str(v), "--w", str(w)]
    if table:
        args += ["--table", table]
    out = run(args).stdout
    assert out.endswith("\n") and out.count("\n") == 1, "one line"
    doc = json.loads(out)
    assert list(doc) == ["stop", "table", "bm"], list(doc)
    assert len(doc["stop"]) == 2 and len(doc["bm"]) == 2
    is_f32_text = lambda x: float("%.9g" % f32(x)) == x  # the %.9g text of a float32
    assert all(is_f32_text(x) for row in doc["table"] for x in row), "table entries are float32"
    assert all(is_f32_text(x) for x in doc["bm"]), "bm is float32"
    return doc


def zone_box(table, v, w):
    """s and alpha of `sams zone` for the point box with this table and latency 0."""
    with open(DEMO) as f:
        veh = json.load(f)
    cfg = {"shape": veh["shape"], "braking": table, "latency": 0.0}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(cfg, f)
    try:
        doc = json.loads(run(["zone", "--config", f.name, "--v", f"{v}:{v}", "--w", f"{w}:{w}"]).stdout)
    finally:
        os.unlink(f.name)
    return doc["s"], doc["alpha"]


def check_demo():
    # Straight: s = m v^2 / (2 sum c) = 80 v^2 / 480; default table at v_max / 2 and v_max.
    doc = simulate(2.0, 0)
    assert math.isclose(doc["stop"][0], 80 * 4 / 480, rel_tol=1e-12), doc
    assert doc["stop"][1] == 0
    assert [v for v, _ in doc["table"]] == [1.25, 2.5]
    for v, s in doc["table"]:
        assert f32(s) >= 80 * v * v / 480 and f32(s) < 80 * v * v / 480 * (1 + 2e-7), "s rounded up to float32"
    # Curved, both directions: BM lies in the zone's braking box (the same float32 core), and
    # the simulated stop of this vehicle does not exceed it (BM-3 holds for the demo layout).
    for v, w in ((2.0, 0.5), (2.0, -0.5), (0, 3), (1, -2)):
        doc = simulate(v, w)
        s_box, a_box = zone_box(doc["table"], v, w)
        assert s_box[0] <= doc["bm"][0] <= s_box[1] and a_box[0] <= doc["bm"][1] <= a_box[1], (doc, s_box, a_box)
        assert abs(doc["stop"][0]) <= abs(doc["bm"][0]) and abs(doc["stop"][1]) <= abs(doc["bm"][1]), doc
        assert math.copysign(1, doc["stop"][1]) == math.copysign(1, w)


def check_table():
    doc = simulate(0, -1, "0.5,1,2,2.5")
    assert [v for v, _ in doc["table"]] == [0.5, 1, 2, 2.5]
    assert doc["stop"][0] == 0 and doc["bm"][0] == 0 and doc["stop"][1] < 0


def error(args, status, vehicle=None):
    path = None
    if vehicle is not None:
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            f.write(vehicle)
            path = f.name
        args = [a if a != "@" else path for a in args]
    try:
        r = run(["simulate", *args], 2)
    finally:
        if path:
            os.unlink(path)
    doc = json.loads(r.stdout)
    assert doc["status"] == status, (args, doc)
    assert r.stderr.count("\n") == 1 and r.stderr.strip() == doc["message"], r.stderr


def check_errors():
    base = ["--vehicle", DEMO, "--v", "1", "--w", "0"]
    error(["--v", "1", "--w", "0"], "option_missing")
    error(["--vehicle", "no_such_file.json", "--v", "1", "--w", "0"], "config_file_unreadable")
    error(["--vehicle", DEMO, "--v", "x", "--w", "0"], "argument_invalid")
    error(["--vehicle", DEMO, "--v", "1e39", "--w", "0"], "argument_not_float32")
    error(["--vehicle", DEMO, "--v", "4", "--w", "0"], "speed_beyond_braking_table")
    error(base + ["--table", "2,1"], "braking_speeds_not_increasing")
    error(base + ["--table", "0,1"], "braking_speed_not_positive")
    error(base + ["--table", "1,,2"], "argument_invalid")
    error(base + ["--table", ",".join(str(0.1 * (k + 1)) for k in range(17))], "braking_table_too_large")
    error(base + ["--v", "2"], "option_repeated")
    shape = '"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]]'
    error(["--vehicle", "@", "--v", "1", "--w", "0"], "config_field_unknown",
          '{' + shape + ', "mass": 80, "v_max": 2.5, "latency": 0.1, "brakes": [{"at": [0, 0], "kind": "coulomb", "c": 1}]}')
    error(["--vehicle", "@", "--v", "1", "--w", "0"], "vehicle_never_stops",
          '{' + shape + ', "mass": 80, "v_max": 2.5, "brakes": [{"at": [0, 0.25], "kind": "viscous", "c": 20}]}')
    error(["--vehicle", "@", "--v", "1", "--w", "0"], "brake_kind_unknown",
          '{' + shape + ', "mass": 80, "v_max": 2.5, "brakes": [{"at": [0, 0.25], "kind": "disc", "c": 20}]}')


def check_zone_physics():
    """A zone vehicle file with physics (the demo footprint and table, the demo AGV's brakes) brakes as
    the simulator file of the same vehicle: v_max is the table's last speed (2.5, as sim_demo.json),
    the same measured table and BM; the stops agree to the rounding of the default inertia and
    centroid to float32 (the zone file's explicit moments)."""
    zone_file = "cli/testdata/physics_demo.json"
    for v, w in ((2.0, 0), (1.0, 0.5), (0, 1.0), (-1.5, -0.3)):
        args = ["--v", str(v), "--w", str(w)]
        a = json.loads(run(["simulate", "--vehicle", zone_file, *args]).stdout)
        b = json.loads(run(["simulate", "--vehicle", DEMO, *args]).stdout)
        assert a["table"] == b["table"] and a["bm"] == b["bm"], (a, b)
        for x, y in zip(a["stop"], b["stop"]):
            assert math.isclose(x, y, rel_tol=1e-6, abs_tol=1e-12), (v, w, a, b)
        if w == 0:
            assert a["stop"] == b["stop"], (a, b)  # straight braking: J plays no part
    # A zone file without physics has nothing to brake: the demo's file with its physics removed.
    with tempfile.TemporaryDirectory() as tmp:
        plain = json.load(open("scenes/demo.json"))
        plain.pop("physics")
        path = os.path.join(tmp, "no_physics.json")
        with open(path, "w") as f:
            json.dump(plain, f)
        error(["--vehicle", path, "--v", "1", "--w", "0"], "config_field_missing")
    error(["--vehicle", "cli/testdata/physics_viscous.json", "--v", "1", "--w", "0"], "physics_brake_viscous")
    error(["--vehicle", "cli/testdata/physics_kind_unknown.json", "--v", "1", "--w", "0"], "config_brake_kind_unknown")


def check_help():
    out = run(["simulate", "--help"]).stdout
    assert out.startswith("usage: sams simulate --vehicle FILE --v V --w W [--table V1,V2,...]"), out
    assert "simulate" in run(["--help"]).stdout


CHECKS = {"simulate_demo": check_demo, "simulate_table": check_table, "simulate_errors": check_errors,
          "simulate_help": check_help, "simulate_zone_physics": check_zone_physics}

if __name__ == "__main__":
    CHECKS[sys.argv[2]]()
    print(f"{sys.argv[2]}: ok")
