# SPDX-License-Identifier: MIT
"""A bundle that can be checked (issue 18): SHA256SUMS of every file, written last, verifiable
with `sha256sum -c SHA256SUMS` inside the bundle; the fields of evidence.json that are times and
durations (masked when two runs are compared for reproducibility); the PDF of the page."""
from __future__ import annotations

import hashlib
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

MANIFEST = "SHA256SUMS"
# Keys whose values are times, durations or speeds: they differ between two runs of the same
# commit, tier and seed. Everything else must be equal (reports/tests/bundle_test.py).
TIME_KEY = re.compile(r"^(stamp|elapsed_s|started|finished|date|seconds|duration)$|_(us|ms|seconds|per_s)$")


def mask_times(value, key: str = ""):
    """A copy of an evidence.json value with every time or duration replaced by "<masked>"."""
    if TIME_KEY.search(key):
        return "<masked>"
    if isinstance(value, dict):
        return {k: mask_times(v, k) for k, v in value.items()}
    if isinstance(value, list):
        return [mask_times(v, key) for v in value]
    return value


def write_manifest(out: Path) -> int:
    """SHA256SUMS of every file of the bundle (sorted, relative paths, sha256sum's format);
    returns the number of files. Call it after the last file is written."""
    lines = []
    for f in sorted(p for p in out.rglob("*") if p.is_file() and p.name != MANIFEST):
        lines.append(f"{hashlib.sha256(f.read_bytes()).hexdigest()}  {f.relative_to(out).as_posix()}")
    (out / MANIFEST).write_text("\n".join(lines) + "\n")
    return len(lines)


def chromium_binary() -> str | None:
    return next((c for c in ("chromium", "chromium-browser", "google-chrome") if shutil.which(c)), None)


def print_pdf(out: Path) -> dict:
    """report.pdf beside index.html (headless Chromium --print-to-pdf), or why it is missing."""
    exe = chromium_binary()
    if not exe:
        return {"file": None, "skipped": "chromium is not installed (scripts/deps.sh installs it)"}
    profile = tempfile.mkdtemp(prefix="sams-pdf-")
    pdf = out / "report.pdf"
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", f"--user-data-dir={profile}", "--no-pdf-header-footer",
           f"--print-to-pdf={pdf}", (out / "index.html").resolve().as_uri()]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    except subprocess.TimeoutExpired:
        return {"file": None, "skipped": "chromium timed out printing the page"}
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if not pdf.exists() or pdf.stat().st_size == 0:
        return {"file": None, "skipped": f"chromium wrote no PDF: {(r.stderr or '')[-300:]}"}
    return {"file": pdf.name}
