#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The bundle can be checked (issue 18): two `evidence.py --quick` runs of the same commit, tier and
seed write evidence.json files that are equal once the times and durations are masked
(bundle_manifest.TIME_KEY) and the bundle's folder is named <bundle>; `sha256sum -c SHA256SUMS` passes in each bundle and fails after one
byte of a file is changed; report.pdf (headless Chromium) holds the requirement table: pdftotext
finds its heading and every requirement ID, and the hazard table's heading."""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "reports"))
sys.path.insert(0, str(ROOT / "cmake"))
import bundle_manifest  # noqa: E402
import req_marks  # noqa: E402


def bundle(build: Path, out: Path) -> dict:
    r = subprocess.run([sys.executable, str(ROOT / "reports" / "evidence.py"), "--quick", "--seed", "20261212",
                        "--out", str(out), "--build", str(build)], capture_output=True, text=True, timeout=900)
    assert (out / "evidence.json").exists(), f"no bundle: {r.stdout[-1500:]} {r.stderr[-1500:]}"
    # The bundle's own folder (in the export command line) is chosen per run, like its time.
    return json.loads((out / "evidence.json").read_text().replace(str(out), "<bundle>"))


def diff(a, b, path="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        return [d for k in sorted(set(a) | set(b)) for d in diff(a.get(k), b.get(k), f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in diff(x, y, f"{path}[{i}]")]
    return [] if a == b else [f"{path}: {str(a)[:120]} != {str(b)[:120]}"]


def main() -> int:
    build = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build"
    tmp = Path(tempfile.mkdtemp(prefix="sams-bundle-"))
    one, two = tmp / "one", tmp / "two"
    a, b = bundle(build, one), bundle(build, two)
    differences = diff(bundle_manifest.mask_times(a), bundle_manifest.mask_times(b))
    assert not differences, "two runs with the same seed differ beyond times:\n" + "\n".join(differences[:40])
    for out in (one, two):
        r = subprocess.run(["sha256sum", "--quiet", "-c", bundle_manifest.MANIFEST], cwd=out, capture_output=True, text=True)
        assert r.returncode == 0, f"sha256sum -c fails in {out}: {r.stdout[-800:]} {r.stderr[-800:]}"
    listed = len((one / bundle_manifest.MANIFEST).read_text().splitlines())
    files = sum(1 for p in one.rglob("*") if p.is_file()) - 1
    assert listed == files, f"SHA256SUMS lists {listed} files, the bundle has {files}"
    victim = one / "evidence.json"
    victim.write_bytes(victim.read_bytes().replace(b"pass", b"fail", 1))
    r = subprocess.run(["sha256sum", "--quiet", "-c", bundle_manifest.MANIFEST], cwd=one, capture_output=True, text=True)
    assert r.returncode != 0, "sha256sum -c passes after evidence.json was changed"
    pdf = a.get("pdf") or {}
    if pdf.get("file"):
        assert shutil.which("pdftotext"), "pdftotext missing (poppler-utils, scripts/deps.sh)"
        # Reading order, whitespace joined: a table header wrapped over two lines is still its words.
        text = " ".join(subprocess.run(["pdftotext", str(two / "report.pdf"), "-"], capture_output=True,
                                       text=True, timeout=120).stdout.split())
        ids = [rid for rid, _ in req_marks.requirements(ROOT)]
        missing = [w for w in ["Requirements", "what was checked", "verdict", "what happens", *ids] if w not in text]
        assert not missing, f"report.pdf lacks {missing}"
        print(f"report.pdf: {len(text)} characters, requirement table and all {len(ids)} IDs present")
    elif bundle_manifest.chromium_binary():
        raise AssertionError(f"chromium is installed but no PDF was written: {pdf}")
    else:
        print(f"report.pdf skipped: {pdf.get('skipped')}")
    print(f"two bundles equal but for {sum(1 for _ in json.dumps(bundle_manifest.mask_times(a)).split('<masked>')) - 1} "
          f"masked time fields; SHA256SUMS of {listed} files verifies and catches a changed byte")
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
