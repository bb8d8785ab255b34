#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The catalogue's file list (mutation/project.py): every source file under core/include, core/src,
core/capi and core/text is mutated (CORE_FILES) or excluded with its reason (CORE_EXCLUDED), so a
new core file cannot be left out of the mutation score unnoticed; and both lists name only files
that exist."""
from __future__ import annotations

import sys
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent  # reports/mutation/
sys.path.insert(0, str(HERE))

from mutation.project import CORE_DIRS, CORE_EXCLUDED, CORE_FILES, CORE_SOURCE_SUFFIXES, PRINTING_FILES, REPO  # noqa: E402


def core_sources() -> set[str]:
    out = set()
    for d in CORE_DIRS:
        for p in (REPO / d).rglob("*"):
            if p.is_file() and p.name.endswith(CORE_SOURCE_SUFFIXES):
                out.add(p.relative_to(REPO).as_posix())
    return out


class Catalogue(unittest.TestCase):
    def test_every_core_file_is_mutated_or_excluded_with_a_reason(self):
        listed = set(CORE_FILES) | set(CORE_EXCLUDED)
        missing = sorted(core_sources() - listed)
        self.assertEqual(missing, [], "core files in neither CORE_FILES nor CORE_EXCLUDED (mutation/project.py)")

    def test_the_lists_name_existing_files_once(self):
        for f in list(CORE_FILES) + list(CORE_EXCLUDED) + list(PRINTING_FILES):
            self.assertTrue((REPO / f).is_file(), f"{f} is listed but does not exist")
        self.assertEqual(len(CORE_FILES), len(set(CORE_FILES)), "a file is twice in CORE_FILES")
        self.assertEqual(set(CORE_FILES) & set(CORE_EXCLUDED), set(), "mutated and excluded at once")
        self.assertLessEqual(set(PRINTING_FILES), set(CORE_FILES), "a printing file is run, so it is in CORE_FILES")

    def test_every_exclusion_has_a_reason(self):
        for f, why in CORE_EXCLUDED.items():
            self.assertGreater(len(why.split()), 3, f"{f}: the reason is missing")


if __name__ == "__main__":
    unittest.main()
