#!/usr/bin/env python3
"""Positive checks of `sams compare` and `sams replay`: `check_replay.py SAMS CHECK [FILE]`, run
from the repository root. Checks: compare_demo, compare_help, replay_help, replay_property,
replay_property_out_of_domain, replay_property_physics, replay_reference_input, replay_fuzz_record, replay_break_hook,
replay_hook_unknown, replay_file (FILE: a kept counterexample, must pass every check)."""
import json
import os
import subprocess
import sys

SAMS = sys.argv[1]
DATA = "cli/testdata/replay"
CHECK_IDS = ["domain", "IN-1", "OVF-1", "DET-1", "BM-1", "BM-2", "SZ-1", "SZ-2", "SZ-3", "SC-1", "HULL",
             "NUM-1", "NUM-2"]


def run(args, code, env_extra=None):
    env = dict(os.environ)
    env.pop("SAMS_REPLAY_BREAK", None)
    env.update(env_extra or {})
    r = subprocess.run([SAMS, *args], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == code, f"sams {' '.join(args)}: exit {r.returncode}, expected {code}\n{r.stdout[:3000]}\n{r.stderr}"
    assert r.stdout.endswith("\n") and r.stdout.count("\n") == 1, "one line of JSON on stdout"
    return json.loads(r.stdout), r.stderr


def replay(path, code=0, env_extra=None):
    doc, err = run(["replay", path], code, env_extra)
    assert doc["file"] == path
    ids = [c["id"] for c in doc["checks"]]
    assert ids == CHECK_IDS, ids
    for c in doc["checks"]:
        assert c["verdict"] in ("pass", "fail", "not-run"), c
        assert isinstance(c["detail"], str) and c["detail"], c
    failing = [c["id"] for c in doc["checks"] if c["verdict"] == "fail"]
    assert doc["failing"] == failing
    lines = [l for l in err.split("\n") if l]
    assert len(lines) == len(failing), f"one stderr line per failing check: {lines}"
    for line, cid in zip(lines, failing):
        assert f" {cid} fails: " in line, line
    return doc


def verdicts(doc):
    return {c["id"]: c["verdict"] for c in doc["checks"]}


def check_compare_demo():
    doc, err = run(["compare", "--config", "scenes/demo.json", "--v", "1.9:2.1", "--w", "-0.1:0.1"], 0)
    assert err == ""
    assert doc["status"] == doc["reference_status"] == "safe" and doc["compared"] is True
    assert doc["num1_holds"] is True and doc["num2"]["holds"] is True
    assert set(doc["outputs"]) == {"s_min", "s_max", "alpha_min", "alpha_max", "q"}
    assert all(0 <= o["error"] <= 1 for o in doc["outputs"].values())
    assert len(doc["scan"]) == 540 and all(e <= 1 for e in doc["scan"])
    assert len(doc["points"]) == 4 + 4 * 4 * 9 and all(len(p) == 2 for p in doc["points"])
    assert 0 <= doc["worst"]["error"] <= 1 and doc["worst"]["name"] != "none"


def check_compare_help():
    r = subprocess.run([SAMS, "compare", "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.startswith("usage: sams compare"), r.stdout


def check_replay_help():
    r = subprocess.run([SAMS, "replay", "--help"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.startswith("usage: sams replay"), r.stdout
    assert "SAMS_REPLAY_BREAK" in r.stdout


def check_replay_property():
    doc = replay(f"{DATA}/property_sz2_demo_curve.json")
    assert doc["format"] == "property" and doc["requirement"] == "SZ-2" and doc["requirement_rechecked"]
    assert doc["status"] == "safe" and doc["domain"]["verdict"] == "inside"
    assert all(v == "pass" for v in verdicts(doc).values()), verdicts(doc)


def check_replay_property_physics():
    """A kept case of a vehicle with physics (the demo AGV's) replays: every check passes on BM*."""
    doc = replay(f"{DATA}/property_sz2_demo_physics.json")
    assert doc["format"] == "property" and doc["status"] == "safe", doc
    assert all(v == "pass" for v in verdicts(doc).values()), verdicts(doc)
    # The same vehicle and box without physics (property_sz2_demo_curve.json) is judged on another
    # braking box: the physics was read, not dropped.
    plain = replay(f"{DATA}/property_sz2_demo_curve.json")
    worst = lambda d: {c["id"]: c.get("worst") for c in d["checks"]}
    assert worst(doc)["SZ-2"] != worst(plain)["SZ-2"] and worst(doc)["BM-1"] != worst(plain)["BM-1"], worst(doc)


def check_replay_property_out_of_domain():
    for name, status in (("property_in1_latency_nan", "value_not_finite"),
                         ("property_in1_shape_65", "shape_too_large")):
        doc = replay(f"{DATA}/{name}.json")
        assert doc["status"] == status and doc["domain"]["verdict"] == "outside", doc
        v = verdicts(doc)
        assert v["IN-1"] == v["OVF-1"] == v["DET-1"] == v["NUM-1"] == "pass", v
        assert v["SZ-2"] == "not-run" and doc["failing"] == []


def check_replay_reference_input():
    doc = replay(f"{DATA}/reference_input_demo_spin.json")
    assert doc["format"] == "reference_input" and doc["name"] == "demo/spin" and doc["status"] == "safe"
    assert doc["failing"] == []


def fuzz_record():
    for path in ("corpus/zone_diff/demo_curve", "corpus/braking/demo_curve"):
        if os.path.exists(path):
            return path
    raise AssertionError("no zone record in corpus/zone_diff/ or corpus/braking/")


def check_replay_fuzz_record():
    doc = replay(fuzz_record())
    assert doc["format"] == "fuzz_zone_record" and doc["bytes"] == 690 and doc["status"] == "safe"
    assert doc["failing"] == []


def check_replay_break_hook():
    """The round trip: the same cases pass, and fail with q halved, naming SZ-2 or NUM-1."""
    for path in (f"{DATA}/property_sz2_demo_curve.json", fuzz_record()):
        good = replay(path, 0)
        assert good["failing"] == [] and "test_hook" not in good
        bad = replay(path, 1, {"SAMS_REPLAY_BREAK": "q_half"})
        assert bad["test_hook"] == "q_half"
        assert "SZ-2" in bad["failing"] or "NUM-1" in bad["failing"], bad["failing"]
        # The hook breaks the zone the oracles see, not the core: the core-only checks still pass.
        assert all(verdicts(bad)[i] == "pass" for i in ("IN-1", "OVF-1", "DET-1", "BM-1", "BM-2", "HULL"))


def check_replay_hook_unknown():
    r = subprocess.run([SAMS, "replay", f"{DATA}/property_sz2_demo_curve.json"], capture_output=True, text=True,
                       timeout=60, env={**os.environ, "SAMS_REPLAY_BREAK": "q_quarter"})
    assert r.returncode == 2 and json.loads(r.stdout)["status"] == "argument_invalid", r.stdout


def check_replay_file():
    doc = replay(sys.argv[3], 0)
    assert doc["failing"] == []


if __name__ == "__main__":
    globals()["check_" + sys.argv[2]]()
    print("ok", sys.argv[2])
