#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Can the fuzz targets find bugs? Seeds one known bug at a time into a scratch copy of the
repository (git worktree of HEAD), rebuilds the relevant target with fuzz/build-libfuzzer.sh,
fuzzes it from its seed corpus alone (corpus/<target>/, not the findings) until the first crash
or the time limit, and replays that crash file with the ctest replay binary of the unmutated
core (build/bin/replay_<target>), which must pass. Writes reports/fuzz/time_to_find.json.

  fuzz/time_to_find.py [--minutes 10] [--only NAME[,NAME]] [--workdir /tmp/sams-ttf]

Needs build/bin/replay_<target> (cmake --build build --target replay_<target>) and clang.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# name, file, text, replacement, target, what the bug is (the kinds of issue 4's mutation sanity).
MUTATIONS = [
    ("q_A dropped", "core/include/sams/detail/safety_zone_impl.hpp",
     "radius->q = q_a + q_b + q_num;", "radius->q = q_b + q_num;", "zone_diff",
     "buffer radius without the arc-length part (SZ-2, NUM-2)"),
    ("0 candidate dropped from step 1*", "core/include/sams/detail/braking_model_impl.hpp",
     "    out[count++] = S(0);\n", "", "braking",
     "a box containing v = 0 or w = 0 no longer evaluates BM there (BM-2)"),
    ("cos for sin in T", "core/include/sams/detail/safety_zone_impl.hpp",
     "m.ty = length * sh;", "m.ty = length * ch;", "zone_diff",
     "translation of T(s, alpha) along (cos, cos) (SZ-1, SZ-2)"),
    ("tan(beta) for tan(beta/2)", "core/include/sams/detail/safety_zone_impl.hpp",
     "const S t = first.sin_half / first.cos_half;", "const S t = first.sin_a / first.cos_a;", "zone_diff",
     "tangent points too far out: a zone too large (SZ-1 tangent polygon)"),
    ("sector maximum rounded down", "core/include/sams/detail/sampling_impl.hpp",
     "  if (W(whole) < units) {\n    ++whole;\n  }\n", "", "sampling",
     "d_j truncated instead of rounded up (SC-1)"),
    ("s_j/v_j check removed", "core/include/sams/detail/vehicle_impl.hpp",
     "if (static_cast<W>(s) > W(kMaxCharacteristicTime) * static_cast<W>(v)) {", "if (false) {", "config_json",
     "a braking time above 1000 s accepted (IN-1)"),
    ("hull keeps collinear points", "core/include/sams/detail/convex_hull_impl.hpp",
     "while (k >= 2 && orientation_sign(h[k - 2], h[k - 1], p[i]) <= 0) {",
     "while (k >= 2 && orientation_sign(h[k - 2], h[k - 1], p[i]) < 0) {", "hull",
     "the lower chain keeps collinear points (hull: strictly convex, no duplicates)"),
]


def max_len(target: str) -> int:
    for line in (ROOT / "fuzz/targets.txt").read_text().splitlines():
        parts = line.split()
        if parts and not line.lstrip().startswith("#") and parts[0] == target:
            return int(parts[2])
    raise SystemExit(f"{target}: not in fuzz/targets.txt")


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, **kw)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--minutes", type=float, default=10.0, help="limit per mutation (default 10)")
    ap.add_argument("--only", default="", help="comma-separated mutation names (prefix match)")
    ap.add_argument("--workdir", default="/tmp/sams-ttf")
    ap.add_argument("--out", default=str(ROOT / "reports/fuzz/time_to_find.json"))
    args = ap.parse_args()
    chosen = [m for m in MUTATIONS
              if not args.only or any(m[0].startswith(p.strip()) for p in args.only.split(","))]
    work = Path(args.workdir)
    copy = work / "repo"
    if copy.exists():
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(copy)], check=False)
        shutil.rmtree(copy, ignore_errors=True)
    work.mkdir(parents=True, exist_ok=True)
    run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(copy), "HEAD"], stdout=subprocess.DEVNULL)
    commit = subprocess.check_output(["git", "-C", str(ROOT), "rev-parse", "HEAD"], text=True).strip()
    env = dict(os.environ, OUT=str(copy / "build-fuzz/bin"), OBJ=str(copy / "build-fuzz/obj"), JOBS="1")
    rows = []
    try:
        for name, rel, text, replacement, target, what in chosen:
            src = copy / rel
            original = src.read_text()
            if original.count(text) != 1:
                raise SystemExit(f"{name}: the text to mutate occurs {original.count(text)} times in {rel}")
            src.write_text(original.replace(text, replacement))
            row = {"mutation": name, "what": what, "file": rel, "target": target}
            try:
                t0 = time.monotonic()
                run(["nice", "-n", "5", str(copy / "fuzz/build-libfuzzer.sh"), target], env=env,
                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                row["build_seconds"] = round(time.monotonic() - t0, 1)
                seeds = work / f"corpus-{target}"
                shutil.rmtree(seeds, ignore_errors=True)
                shutil.copytree(ROOT / "corpus" / target, seeds)
                artifacts = work / f"artifacts-{target}"
                shutil.rmtree(artifacts, ignore_errors=True)
                artifacts.mkdir()
                cmd = [str(copy / "build-fuzz/bin" / target), f"-max_len={max_len(target)}",
                       f"-max_total_time={int(args.minutes * 60)}", f"-artifact_prefix={artifacts}/", "-seed=1"]
                if target == "config_json":
                    cmd.append(f"-dict={ROOT / 'fuzz/config_json.dict'}")
                cmd.append(str(seeds))
                t0 = time.monotonic()
                p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, errors="replace")
                row["seconds"] = round(time.monotonic() - t0, 1)
                crashes = sorted(artifacts.iterdir())
                finding = next((l for l in p.stderr.splitlines() if l.startswith("FINDING")), "")
                row["found"] = bool(crashes)
                row["finding"] = finding or next((l for l in p.stderr.splitlines() if "ERROR" in l), "")
                if crashes:
                    crash = crashes[0]
                    slug = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
                    kept = ROOT / "reports/fuzz/time_to_find" / f"{target}-{slug}-{crash.name}"
                    kept.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy(crash, kept)
                    row["crash_file"] = str(kept.relative_to(ROOT))
                    replay = subprocess.run([str(ROOT / "build/bin" / f"replay_{target}"), str(crash)],
                                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    row["replay_on_fixed_core"] = "pass" if replay.returncode == 0 else f"fail ({replay.returncode})"
            finally:
                src.write_text(original)
            rows.append(row)
            print(f"{name:36s} {target:12s} found={row.get('found')} in {row.get('seconds')} s; "
                  f"replay on the fixed core: {row.get('replay_on_fixed_core', '-')}; {row.get('finding', '')}",
                  flush=True)
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(copy)], check=False)
    out = {"commit": commit, "minutes_limit": args.minutes, "seed": 1, "mutations": rows,
           "command": "fuzz/time_to_find.py --minutes %g" % args.minutes}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    return 0 if all(r.get("found") and r.get("replay_on_fixed_core") == "pass" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
