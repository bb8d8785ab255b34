#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Requirement marks -> ctest labels -> the traceability matrix (requirement -> tests).

A test says which SPEC §4 requirements it gives evidence for by a mark in its source:
  // REQ: SC-1 NUM-1        directly above a TEST / TEST_F / TEST_P / TYPED_TEST / RC_GTEST_PROP
                             (comment lines may stand between the mark and the test)
  // REQ-FILE: DET-1        anywhere in a file: every test of the file
  // REQ: none              evidence for no §4 requirement (an interface check, e.g. --help);
                             listed by `check`, never counted for a requirement
Tests added with add_test carry `REQ:<ID>` labels directly (cmake/Traceability.cmake), computed
here from the marks of the source they run where there is one (a property group, a fuzz target).

Commands (standard library only; run by CMake at configure time and by ctest):
  gtest-script TARGET OUT LABELS SOURCE...  write the ctest include script that labels TARGET's
                                             discovered tests (LABELS: the existing ones, ','-separated)
  labels SOURCE...                           print the union of the sources' marks as a CMake list
  case-labels NAME SOURCE...                 the labels of the property a kept case NAME is named
                                             after (<Suite>_<name>[_<anything>])
  check BUILD [SOURCE...]                    traceability_complete: fail on a test without a REQ
                                             label, an unknown ID, a requirement without a test
  matrix BUILD                               print {requirement: [test, ...]} as JSON
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Requirements without any test yet, built by other issues: reported as a stated gap, not a failure.
NO_TEST_YET: dict[str, str] = {}  # every requirement has a test (TGT-1: issue 17, COV-1: issue 18)
NONE = "none"
ID_RE = re.compile(r"^[A-Z]+-[0-9]+$")
MARK_RE = re.compile(r"^\s*//\s*REQ(-FILE)?:(.*)$")
TEST_RE = re.compile(r"^\s*(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P|RC_GTEST_PROP|RC_GTEST_FIXTURE_PROP)"
                     r"\(\s*(\w+)\s*,\s*(\w+)")
# The source files whose tests must carry marks (check's default).
MARKED_SOURCES = ["tests/*.cpp", "reference/tests/*.cpp", "properties/*_props.cpp"]


def requirements(root: Path = ROOT) -> list[tuple[str, str]]:
    """(ID, text) of every requirement: the rows `| ID | text | ... |` of docs/requirements.md §4."""
    text = (root / "docs" / "requirements.md").read_text()
    m = re.search(r"^#+\s*§?4\b.*?$(.*?)(?=^#+\s|\Z)", text, re.M | re.S)
    rows = []
    for line in (m.group(1) if m else text).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.lstrip().startswith("|") else []
        if cells and ID_RE.match(cells[0]):
            rows.append((cells[0], cells[1] if len(cells) > 1 else ""))
    if not rows:
        raise SystemExit(f"req_marks: no requirement rows in §4 of {root / 'docs' / 'requirements.md'}")
    return rows


class MarkError(Exception):
    pass


def parse_ids(text: str, where: str) -> list[str]:
    ids = [t for t in re.split(r"[\s,]+", text.strip()) if t]
    if not ids:
        raise MarkError(f"{where}: empty mark")
    bad = [t for t in ids if not (ID_RE.match(t) or t == NONE)]
    if bad:
        raise MarkError(f"{where}: not a requirement ID: {' '.join(bad)}")
    if NONE in ids and len(ids) > 1:
        raise MarkError(f"{where}: 'none' stands alone")
    return ids


def scan(path: Path) -> tuple[list[str], list[dict]]:
    """(file marks, tests): each test {suite, name, kind, ids (own marks only), line}."""
    file_ids: list[str] = []
    tests: list[dict] = []
    pending: list[str] = []
    for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        where = f"{path}:{n}"
        m = MARK_RE.match(line)
        if m:
            ids = parse_ids(m.group(2), where)
            if m.group(1):
                file_ids += ids
            else:
                pending += ids
            continue
        t = TEST_RE.match(line)
        if t:
            tests.append({"kind": t.group(1), "suite": t.group(2), "name": t.group(3), "ids": pending,
                          "where": where})
            pending = []
        elif line.strip() and not line.lstrip().startswith("//"):
            if pending:
                raise MarkError(f"{where}: a REQ mark must stand directly above a test")
    return file_ids, tests


def marks(sources) -> dict[str, list[str]]:
    """'Suite.Name' -> its requirement IDs (file marks included); [] for an unmarked test."""
    out: dict[str, list[str]] = {}
    for src in sources:
        file_ids, tests = scan(Path(src))
        for t in tests:
            ids = list(dict.fromkeys(t["ids"] + file_ids))
            if NONE in ids and len(ids) > 1:
                ids.remove(NONE)
            out[f"{t['suite']}.{t['name']}"] = ids
    return out


def as_labels(ids) -> str:
    return ";".join(f"REQ:{i}" for i in ids)


def union(sources) -> list[str]:
    ids: dict[str, None] = {}
    for src in sources:
        file_ids, tests = scan(Path(src))
        for i in file_ids + [i for t in tests for i in t["ids"]]:
            ids[i] = None
    return [i for i in ids if i != NONE] or ([NONE] if NONE in ids else [])


