# SPDX-License-Identifier: MIT
"""Copies of the repository: the snapshot a run takes and each job's source copy, kept in sync
file by file (only files whose bytes differ are written, so timestamps and builds stay)."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

SKIP_TOP = {".git", "reports/out"}


def _skip(rel: str) -> bool:
    top = rel.split("/", 1)[0]
    if top.startswith("build"):
        return True
    if rel in SKIP_TOP or any(rel.startswith(s + "/") for s in SKIP_TOP):
        return True
    if rel.startswith("reports/mutation/") and not rel.endswith((".py", ".txt", ".json")):
        return True
    if rel in ("reports/mutation/results.jsonl",) or rel.endswith(".pyc") or "/__pycache__" in rel:
        return True
    return False


def _files(root: Path, base: Path):
    """The files under base (paths relative to root) that a copy holds."""
    for dirpath, dirnames, filenames in os.walk(base):
        rel_dir = os.path.relpath(dirpath, root)
        rel_dir = "" if rel_dir == "." else rel_dir
        dirnames[:] = [d for d in dirnames if not _skip(os.path.join(rel_dir, d) if rel_dir else d)]
        for fn in filenames:
            rel = os.path.join(rel_dir, fn) if rel_dir else fn
            if not _skip(rel):
                yield rel


def sync_tree(src_root: Path, dst_root: Path, sub: str = "", keep=()) -> int:
    """Makes dst_root/sub a copy of src_root/sub; copies only files whose bytes differ (so their
    timestamps, and the build, stay), deletes files that are not in the source. Returns changes."""
    changes = 0
    wanted = set()
    for rel in _files(src_root, src_root / sub if sub else src_root):
        wanted.add(rel)
        if rel in keep:
            continue
        s = src_root / rel
        d = dst_root / rel
        try:
            data = s.read_bytes()
        except OSError:
            continue
        if d.exists() and d.read_bytes() == data:
            continue
        d.parent.mkdir(parents=True, exist_ok=True)
        d.write_bytes(data)
        shutil.copymode(s, d)
        changes += 1
    dbase = dst_root / sub if sub else dst_root
    if dbase.exists():
        for rel in _files(dst_root, dbase):
            if rel not in wanted:
                (dst_root / rel).unlink()
                changes += 1
    return changes
