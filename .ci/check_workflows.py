#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The GitHub workflows (.github/workflows/*.yml) pass the offline linter action-validator
(npm @action-validator/cli, installed by scripts/deps.sh), and the linter rejects a broken copy
(so a pass means something). nightly.yml's ClusterFuzzLite matrix lists exactly the targets of
fuzz/targets.txt, and each shard matrix lists 1..N for the N its --shard/SAMS_SHARD names.

Without action-validator: exit 77 (ctest: skipped), but fail when CI=true, where deps.sh must
have installed it."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WORKFLOWS = ROOT / ".github" / "workflows"
EXPECTED = ["ci.yml", "nightly.yml", "cflite_pr.yml"]


def lint(validator: str, path: Path) -> subprocess.CompletedProcess:
    return subprocess.run([validator, str(path)], capture_output=True, text=True, timeout=120)


def main() -> int:
    validator = shutil.which("action-validator")
    if not validator:
        msg = ("action-validator not found: scripts/deps.sh installs it (npm install -g @action-validator/cli, "
               "npm from Debian's npm package)")
        if os.environ.get("CI", "").lower() == "true":
            print(f"FAIL: {msg}")
            return 1
        print(f"SKIP: {msg}")
        return 77
    failures = []
    files = sorted(WORKFLOWS.glob("*.yml"))
    missing = [f for f in EXPECTED if not (WORKFLOWS / f).exists()]
    if missing:
        failures.append(f"missing workflows: {', '.join(missing)}")
    for f in files:
        r = lint(validator, f)
        print(f"action-validator {f.relative_to(ROOT)}: exit {r.returncode}")
        if r.returncode != 0:
            failures.append(f"{f.name}: {(r.stdout + r.stderr)[-3000:]}")
    # The linter must be able to fail: a misspelt required key in a copy of ci.yml.
    with tempfile.TemporaryDirectory() as tmp:
        broken = Path(tmp) / "broken.yml"
        broken.write_text((WORKFLOWS / "ci.yml").read_text().replace("runs-on:", "runs-onn:", 1))
        if lint(validator, broken).returncode == 0:
            failures.append("action-validator accepted a workflow with 'runs-onn:'")
        else:
            print("action-validator rejects a broken copy of ci.yml: yes")
    nightly = (WORKFLOWS / "nightly.yml").read_text()
    targets = [line.split("#", 1)[0].split()[0] for line in (ROOT / "fuzz" / "targets.txt").read_text().splitlines()
               if line.split("#", 1)[0].strip()]
    m = re.search(r"^\s+target: \[([^\]]*)\]", nightly, re.M)
    listed = [t.strip() for t in m.group(1).split(",")] if m else []
    if listed != targets:
        failures.append(f"nightly.yml's ClusterFuzzLite matrix {listed} is not fuzz/targets.txt's {targets}")
    n = int(re.search(r"^\s+SHARDS: (\d+)", nightly, re.M).group(1))
    for shards in re.findall(r"^\s+shard: \[([^\]]*)\]", nightly, re.M):
        if [int(s) for s in shards.split(",")] != list(range(1, n + 1)):
            failures.append(f"a shard matrix [{shards}] is not 1..{n}")
    for of in re.findall(r"(?:--shard \$\{\{ matrix.shard \}\}/|SAMS_SHARD: \$\{\{ matrix.shard \}\}/|-of-)(\d+)", nightly):
        if int(of) != n:
            failures.append(f"nightly.yml names {of} shards where SHARDS is {n}")
    for f in failures:
        print(f"FAIL: {f}")
    if not failures:
        print(f"{len(files)} workflows pass action-validator; the fuzz matrix is fuzz/targets.txt; shards 1..{n}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