def cmake_quote(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"').replace("$", "\\$") + '"'


def gtest_script(target: str, out: Path, labels: str, sources) -> None:
    """The TEST_INCLUDE_FILES script run after gtest_discover_tests' own: it gives each discovered
    test of TARGET its existing labels plus the REQ labels of its mark. Discovered names are
    Suite.Name, Prefix/Suite.Name/Param (TEST_P), Suite/N.Name (TYPED_TEST) and
    Prefix/Suite/N.Name (TYPED_TEST_P)."""
    table = marks(sources)
    var = f"_sams_req_{target}"
    labels = labels.replace(",", ";")
    lines = [f"# Generated by cmake/req_marks.py from {', '.join(Path(s).name for s in sources)}: "
             f"the REQ labels of {target}'s tests.",
             f"set({var}_labels {cmake_quote(labels)})"]
    for key, ids in sorted(table.items()):
        if ids:
            lines.append(f"set({cmake_quote(var + '.' + key)} {cmake_quote(as_labels(ids))})")
    lines += [
        f"foreach(_sams_test IN LISTS {target}_TESTS)",
        "  set(_sams_key \"${_sams_test}\")",
        "  string(REGEX REPLACE \"^[^/.]+/([^/.]+\\\\.[^/]+)/.*$\" \"\\\\1\" _sams_key \"${_sams_key}\")",
        "  string(REGEX REPLACE \"^[^/.]+/([^/.]+)/[0-9]+\\\\.(.+)$\" \"\\\\1.\\\\2\" _sams_key \"${_sams_key}\")",
        "  string(REGEX REPLACE \"^([^/.]+)/[0-9]+\\\\.(.+)$\" \"\\\\1.\\\\2\" _sams_key \"${_sams_key}\")",
        f"  if(DEFINED \"{var}.${{_sams_key}}\")",
        f"    set_tests_properties(\"${{_sams_test}}\" PROPERTIES LABELS \"${{{var}_labels}};${{{var}.${{_sams_key}}}}\")",
        "  endif()",
        "endforeach()",
    ]
    out.write_text("\n".join(lines) + "\n")


def case_labels(name: str, sources) -> list[str]:
    """A kept property case is named <Suite>_<property>[_<what>]: the marks of that property."""
    table = marks(sources)
    for key in sorted(table, key=len, reverse=True):
        suite, prop = key.split(".", 1)
        if name == f"{suite}_{prop}" or name.startswith(f"{suite}_{prop}_"):
            return table[key]
    raise MarkError(f"kept case {name}: no property {name.split('_')[0]}.* of that name in the sources")


# ----- the build's tests --------------------------------------------------------------------------

def ctest_tests(build: Path) -> list[dict]:
    """Every test of the build (ctest --show-only=json-v1): {name, labels}."""
    r = subprocess.run(["ctest", "--test-dir", str(build), "--show-only=json-v1"], capture_output=True, text=True,
                       timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"ctest --show-only failed: {r.stderr[-2000:]}")
    tests = []
    for t in json.loads(r.stdout).get("tests", []):
        labels = next((p["value"] for p in t.get("properties", []) if p.get("name") == "LABELS"), [])
        tests.append({"name": t["name"], "labels": labels})
    return tests


def req_ids(labels) -> list[str]:
    return [lb[4:] for lb in labels if lb.startswith("REQ:")]


def matrix(tests, ids) -> dict[str, list[str]]:
    """requirement -> its tests, in the order of `ids`."""
    m = {i: [] for i in ids}
    for t in tests:
        for i in req_ids(t["labels"]):
            if i in m:
                m[i].append(t["name"])
    return m


def check(build: Path, sources) -> int:
    known = [i for i, _ in requirements()]
    problems = []
    for src in sources:
        try:
            for key, ids in marks([src]).items():
                if not ids:
                    problems.append(f"unmarked test {key} in {src}")
                problems += [f"{src}: {key} names unknown requirement {i}" for i in ids
                             if i != NONE and i not in known]
        except MarkError as e:
            problems.append(str(e))
    tests = ctest_tests(build)
    for t in tests:
        if t["name"].endswith("_NOT_BUILT"):  # gtest_discover_tests' stand-in: its tests are unknown
            problems.append(f"{t['name'][:-len('_NOT_BUILT')]} is not built: its tests cannot be traced")
        elif not req_ids(t["labels"]):
            problems.append(f"test without a REQ label: {t['name']}")
    for t in tests:
        problems += [f"test {t['name']} names unknown requirement {i}" for i in req_ids(t["labels"])
                     if i != NONE and i not in known]
    m = matrix(tests, known)
    print(f"traceability: {len(tests)} tests, {len(known)} requirements")
    for i in known:
        if m[i]:
            print(f"  {i:6} {len(m[i])} tests")
        elif i in NO_TEST_YET:
            print(f"  {i:6} no test yet: {NO_TEST_YET[i]} (a stated gap)")
        else:
            print(f"  {i:6} NO TEST")
            problems.append(f"requirement {i} has no test")
    nothing = [t["name"] for t in tests if req_ids(t["labels"]) == [NONE]]
    if nothing:
        print(f"  {len(nothing)} tests give evidence for no §4 requirement (REQ:none): {', '.join(nothing)}")
    for p in problems:
        print(f"FAIL {p}")
    return 1 if problems else 0


def main(argv) -> int:
    cmd, args = argv[1], argv[2:]
    try:
        if cmd == "gtest-script":
            gtest_script(args[0], Path(args[1]), args[2], args[3:])
        elif cmd == "labels":
            print(as_labels(union(args)), end="")
        elif cmd == "case-labels":
            print(as_labels(case_labels(args[0], args[1:])), end="")
        elif cmd == "check":
            srcs = args[1:] or sorted(str(p) for g in MARKED_SOURCES for p in ROOT.glob(g))
            return check(Path(args[0]), srcs)
        elif cmd == "matrix":
            ids = [i for i, _ in requirements()]
            print(json.dumps(matrix(ctest_tests(Path(args[0])), ids), indent=1))
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except MarkError as e:
        print(f"req_marks: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
