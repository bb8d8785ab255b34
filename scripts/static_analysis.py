#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Static analysis of core/ and judge/ (COV-1): clang-tidy 19 with the checked-in .clang-tidy and
cppcheck, on every translation unit of core/ (src/, capi/) and of the judge library (judge/*.cpp),
headers included (core/include/, judge/*.hpp). Flags come from the build's compile_commands.json.

Writes a JSON summary (findings per tool, each finding, every in-code suppression with its
reason) to --json and exits 1 when any tool reports a finding, a suppression has no reason, or a
tool is missing. `--plant` runs the same analysis on a scratch copy of the tree into which a
defect has been planted, to show that the analysis catches it (exit 1 is then the expected result).

  python3 scripts/static_analysis.py --build build [--json build/static-analysis.json]
"""
from __future__ import annotations

import argparse
import fnmatch
import concurrent.futures as cf
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# cppcheck's checks left out, with why (the clang-tidy selection and its reasons are in .clang-tidy):
CPPCHECK_DESELECTED = {
    "useStlAlgorithm": "a style suggestion (std::transform for a loop); the core's loops are bounded by buffer counts",
    "missingIncludeSystem": "the standard library's headers are not analysed, only the project's",
    "unmatchedSuppression": "a suppression is reported by the summary instead (suppression_list)",
}
# Files that the lead is rewriting while this analysis is added (issue 18): their findings are
# reported as `pending` (listed, counted, shown on the evidence page) and do not fail the test
# until the rewrite is merged. Remove an entry when its file is clean; an empty set is the goal.
PENDING_FILES: set[str] = set()  # files whose findings are listed but do not fail (none)
CLANG_TIDY = ["clang-tidy-19", "/usr/lib/llvm-19/bin/clang-tidy"]
# The analysed sources: production code and the judges that pass or fail a requirement. The
# analysis covers every file of these folders; a file left out would be a silent exclusion.
SOURCE_GLOBS = ["core/src/*.cpp", "core/capi/*.cpp", "judge/*.cpp"]
HEADER_GLOBS = ["core/include/sams/*.hpp", "core/include/sams/*.h", "core/include/sams/detail/*.hpp", "judge/*.hpp"]
TIDY_RE = re.compile(r"^(?P<file>/[^:]+):(?P<line>\d+):(?P<col>\d+): (?:warning|error): (?P<msg>.*?) \[(?P<check>[^\]]+)\]$")
# NOLINT(check): reason  /  NOLINTNEXTLINE(check): reason  /  cppcheck-suppress id ; reason
NOLINT_RE = re.compile(r"NOLINT(?:NEXTLINE|BEGIN)?\((?P<checks>[^)]*)\)(?P<rest>.*)")
CPPCHECK_SUPP_RE = re.compile(r"cppcheck-suppress\s+(?P<id>[\w\-\[\],]+)(?P<rest>.*)")


def tool(candidates: list[str]) -> str | None:
    for c in candidates:
        if shutil.which(c) or Path(c).exists():
            return c
    return None


def sources(root: Path) -> list[Path]:
    return sorted(p for g in SOURCE_GLOBS for p in root.glob(g))


def headers(root: Path) -> list[Path]:
    return sorted(p for g in HEADER_GLOBS for p in root.glob(g))


def compile_db(build: Path, root: Path, scratch: Path) -> Path:
    """The build's compile commands for the analysed files, one per file (the first: the plain
    library, not its sanitized copy), with paths moved to `root` when it is a planted copy."""
    entries = json.loads((build / "compile_commands.json").read_text())
    wanted = {str(p.relative_to(root)) for p in sources(root)}
    seen, keep = set(), []
    for e in entries:
        f = Path(e["file"])
        try:
            rel = str(f.relative_to(ROOT))
        except ValueError:
            continue
        if rel not in wanted or rel in seen or "sanitized" in e.get("command", e.get("output", "")):
            continue
        seen.add(rel)
        e = dict(e)
        if root != ROOT:
            for key in ("command", "file", "directory"):
                for d in ("core", "judge", "reference", "scenes"):  # the sources, not the build
                    if key in e:
                        e[key] = e[key].replace(f"{ROOT}/{d}/", f"{root}/{d}/")
        keep.append(e)
    missing = wanted - seen
    if missing:
        raise SystemExit(f"static analysis: no compile command for {sorted(missing)} in {build}/compile_commands.json")
    scratch.mkdir(parents=True, exist_ok=True)
    (scratch / "compile_commands.json").write_text(json.dumps(keep))
    return scratch


def run_clang_tidy(exe: str, db: Path, root: Path, files: list[Path], jobs: int) -> tuple[list[dict], str]:
    def one(f: Path) -> tuple[Path, int, str]:
        # The nearest .clang-tidy applies (the root's; judge/.clang-tidy inherits it).
        r = subprocess.run([exe, "-p", str(db), "--quiet", str(f)],
                           capture_output=True, text=True, cwd=root, timeout=1800)
        return f, r.returncode, r.stdout + r.stderr
    findings, log = {}, []
    with cf.ThreadPoolExecutor(max_workers=jobs) as pool:
        for f, rc, text in pool.map(one, files):
            log.append(text)
            # A crash or a compile error is a finding too: the file was not analysed.
            if "LLVM ERROR" in text or "rror while processing" in text or (rc != 0 and not any(
                    TIDY_RE.match(line) for line in text.splitlines())):
                findings[(str(f), 0, 0, "tool-error")] = {
                    "tool": "clang-tidy", "file": rel(str(f), root), "line": 0, "check": "tool-error",
                    "message": "clang-tidy did not analyse the file: " + " | ".join(text.strip().splitlines()[:3])[:400]}
            for line in text.splitlines():
                m = TIDY_RE.match(line)
                if m:
                    key = (m["file"], int(m["line"]), int(m["col"]), m["check"])
                    findings[key] = {"tool": "clang-tidy", "file": rel(m["file"], root), "line": int(m["line"]),
                                     "check": m["check"].split(",")[0], "message": m["msg"]}
    return sorted(findings.values(), key=lambda f: (f["file"], f["line"], f["check"])), "\n".join(log)


def run_cppcheck(exe: str, root: Path, build: Path, files: list[Path], jobs: int) -> tuple[list[dict], str]:
    """cppcheck on the same files: warning, style, performance and portability, inline
    suppressions (each with its reason); the project's includes, not the system's."""
    includes = [f"-I{root / 'core' / 'include'}", f"-I{build / 'core' / 'include'}", f"-I{root}"]
    cmd = [exe, "--std=c++20", "--language=c++", "--enable=warning,style,performance,portability",
           "--inline-suppr", "--error-exitcode=0", f"-j{jobs}", "--quiet",
           *(f"--suppress={k}" for k in CPPCHECK_DESELECTED),
           "--template={file}:{line}:{column}: {severity}: {message} [{id}]", *includes,
           *map(str, files)]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=root, timeout=3600)
    findings = []
    for line in (r.stdout + r.stderr).splitlines():
        m = re.match(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<sev>\w+): (?P<msg>.*) \[(?P<id>[^\]]+)\]$", line)
        if m and m["sev"] != "information" and m["id"] not in CPPCHECK_DESELECTED:
            findings.append({"tool": "cppcheck", "file": rel(m["file"], root), "line": int(m["line"]),
                             "check": m["id"], "message": m["msg"]})
    return findings, r.stdout + r.stderr


def in_scope(f: dict) -> bool:
    return f["file"].startswith(("core/", "judge/")) or f["file"] == ""


def rel(path: str, root: Path) -> str:
    try:
        return str(Path(path).resolve().relative_to(root.resolve()))
    except ValueError:
        return path


def suppressions(root: Path) -> list[dict]:
    """Every NOLINT / cppcheck-suppress in the analysed files, with the reason written after it."""
    out = []
    for f in sources(root) + headers(root):
        for n, line in enumerate(f.read_text().splitlines(), 1):
            for regex, kind, key in ((NOLINT_RE, "clang-tidy", "checks"), (CPPCHECK_SUPP_RE, "cppcheck", "id")):
                m = regex.search(line)
                if m:
                    reason = m["rest"].strip().lstrip(":;").strip()
                    out.append({"tool": kind, "file": str(f.relative_to(root)), "line": n, "check": m[key].strip(),
                                "reason": reason})
    return out


RULE_TABLE = ROOT / "docs" / "static-analysis.md"
# A clang-tidy check name or glob as the rule table writes it (`clang-analyzer-core.*`); a cppcheck
# id is one camel-case word (`arrayIndexOutOfBounds`).
TIDY_NAME_RE = re.compile(r"^[a-z][a-z0-9]*(-[a-z0-9*]+)+(\.[A-Za-z0-9*.]+)?$")
CPPCHECK_ID_RE = re.compile(r"^[a-z][A-Za-z]*$")


def enabled_checks(tidy: str, directory: Path) -> list[str]:
    """The clang-tidy checks that the .clang-tidy governing `directory` enables (--list-checks)."""
    out = subprocess.run([tidy, "--list-checks", str(directory / "x.cpp"), "--"], capture_output=True, text=True,
                         cwd=directory).stdout
    return [line.strip() for line in out.splitlines() if line.startswith("    ") and line.strip()]


def rule_rows(path: Path = RULE_TABLE) -> list[dict]:
    """The MISRA / AUTOSAR table of docs/static-analysis.md: per row the rule and the backticked
    names of its "checks that stand for it" column (clang-tidy names or globs, cppcheck ids)."""
    rows = []
    for line in path.read_text().splitlines() if path.exists() else []:
        cells = [c.strip() for c in line.strip().strip("|").split("|")] if line.startswith("|") else []
        if len(cells) != 4 or cells[0].startswith("rule") or set(cells[0]) <= {"-", " "}:
            continue
        rows.append({"rule": cells[0], "names": re.findall(r"`([^`]+)`", cells[2])})
    return rows


def rule_map(tidy: str | None, cppcheck: str | None, supp: list[dict]) -> tuple[dict, list[str]]:
    """The figures of the rule table, measured: the checks enabled in core/ and judge/, per rule how
    many enabled checks each clang-tidy name of the table matches, its cppcheck ids, and the in-code
    suppressions of them. A name that matches no enabled check is a problem: the table would claim
    a check that does not run."""
    problems = []
    core = enabled_checks(tidy, ROOT / "core" / "src") if tidy else []
    judge = enabled_checks(tidy, ROOT / "judge") if tidy else []
    known_ids = set()
    if cppcheck:
        errorlist = subprocess.run([cppcheck, "--errorlist"], capture_output=True, text=True).stdout
        known_ids = set(re.findall(r'<error id="([^"]+)"', errorlist))
    rows = []
    for row in rule_rows():
        # One word is a cppcheck id, a dashed name a clang-tidy check; other backticked text
        # (`[[nodiscard]]`) is no check.
        row["cppcheck"] = [n for n in row["names"] if CPPCHECK_ID_RE.match(n)]
        row["tidy"] = [n for n in row["names"] if TIDY_NAME_RE.match(n)]
        checks = {}
        for name in row["tidy"]:
            matched = [c for c in core if fnmatch.fnmatchcase(c, name)]
            checks[name] = len(matched)
            if tidy and not matched:
                problems.append(f"docs/static-analysis.md, rule {row['rule']}: `{name}` matches no check enabled by .clang-tidy")
        suppressed = [s for s in supp if any(fnmatch.fnmatchcase(c.strip(), n) for c in s["check"].split(",")
                                             for n in row["tidy"] + row["cppcheck"])]
        # cppcheck --errorlist omits some ids of its value-flow checkers (uninitvar): listed, not required.
        rows.append({"rule": row["rule"], "checks": checks, "cppcheck": row["cppcheck"],
                     "cppcheck_not_in_errorlist": [c for c in row["cppcheck"] if known_ids and c not in known_ids],
                     "suppressions": len(suppressed),
                     "suppressed_in": sorted({s["file"] for s in suppressed})})
    return {"enabled_checks": {"core": len(core), "judge": len(judge)}, "rules": rows,
            "command": "clang-tidy-19 --list-checks (the repo's .clang-tidy, core/ and judge/), cppcheck --errorlist, "
                       "the in-code suppressions; python3 scripts/static_analysis.py --rules"}, problems


def print_rule_map(rules: dict) -> None:
    e = rules["enabled_checks"]
    print(f"enabled clang-tidy checks: core/ {e['core']}, judge/ {e['judge']}")
    for r in rules["rules"]:
        checks = ", ".join(f"{n} ({k})" for n, k in r["checks"].items())
        where = f" in {', '.join(r['suppressed_in'])}" if r["suppressed_in"] else ""
        print(f"  {r['rule']}: {checks or '-'}; cppcheck {', '.join(r['cppcheck']) or '-'}; "
              f"{r['suppressions']} suppressions{where}")


def plant(scratch: Path) -> Path:
    """A copy of the analysed tree with two planted defects in core/src/status.cpp: an index past
    the end of an array and a read of an uninitialised variable."""
    copy = scratch / "tree"
    for d in ("core", "judge", "reference", "scenes"):
        shutil.copytree(ROOT / d, copy / d, symlinks=True)
    shutil.copy2(ROOT / ".clang-tidy", copy / ".clang-tidy")
    victim = copy / "core" / "src" / "status.cpp"
    victim.write_text(victim.read_text() + (
        "\n// Planted by scripts/static_analysis.py --plant: both must be found.\n"
        "namespace sams {\n"
        "int planted_unchecked_index(int k) {\n"
        "  int table[4] = {1, 2, 3, 4};\n"
        "  int sum = 0;\n"
        "  for (int i = 0; i <= 4; ++i) { sum += table[i]; }  // i = 4 is one past the end\n"
        "  return sum + k;\n"
        "}\n"
        "int planted_uninitialised(bool flag) {\n"
        "  int value;\n"
        "  if (flag) { value = 1; }\n"
        "  return value;  // read uninitialised when !flag\n"
        "}\n"
        "}  // namespace sams\n"))
    return copy


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"), help="a configured build (compile_commands.json)")
    ap.add_argument("--json", default=None, help="summary file (default BUILD/static-analysis.json)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--plant", action="store_true", help="analyse a copy with planted defects; exit 0 only if both are found")
    ap.add_argument("--no-cache", action="store_true", help="analyse even when nothing it reads has changed")
    ap.add_argument("--rules", action="store_true", help="only the figures of docs/static-analysis.md's rule table")
    a = ap.parse_args()
    build = Path(a.build).resolve()
    tidy, cppcheck = tool(CLANG_TIDY), tool(["cppcheck"])
    if a.rules:
        rules, rule_problems = rule_map(tidy, cppcheck, suppressions(ROOT))
        print_rule_map(rules)
        for p in rule_problems:
            print(f"static analysis: {p}")
        return 1 if rule_problems or not tidy else 0
    out = Path(a.json) if a.json else build / "static-analysis.json"
    key = None if a.plant else cache_key(build, tidy, cppcheck)
    if key and not a.no_cache and out.exists():
        try:
            old = json.loads(out.read_text())
        except json.JSONDecodeError:
            old = {}
        if old.get("cache_key") == key:
            return report(old, out, cached=True)
    with tempfile.TemporaryDirectory(prefix="sams-static-") as tmp:
        scratch = Path(tmp)
        root = plant(scratch) if a.plant else ROOT
        db = compile_db(build, root, scratch / "db")
        # --plant analyses only the file with the planted defects (the rest is the clean tree).
        files = [root / "core" / "src" / "status.cpp"] if a.plant else sources(root)
        summary = {"files": [str(f.relative_to(root)) for f in files], "headers": [str(f.relative_to(root)) for f in headers(root)],
                   "config": ".clang-tidy", "clang_tidy": None, "cppcheck": None}
        problems = []
        if tidy:
            version = subprocess.run([tidy, "--version"], capture_output=True, text=True).stdout
            tf, tlog = run_clang_tidy(tidy, db, root, files, a.jobs)
            summary["clang_tidy"] = {"findings": len(tf), "list": tf, "version": " ".join(version.split()[:4])}
        else:
            problems.append("clang-tidy-19 not found (scripts/deps.sh installs clang-tidy-19)")
        if cppcheck:
            version = subprocess.run([cppcheck, "--version"], capture_output=True, text=True).stdout.strip()
            cf_, clog = run_cppcheck(cppcheck, root, build, files, a.jobs)
            summary["cppcheck"] = {"findings": len(cf_), "list": cf_, "version": version}
        else:
            problems.append("cppcheck not found (scripts/deps.sh installs cppcheck)")
        # Findings outside core/ and judge/ (a reference header that a judge includes) are
        # outside this analysis' scope: counted apart, not hidden, not failing.
        for t in ("clang_tidy", "cppcheck"):
            if summary[t]:
                every = summary[t]["list"]
                summary[t]["list"] = [f for f in every if in_scope(f) and f["file"] not in PENDING_FILES]
                summary[t]["pending"] = [f for f in every if f["file"] in PENDING_FILES]
                summary[t]["outside_scope"] = [f for f in every if not in_scope(f)]
                summary[t]["findings"] = len(summary[t]["list"])
        supp = suppressions(root)
        summary["suppressions"] = len(supp)
        summary["suppression_list"] = supp
        unreasoned = [s for s in supp if len(s["reason"]) < 8]
        summary["unreasoned_suppressions"] = len(unreasoned)
        if not a.plant:
            summary["rule_map"], rule_problems = rule_map(tidy, cppcheck, supp)
            problems += rule_problems
    if a.plant:
        found = {f["check"] for t in ("clang_tidy", "cppcheck") for f in (summary[t] or {}).get("list", [])
                 if f["file"] == "core/src/status.cpp"}
        print(f"planted defects: findings in core/src/status.cpp: {sorted(found)}")
        index_found = bool(found & {"arrayIndexOutOfBounds", "clang-analyzer-security.ArrayBound",
                                    "clang-analyzer-core.uninitialized.Assign", "clang-analyzer-core.UndefinedBinaryOperatorResult"})
        uninit_found = bool(found & {"cppcoreguidelines-init-variables", "uninitvar",
                                     "clang-analyzer-core.uninitialized.UndefReturn"})
        print(f"unchecked index found: {index_found}; uninitialised read found: {uninit_found}")
        return 0 if index_found and uninit_found else 1
    summary["problems"] = problems
    summary["cache_key"] = key
    return report(summary, out, cached=False)


def cache_key(build: Path, tidy: str | None, cppcheck: str | None) -> str:
    """A digest of everything the analysis reads from the project and of the tools: the analysed
    folders and what they include from the tree (core/, judge/, reference/, scenes/), both
    .clang-tidy files, this script, the compile commands and the tools' versions. Equal digests
    give equal findings, so an unchanged tree is not analysed again (the fast tier's cost)."""
    h = hashlib.sha256()
    for d in ("core", "judge", "reference", "scenes"):
        for f in sorted((ROOT / d).rglob("*")):
            if f.is_file() and f.suffix in {".hpp", ".h", ".cpp", ".c", ".inc", ".in"}:
                h.update(str(f.relative_to(ROOT)).encode() + b"\0" + f.read_bytes() + b"\0")
    for d in (build / "core" / "include", build / "scenes"):  # generated headers (version.h, the demo vehicle)
        for f in sorted(d.rglob("*.h*")) if d.exists() else []:
            h.update(str(f).encode() + b"\0" + f.read_bytes() + b"\0")
    for f in (ROOT / ".clang-tidy", ROOT / "judge" / ".clang-tidy", Path(__file__).resolve(), build / "compile_commands.json",
              RULE_TABLE):
        h.update(f.read_bytes() if f.exists() else b"-")
    for exe in (tidy, cppcheck):
        h.update(subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.encode() if exe else b"-")
    return h.hexdigest()


def report(summary: dict, out: Path, cached: bool) -> int:
    problems = list(summary.get("problems", []))
    unreasoned = [s for s in summary.get("suppression_list", []) if len(s["reason"]) < 8]
    supp = summary.get("suppression_list", [])
    files = summary.get("files", [])
    for t in ("clang_tidy", "cppcheck"):
        for f in (summary[t] or {}).get("list", []):
            print(f"{f['file']}:{f['line']}: [{f['tool']} {f['check']}] {f['message']}")
    for t in ("clang_tidy", "cppcheck"):
        for f in (summary[t] or {}).get("pending", []):
            print(f"PENDING (file under rewrite) {f['file']}:{f['line']}: [{f['tool']} {f['check']}] {f['message']}")
        for f in (summary[t] or {}).get("outside_scope", []):
            print(f"outside core/ and judge/ {f['file']}:{f['line']}: [{f['tool']} {f['check']}] {f['message']}")
    for s in unreasoned:
        problems.append(f"{s['file']}:{s['line']}: suppression of {s['check']} without a reason")
    for p in problems:
        print(f"static analysis: {p}")
    counts = {t: (summary[t] or {}).get("findings") for t in ("clang_tidy", "cppcheck")}
    pending = sum(len((summary[t] or {}).get("pending", [])) for t in ("clang_tidy", "cppcheck"))
    summary["pending"] = pending
    if summary.get("rule_map"):
        print_rule_map(summary["rule_map"])
    if not cached:
        out.write_text(json.dumps(summary, indent=1))
    else:
        print("static analysis: nothing it reads changed since the last run; its findings are those of that run")
    print(f"static analysis of {len(files)} files (+ {len(summary['headers'])} headers): clang-tidy {counts['clang_tidy']} "
          f"findings, cppcheck {counts['cppcheck']} findings, {len(supp)} suppressions with reasons "
          f"({len(unreasoned)} without), {pending} pending in files under rewrite; summary {out}")
    return 1 if problems or any(counts.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
