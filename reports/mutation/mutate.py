#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Mutation testing of core/: how many seeded bugs does the harness kill? (issue 7)

  mutate.py list     [selection]                 the catalogue: one line per mutant (id, diff with -v)
  mutate.py run      [selection] [--jobs N] ...  build and test every selected mutant, append to results
  mutate.py sanity   [--jobs N]                  the six sanity mutants, every test of the tier each
  mutate.py report                               reports/mutation/report.json and report.md from results
  mutate.py show ID                              the diff of one mutant
  mutate.py baseline | cost                      prepare the jobs and time the tier / a file's rebuild

Selection: --file PATH (repeatable, glob), --operator FAMILY[.VARIANT] (repeatable, prefix match),
--ids ID[,ID...] (repeatable), --exclude-file PATH, --limit N, --sample N [--stratify file|operator|
none] --seed S (a reproducible sample, by default stratified by file: every file gets its share).

Mutants come from a tokenizer that skips comments, string and character literals, preprocessor
lines and static_assert(...). Binary operators are recognised by the project's clang-format
layout: a binary operator has white space on both sides, a template bracket, a unary operator,
a pointer or reference declarator never does (checked on every site of the catalogue; a site the
rule gets wrong does not compile and is classified build_error, which is not counted).

Each mutant has a stable id "file:line:col:operator" (line and column 1-based, of the first
mutated character in the unmutated file) and a unified diff. A result records the SHA-256 of the
unmutated file and the mode that produced it, so a result of an older core, or of the other mode,
is not reused.

Two modes.

overlay (the default; the issue-7 measurement): only the production float32 build is mutated.
  The public headers declare `extern template ... <float>` for every entry point and core/src/*.cpp
  hold the float instantiations, so the float core's code is compiled only by core/src. Each job
  configures its build with -DSAMS_CORE_OVERLAY=<job>/ov/core/include (core/CMakeLists.txt): the
  targets that compile core/src (sams_core, and fuzz/'s sams_core_sanitized) read their core
  headers from that full copy of core/include, and the mutant is written into the copy. Tests,
  properties, fuzz harnesses and the double/MPFR reference compile against the unmutated
  core/include: the system under test is mutated with the oracle intact (the mutants an IR-level
  tool such as Mull would make of the production functions). A header mutant recompiles the 1-7
  core/src TUs that include the header (ninja's depfiles name the overlay files), not 39.
  ODR: the core TUs are compiled with -Ddetail=sams_mutant_detail, so every sams::detail helper of
  the mutated core (templates and inline functions, weak COMDAT symbols that the reference's
  double instantiations and the tests also emit) has its own mangled name and the linker cannot
  substitute an unmutated copy. Each mutant is also checked: a core object that defines a symbol
  of namespace sams that a non-core object of the build also defines is recorded (odr_shared).
  Mutants of limits.hpp constants that size a member array of a public type (types.hpp) are
  not_applicable here (the core and its callers would disagree on a struct layout: an ODR
  violation, not a bug of the core); they run in common mode.
  Identical object code: after sams_core is compiled, a mutant whose core objects are
  byte-identical to the unmutated ones is equivalent by construction (the compiler proved it:
  "trivial compiler equivalence"), status "equivalent" with equivalent_by "identical object code";
  no test runs (--no-tce runs them anyway).

common (--common-mode; the experiment): the old behaviour. The mutant is written into the job's
  copy of core/include itself, so the reference's double and MPFR instantiations carry the same
  bug as the float core (a common-mode fault: an oracle built from the same template cannot see
  it, only independent oracles and fixed expectations can). A header mutant inside a function
  body recompiles only the objects that hold code of that header (--rebuild selective: marker
  sections found by compute_sensitivity), others every object that includes the file.

Per mutant, a job (its own copy of the repository, overlay and Ninja build directory) writes the
mutant, builds sams_core (a mutant that does not compile fails there, in seconds), then takes the
tier's tests in a fixed order (cheapest first: unit, fuzz replay, core-only properties, property
replays, reference-judged properties) and builds only the targets of the next test just before
running it (ninja -j1 by default), stopping at the first failure (--all-tests: run every test).
A killed mutant thus links one or two executables, not 22. Then the file is restored (with a new
timestamp, so the next build recompiles it) together with any corpus file a failing property
wrote. Classification: killed (by which test first), survived, timeout, build_error (not counted),
equivalent (identical object code, or listed in equivalent.json with the reason; listed ones still
run, and are flagged if killed), not_applicable (overlay only, see above). Mutants of
core/src/status.cpp (describe(), status_name(): status printing, which issue 7 excludes) run but
are reported apart and never enter the kill rate.

Resume: results.jsonl is appended after every mutant (fsync), and a mutant that already has a
result for the current text of its file in the same mode is skipped, so an interrupted run
continues with the same command. A job that was killed mid-mutant restores its files on the next
start (mutant_in_progress.json). --jobs 2 runs two jobs in parallel (one per core), each with its
own copies; --time-budget stops taking new mutants after that many seconds; the per-mutant limits
are --build-timeout and --mutant-timeout (tests; default 4 x the tier's baseline + 120 s) with a
per-test limit of max(--test-timeout-min, --test-timeout-factor x its baseline).
"""
from __future__ import annotations

import argparse
import datetime as _dt
import difflib
import fnmatch
import hashlib
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
RESULTS = HERE / "results.jsonl"
EQUIVALENT = HERE / "equivalent.json"
REPORT_JSON = HERE / "report.json"
REPORT_MD = HERE / "report.md"
DEFAULT_WORKDIR = Path("/tmp/sams-mutants")

# The files of core/ that hold code. types.hpp and status.hpp hold only declarations, an enum and
# default member initialisers (a mutated enum value is a different status, not a bug in the
# algorithm); they are left out.
CORE_FILES = [
    "core/include/sams/detail/braking_model_impl.hpp",
    "core/include/sams/detail/safety_zone_impl.hpp",
    "core/include/sams/detail/convex_hull_impl.hpp",
    "core/include/sams/detail/sampling_impl.hpp",
    "core/include/sams/detail/vehicle_impl.hpp",
    "core/include/sams/detail/pipeline_impl.hpp",
    "core/include/sams/detail/common.hpp",
    "core/include/sams/scalar.hpp",
    "core/include/sams/limits.hpp",
    "core/include/sams/braking_model.hpp",
    "core/include/sams/safety_zone.hpp",
    "core/include/sams/convex_hull.hpp",
    "core/include/sams/sampling.hpp",
    "core/include/sams/pipeline.hpp",
    "core/include/sams/vehicle.hpp",
    "core/src/status.cpp",
    "core/src/braking_model.cpp",
    "core/src/safety_zone.cpp",
    "core/src/convex_hull.cpp",
    "core/src/sampling.cpp",
    "core/src/pipeline.cpp",
    "core/src/vehicle.cpp",
]

# Status printing (describe(), status_name()): run, reported apart, never in the kill rate (issue 7).
PRINTING_FILES = {
    "core/src/status.cpp": "describe() and status_name(): status printing, which issue 7 excludes from the kill rate",
}
MODES = ("overlay", "common")
# The name namespace sams::detail gets in the overlay build (core/CMakeLists.txt,
# SAMS_CORE_OVERLAY_DETAIL): the mangled names of the mutated core's helpers contain it.
OVERLAY_DETAIL = "sams_mutant_detail"

# --------------------------------------------------------------------------------------------
# Tokenizer
# --------------------------------------------------------------------------------------------

PUNCTS = sorted(
    """>>= <<= ... -> ++ -- << >> <= >= == != && || += -= *= /= %= &= |= ^= :: ## .* ->*
    + - * / % < > = ! ~ & | ^ ? : ; , . ( ) [ ] { } #""".split(),
    key=len,
    reverse=True,
)
KEYWORDS = {
    "alignas", "alignof", "auto", "bool", "break", "case", "char", "class", "const", "constexpr",
    "continue", "default", "delete", "do", "double", "else", "enum", "explicit", "extern", "false",
    "float", "for", "if", "inline", "int", "long", "namespace", "noexcept", "nullptr", "operator",
    "private", "public", "return", "short", "signed", "sizeof", "static", "static_assert",
    "static_cast", "struct", "switch", "template", "this", "true", "typename", "unsigned", "using",
    "void", "while", "reinterpret_cast", "const_cast", "decltype", "new",
}
NUMBER_RE = re.compile(r"(0[xX][0-9a-fA-F']+|(\d[\d']*\.?[\d']*|\.\d[\d']*)([eE][+-]?\d+)?)[uUlLfF]*")
IDENT_RE = re.compile(r"[A-Za-z_]\w*")


@dataclass
class Tok:
    kind: str  # ident, number, punct, string
    text: str
    start: int
    end: int
    excluded: bool = False  # inside static_assert(...)


def tokenize(src: str) -> list[Tok]:
    toks: list[Tok] = []
    i = 0
    n = len(src)
    at_line_start = True
    while i < n:
        c = src[i]
        if c == "\n":
            at_line_start = True
            i += 1
            continue
        if c in " \t\r\f\v":
            i += 1
            continue
        if at_line_start and c == "#":  # preprocessor line, with continuations
            while i < n:
                j = src.find("\n", i)
                if j < 0:
                    i = n
                    break
                if src[j - 1] == "\\":
                    i = j + 1
                    continue
                i = j
                break
            continue
        at_line_start = False
        if src.startswith("//", i):
            j = src.find("\n", i)
            i = n if j < 0 else j
            continue
        if src.startswith("/*", i):
            j = src.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        m = re.match(r'(u8|u|U|L)?R"([^(\s]*)\(', src[i:])
        if m:  # raw string literal
            close = ")" + m.group(2) + '"'
            j = src.find(close, i + m.end())
            j = n if j < 0 else j + len(close)
            toks.append(Tok("string", src[i:j], i, j))
            i = j
            continue
        if c in "\"'":
            j = i + 1
            while j < n and src[j] != c:
                j += 2 if src[j] == "\\" else 1
            j += 1
            toks.append(Tok("string", src[i:j], i, j))
            i = j
            continue
        if c.isdigit() or (c == "." and i + 1 < n and src[i + 1].isdigit()):
            m = NUMBER_RE.match(src, i)
            toks.append(Tok("number", m.group(0), i, m.end()))
            i = m.end()
            continue
        m = IDENT_RE.match(src, i)
        if m:
            # string prefixes u8"..." are handled as an identifier followed by a string: harmless
            toks.append(Tok("ident", m.group(0), i, m.end()))
            i = m.end()
            continue
        for p in PUNCTS:
            if src.startswith(p, i):
                toks.append(Tok("punct", p, i, i + len(p)))
                i += len(p)
                break
        else:
            raise ValueError(f"unexpected character {c!r} at offset {i}")
    # static_assert(...) is compile-time checking, not behaviour: its tokens are excluded.
    k = 0
    while k < len(toks):
        if toks[k].text == "static_assert" and k + 1 < len(toks) and toks[k + 1].text == "(":
            close = match_forward(toks, k + 1)
            for t in toks[k : close + 1]:
                t.excluded = True
            k = close + 1
        else:
            k += 1
    return toks


OPEN = {"(": ")", "[": "]", "{": "}"}
CLOSE = {v: k for k, v in OPEN.items()}


def match_forward(toks: list[Tok], k: int) -> int:
    """Index of the bracket closing toks[k]."""
    depth = 0
    for j in range(k, len(toks)):
        t = toks[j].text
        if toks[j].kind == "punct" and t in OPEN:
            depth += 1
        elif toks[j].kind == "punct" and t in CLOSE:
            depth -= 1
            if depth == 0:
                return j
    raise ValueError("unbalanced brackets")


def match_backward(toks: list[Tok], k: int) -> int:
    depth = 0
    for j in range(k, -1, -1):
        t = toks[j].text
        if toks[j].kind == "punct" and t in CLOSE:
            depth += 1
        elif toks[j].kind == "punct" and t in OPEN:
            depth -= 1
            if depth == 0:
                return j
    raise ValueError("unbalanced brackets")


def spaced(src: str, t: Tok) -> bool:
    """A binary operator in clang-format layout: white space on both sides."""
    before = src[t.start - 1] if t.start > 0 else "\n"
    after = src[t.end] if t.end < len(src) else "\n"
    return before in " \t\n" and after in " \t\n"


# --------------------------------------------------------------------------------------------
# Mutants
# --------------------------------------------------------------------------------------------


@dataclass
class Mutant:
    file: str
    line: int
    col: int
    operator: str  # family.variant
    start: int
    end: int
    replacement: str
    note: str = ""
    id: str = ""
    diff: str = ""
    src_sha: str = ""
    selective: bool = False  # inside a function body of a header: rebuild only its objects
    layout: str = ""  # a limits.hpp constant that sizes a member array of a public type

    @property
    def printing(self) -> bool:
        return self.file in PRINTING_FILES

    def apply(self, src: str) -> str:
        return src[: self.start] + self.replacement + src[self.end :]


def line_col(src: str, offset: int) -> tuple[int, int]:
    line = src.count("\n", 0, offset) + 1
    col = offset - (src.rfind("\n", 0, offset) + 1) + 1
    return line, col


REL_BOUNDARY = {"<": "<=", "<=": "<", ">": ">=", ">=": ">"}
REL_DIRECTION = {"<": ">", ">": "<", "<=": ">=", ">=": "<="}
REL_EQUALITY = {"==": "!=", "!=": "=="}
ARITH = {"+": "-", "-": "+", "*": "/", "/": "*", "+=": "-=", "-=": "+=", "*=": "/=", "/=": "*="}
CALL_SWAP = {
    "max_of": "min_of", "min_of": "max_of",
    "floor": "ceil", "ceil": "floor",
    "widen_up": "widen_down", "widen_down": "widen_up",
    "round_up": "round_down", "round_down": "round_up",
    "sin": "cos", "cos": "sin",
}
CALL_DROP = {"abs"}  # abs(x) -> (x)
# Calls whose arguments are not swapped: commutative (max_of/min_of: a swap changes only which of
# two equal values is returned), diagnostics plumbing and the C library.
NO_ARG_SWAP = {"max_of", "min_of", "reject", "accept", "memcpy", "snprintf", "static_cast", "if",
               "while", "for", "switch", "return", "sizeof", "decltype", "alignof", "nextafter"}
STMT_START = {";", "{", "}"}
# Tokens that end an operand of a binary + or - when walking away from it at bracket depth 0.
ADDITIVE_STOP = {"+", "-", "=", "+=", "-=", "*=", "/=", ",", ";", "?", ":", "<", ">", "<=", ">=",
                 "==", "!=", "&&", "||", "return", "<<", ">>", "&", "|", "^", "{", "}"}

# Hand-written mutants the generic operators cannot produce: (file, exact original text,
# replacement, operator, note). The text must occur exactly once in the file.
SPECIAL = [
    ("core/include/sams/detail/safety_zone_impl.hpp",
     "const S t = first.sin_half / first.cos_half;",
     "const S t = first.sin_a / first.cos_a;",
     "special.tan_full_angle",
     "tan(beta/2) replaced by tan(beta) in emit_motion_points (sanity mutant)"),
]


def _mk(path, src, start, end, repl, op, note=""):
    line, col = line_col(src, start)
    if repl == "":
        # a deleted statement that fills its lines takes the lines with it
        ls = src.rfind("\n", 0, start) + 1
        le = src.find("\n", end)
        le = len(src) if le < 0 else le
        if src[ls:start].strip() == "" and src[end:le].strip() == "":
            start, end = ls, min(le + 1, len(src))
    return Mutant(path, line, col, op, start, end, repl, note)


def is_stmt_start(toks, k):
    return k == 0 or (toks[k - 1].kind == "punct" and toks[k - 1].text in STMT_START)


def operand_left(src, toks, k):
    """Index of the first token of the left operand of the binary + / - at toks[k]."""
    j = k - 1
    first = k
    while j >= 0:
        t = toks[j]
        if t.kind == "punct" and t.text in CLOSE:
            j = match_backward(toks, j)
            first = j
            j -= 1
            continue
        if t.kind == "punct" and t.text in OPEN:
            break
        if t.text in ADDITIVE_STOP and (t.kind != "punct" or t.text not in "<>" or spaced(src, t)):
            if t.text in ("+", "-") and not spaced(src, t):  # unary sign: part of the operand
                first = j
                j -= 1
                continue
            if t.text in ("<", ">") and not spaced(src, t):
                first = j
                j -= 1
                continue
            break
        if t.kind == "ident" and t.text == "return":
            break
        first = j
        j -= 1
    return first


def operand_right(src, toks, k):
    """Index of the last token of the right operand of the binary + / - at toks[k]."""
    j = k + 1
    last = k
    while j < len(toks):
        t = toks[j]
        if t.kind == "punct" and t.text in OPEN:
            j = match_forward(toks, j)
            last = j
            j += 1
            continue
        if t.kind == "punct" and t.text in CLOSE:
            break
        if t.text in ADDITIVE_STOP:
            if t.text in ("+", "-", "<", ">") and not spaced(src, t):
                last = j
                j += 1
                continue
            break
        last = j
        j += 1
    return last


def call_args(toks, open_k):
    """Top-level argument spans [(first, last)] of the bracket at toks[open_k]."""
    close_k = match_forward(toks, open_k)
    args = []
    depth = 0
    first = open_k + 1
    for j in range(open_k + 1, close_k):
        t = toks[j]
        if t.kind == "punct" and t.text in OPEN:
            depth += 1
        elif t.kind == "punct" and t.text in CLOSE:
            depth -= 1
        elif depth == 0 and t.text == ",":
            args.append((first, j - 1))
            first = j + 1
    if first <= close_k - 1:
        args.append((first, close_k - 1))
    return args, close_k


def is_call_position(toks, k):
    """toks[k] is an identifier used as a call, not declared or qualified by a namespace."""
    if k == 0:
        return False
    p = toks[k - 1]
    if p.kind == "ident":
        return p.text == "return"
    if p.kind == "punct" and p.text == "::":
        # detail::f(...) is a call (the public headers forward to detail); std::f and
        # using-declarations are not mutated
        return k >= 2 and toks[k - 2].text == "detail" and (k < 3 or toks[k - 3].text != "::")
    if p.kind == "punct" and p.text in ("&", "*", ">", "~", ".", "->"):
        # a.b(...) member calls and x->f(...) are calls too, but none of the swapped names are
        # members; '::' means a using-declaration or a qualified std:: name
        return False
    return True


def statement_end(toks, k):
    """Index of the ';' that ends the expression statement beginning at toks[k]."""
    depth = 0
    for j in range(k, len(toks)):
        t = toks[j]
        if t.kind == "punct" and t.text in OPEN:
            depth += 1
        elif t.kind == "punct" and t.text in CLOSE:
            depth -= 1
            if depth < 0:
                return None
        elif depth == 0 and t.text == ";":
            return j
    return None


def looks_like_declaration(toks, a, b):
    """toks[a..b] (before a top-level '=') declares something: two names in a row, or a type."""
    prev = None
    j = a
    while j <= b:
        t = toks[j]
        if t.kind == "punct" and t.text == "<" :
            return True  # Type<...> x = ...
        if t.kind == "ident" and t.text in KEYWORDS and t.text not in ("this",):
            return True
        if prev is not None and prev.kind == "ident" and t.kind == "ident":
            return True
        if prev is not None and prev.kind == "ident" and t.kind == "punct" and t.text in ("&", "*"):
            return True
        if t.kind == "punct" and t.text in OPEN:
            j = match_forward(toks, j)
            prev = toks[j]
            j += 1
            continue
        prev = t
        j += 1
    return False


def catalogue_file(path: str, src: str) -> list[Mutant]:
    toks = tokenize(src)
    out: list[Mutant] = []
    N = len(toks)
    # Function-like macros are skipped with the preprocessor lines; nothing else to skip here.
    for k, t in enumerate(toks):
        if t.excluded or t.kind == "string":
            continue
        # ---- relational, arithmetic ------------------------------------------------------
        if t.kind == "punct" and spaced(src, t):
            if t.text in REL_BOUNDARY:
                out.append(_mk(path, src, t.start, t.end, REL_BOUNDARY[t.text], "relational.boundary"))
                out.append(_mk(path, src, t.start, t.end, REL_DIRECTION[t.text], "relational.direction"))
            elif t.text in REL_EQUALITY:
                out.append(_mk(path, src, t.start, t.end, REL_EQUALITY[t.text], "relational.equality"))
            elif t.text in ("&&", "||"):
                out.append(_mk(path, src, t.start, t.end, "||" if t.text == "&&" else "&&", "logical.and_or"))
            elif t.text in ARITH:
                out.append(_mk(path, src, t.start, t.end, ARITH[t.text], "arithmetic." + _arith_name(t.text)))
            # ---- dropped term of a sum ------------------------------------------------------
            if t.text in ("+", "-"):
                last = operand_right(src, toks, k)
                # a dropped literal term (j - 1 -> j) is the constant mutant j - 0: not repeated
                if last > k and not (last == k + 1 and toks[last].kind == "number"):
                    # 'a + b' -> 'a': delete from the end of the left operand to the end of b
                    out.append(_mk(path, src, toks[k - 1].end, toks[last].end, "",
                                   "delete.term", f"term '{src[toks[k + 1].start:toks[last].end]}' dropped"))
                first = operand_left(src, toks, k)
                if t.text == "+" and first < k and not (first == k - 1 and toks[first].kind == "number"):
                    p = toks[first - 1] if first > 0 else None
                    # only the first term of a chain: a '-' before it would change the sign
                    if p is None or p.text not in ("+", "-") or not spaced(src, p):
                        out.append(_mk(path, src, toks[first].start, toks[k + 1].start, "",
                                       "delete.term", f"term '{src[toks[first].start:toks[k - 1].end]}' dropped"))
        # ---- a dropped negation: !x -> x (not '!=') ----------------------------------------
        if t.kind == "punct" and t.text == "!" and k + 1 < N:
            out.append(_mk(path, src, t.start, t.end, "", "logical.not_drop"))
        # ---- constants --------------------------------------------------------------------
        if t.kind == "number":
            for repl, variant in _constant_mutations(t.text):
                out.append(_mk(path, src, t.start, t.end, repl, "constant." + variant))
        # ---- calls: name swaps, dropped abs, swapped arguments ------------------------------
        if t.kind == "ident" and k + 1 < N and is_call_position(toks, k):
            open_k = k + 1
            if toks[open_k].text == "<" and not spaced(src, toks[open_k]):  # f<S>(...)
                j = open_k
                depth = 0
                while j < N:
                    if toks[j].text == "<":
                        depth += 1
                    elif toks[j].text == ">":
                        depth -= 1
                        if depth == 0:
                            break
                    elif toks[j].text == ">>":
                        depth -= 2
                        if depth <= 0:
                            break
                    j += 1
                open_k = j + 1
            if open_k < N and toks[open_k].text == "(":
                if t.text in CALL_SWAP:
                    out.append(_mk(path, src, t.start, t.end, CALL_SWAP[t.text], "call.swap", f"{t.text} -> {CALL_SWAP[t.text]}"))
                if t.text in CALL_DROP:
                    out.append(_mk(path, src, t.start, t.end, "", "call.drop", f"{t.text}(x) -> (x)"))
                if t.text not in NO_ARG_SWAP and t.text not in KEYWORDS:
                    args, _ = call_args(toks, open_k)
                    out.extend(_arg_swaps(path, src, toks, args, t.text))
        # brace initialisers of a value: Type{a, b}, v0{a, b}, return {a, b}
        if t.kind == "punct" and t.text == "{" and k > 0 and (
                (toks[k - 1].kind == "ident" and toks[k - 1].text not in KEYWORDS) or toks[k - 1].text == "return"
                or (toks[k - 1].text == ">" and not spaced(src, toks[k - 1]))):
            args, close_k = call_args(toks, k)
            # a function body or struct body has ';' inside; an initialiser does not
            if not any(toks[j].text == ";" for j in range(k, close_k)):
                out.extend(_arg_swaps(path, src, toks, args, "{}"))
        # ---- deleted statements -------------------------------------------------------------
        if is_stmt_start(toks, k):
            if t.text == "if" and k + 1 < N and toks[k + 1].text in ("(",):
                cond_close = match_forward(toks, k + 1)
                if cond_close + 1 < N and toks[cond_close + 1].text == "{":
                    body_close = match_forward(toks, cond_close + 1)
                    has_else = body_close + 1 < N and toks[body_close + 1].text == "else"
                    prev_else = k > 0 and toks[k - 1].text == "else"
                    body = toks[cond_close + 2 : body_close]
                    single_incdec = (len(body) == 3 and body[0].text in ("++", "--") and body[2].text == ";")
                    if not has_else and not prev_else and not single_incdec:
                        kind = "return" if body and body[0].text == "return" else "block"
                        if body and body[0].text in ("continue", "break"):
                            kind = body[0].text
                        cond = " ".join(src[toks[k + 2].start : toks[cond_close - 1].end].split())
                        out.append(_mk(path, src, t.start, toks[body_close].end, "",
                                       "delete.if", f"if ({cond[:60]}) {{...{kind}}} removed"))
            elif t.text in ("++", "--") and k + 2 < N and toks[k + 1].kind == "ident" and toks[k + 2].text == ";":
                out.append(_mk(path, src, t.start, toks[k + 2].end, "", "delete.incdec", f"'{t.text}{toks[k + 1].text};' removed"))
            elif t.kind in ("ident", "punct") and t.text not in KEYWORDS | {"}", "{", ";", "#", "return"}:
                end = statement_end(toks, k)
                if end is not None and end > k:
                    out.extend(_statement_deletion(path, src, toks, k, end))
            elif t.text == "(" and k + 3 < N and toks[k + 1].text == "void":  # (void)f(...);
                end = statement_end(toks, k)
                if end is not None:
                    out.append(_mk(path, src, t.start, toks[end].end, "", "delete.call", "call removed"))
    # hand-written
    for f, old, new, op, note in SPECIAL:
        if f == path:
            i = src.find(old)
            if i >= 0 and src.find(old, i + 1) < 0:
                out.append(_mk(path, src, i, i + len(old), new, op, note))
    # ids, diffs, dedupe by resulting text
    sha = hashlib.sha256(src.encode()).hexdigest()
    seen: dict[str, Mutant] = {}
    result = []
    for m in out:
        mutated = m.apply(src)
        if mutated == src:
            continue
        key = hashlib.sha1(mutated.encode()).hexdigest()
        if key in seen:
            continue
        seen[key] = m
        m.id = f"{m.file}:{m.line}:{m.col}:{m.operator}"
        m.src_sha = sha
        result.append(m)
    # make ids unique (two variants of one operator at one site, e.g. two constant changes)
    counts: dict[str, int] = {}
    for m in result:
        counts[m.id] = counts.get(m.id, 0) + 1
    dup: dict[str, int] = {}
    for m in result:
        if counts[m.id] > 1:
            dup[m.id] = dup.get(m.id, 0) + 1
            m.id = f"{m.id}#{dup[m.id]}"
    return result


def _arith_name(op):
    return {"+": "plus_to_minus", "-": "minus_to_plus", "*": "times_to_div", "/": "div_to_times",
            "+=": "plus_to_minus", "-=": "minus_to_plus", "*=": "times_to_div", "/=": "div_to_times"}[op]


def _constant_mutations(text: str):
    if text.lower().startswith("0x"):
        return []  # bit masks of is_finite: not a numeric constant
    m = re.fullmatch(r"([\d'.eE+-]+)([uUlLfF]*)", text)
    if not m:
        return []
    body, suffix = m.group(1), m.group(2)
    is_float = any(c in body for c in ".eE") or "f" in suffix.lower()
    if is_float:
        value = float(body.replace("'", ""))
        up = repr(value * 4 / 3)
        up = up if ("." in up or "e" in up) else up + ".0"
        if value != 1.0:
            return [("1.0" + suffix, "to_one"), (up + suffix, "up")]
        return [("2.0" + suffix, "to_two")]
    value = int(body.replace("'", ""))
    if value == 0:
        return [("1" + suffix, "zero_to_one")]
    if value == 1:
        return [("0" + suffix, "one_to_zero")]
    return [("1" + suffix, "to_one"), (str(value + max(1, value // 3)) + suffix, "up")]


def _arg_swaps(path, src, toks, args, callee):
    out = []
    for i in range(len(args) - 1):
        (a0, a1), (b0, b1) = args[i], args[i + 1]
        ta = src[toks[a0].start : toks[a1].end]
        tb = src[toks[b0].start : toks[b1].end]
        if ta == tb:
            continue
        start, end = toks[a0].start, toks[b1].end
        middle = src[toks[a1].end : toks[b0].start]
        out.append(_mk(path, src, start, end, tb + middle + ta, f"swap.args",
                       f"{callee}: arguments {i + 1} and {i + 2} swapped"))
    return out


def _statement_deletion(path, src, toks, k, end):
    """Expression statements: assignments (not declarations) and discarded calls."""
    depth = 0
    assign = None
    for j in range(k, end):
        t = toks[j]
        if t.kind == "punct" and t.text in OPEN:
            depth += 1
        elif t.kind == "punct" and t.text in CLOSE:
            depth -= 1
        elif depth == 0 and t.text in ("=", "+=", "-=", "*=", "/="):
            assign = j
            break
    if assign is not None:
        if assign == k or looks_like_declaration(toks, k, assign - 1):
            return []
        target = src[toks[k].start : toks[assign - 1].end]
        return [_mk(path, src, toks[k].start, toks[end].end, "", "delete.assign", f"assignment to '{target}' removed")]
    # a call: name(...); or a.b(...); or std::swap(...);
    if toks[end - 1].text == ")" and toks[k].kind == "ident":
        open_k = match_backward(toks, end - 1)
        head = toks[k:open_k]
        if head and all(x.kind == "ident" or x.text in ("::", ".", "->") for x in head) and not looks_like_declaration(toks, k, open_k - 1):
            return [_mk(path, src, toks[k].start, toks[end].end, "", "delete.call", f"call '{src[toks[k].start:toks[open_k].start]}(...)' removed")]
    return []


def function_bodies(toks: list[Tok]) -> list[tuple[int, int, bool]]:
    """(open brace, close brace, constexpr) of every function defined at namespace or class
    scope; lambdas and local classes are inside these bodies."""
    bodies = []
    stack: list[tuple[str, int, bool]] = []
    for k, t in enumerate(toks):
        if t.kind != "punct":
            continue
        if t.text == "{":
            if any(kind in ("func", "other") for kind, _, _ in stack):
                stack.append(("other", k, False))
                continue
            # the declaration before the brace: back to the previous ; { } at bracket depth 0
            j = k - 1
            while j >= 0:
                x = toks[j]
                if x.kind == "punct" and x.text in (")", "]"):
                    j = match_backward(toks, j) - 1
                    continue
                if x.kind == "punct" and x.text in (";", "{", "}"):
                    break
                j -= 1
            decl = toks[j + 1 : k]
            i = 0
            if i < len(decl) and decl[i].text == "template" and i + 1 < len(decl) and decl[i + 1].text == "<":
                depth = 0
                i += 1
                while i < len(decl):
                    if decl[i].text == "<":
                        depth += 1
                    elif decl[i].text == ">":
                        depth -= 1
                    elif decl[i].text == ">>":
                        depth -= 2
                    i += 1
                    if depth <= 0:
                        break
            rest = decl[i:]
            words = []  # the declaration's tokens at bracket depth 0 (parentheses kept as '(')
            q = 0
            while q < len(rest):
                x = rest[q]
                words.append(x.text)
                if x.kind == "punct" and x.text in OPEN:
                    q = q + 1
                    depth = 1
                    while q < len(rest) and depth:
                        if rest[q].kind == "punct" and rest[q].text in OPEN:
                            depth += 1
                        elif rest[q].kind == "punct" and rest[q].text in CLOSE:
                            depth -= 1
                        q += 1
                    continue
                q += 1
            if words[:1] == ["namespace"] or (words[:2] == ["inline", "namespace"]):
                stack.append(("ns", k, False))
            elif any(w in ("struct", "class", "union", "enum") for w in words[:3]):
                stack.append(("class", k, False))
            elif "(" in words and "=" not in words and k > 0 and toks[k - 1].text in (")", "const", "noexcept", "override", "final"):
                stack.append(("func", k, "constexpr" in words or "consteval" in words))
            else:
                stack.append(("other", k, False))
        elif t.text == "}":
            kind, open_k, cexpr = stack.pop()
            if kind == "func":
                bodies.append((open_k, k, cexpr))
    return bodies


CANARY = '__asm__ volatile(".pushsection .sams_canary_{n},\\"\\",@progbits\\n.byte 1\\n.popsection");'


def canary_source(src: str, n: int) -> str:
    """src with a marker at the top of every non-constexpr function body: an object file that
    holds any code of this file (instantiated or inlined) has the section .sams_canary_<n>."""
    toks = tokenize(src)
    out = []
    last = 0
    for open_k, _, cexpr in sorted(function_bodies(toks)):
        if cexpr:
            continue
        pos = toks[open_k].end
        out.append(src[last:pos])
        out.append(" " + CANARY.format(n=n) + " ")
        last = pos
    out.append(src[last:])
    return "".join(out)


def selective_sites(path: str, src: str) -> list[tuple[int, int]]:
    """Byte ranges of a header in which a mutant affects only the objects that hold the
    file's code (the canaried function bodies)."""
    if not path.endswith(".hpp"):
        return []
    toks = tokenize(src)
    return [(toks[o].end, toks[c].start) for o, c, cexpr in function_bodies(toks) if not cexpr]


def layout_constants(repo: Path = REPO) -> set[str]:
    """The constants that size a member array of a public type (std::array<T, kX> or T m[kX] in
    core/include/sams/*.hpp): a mutant of one in the overlay alone would give the core another
    struct layout than its callers."""
    names = set()
    for p in sorted((repo / "core/include/sams").glob("*.hpp")):
        src = p.read_text()
        toks = [t for t in tokenize(src) if t.kind != "string"]
        for k, t in enumerate(toks):
            bound = None
            if t.text == "array" and k + 1 < len(toks) and toks[k + 1].text == "<":
                depth, j = 0, k + 1
                while j < len(toks):
                    x = toks[j].text
                    depth += {"<": 1, ">": -1, ">>": -2}.get(x, 0)
                    if depth <= 0:
                        break
                    j += 1
                # the bound: after the last top-level comma
                depth, comma = 0, None
                for q in range(k + 2, j):
                    x = toks[q].text
                    depth += {"<": 1, ">": -1, ">>": -2, "(": 1, ")": -1}.get(x, 0)
                    if x == "," and depth == 0:
                        comma = q
                if comma is not None:
                    bound = toks[comma + 1 : j]
            elif t.text == "[" and k > 0 and toks[k - 1].kind == "ident" and toks[k - 1].text not in KEYWORDS:
                close = match_forward(toks, k) if t.text in OPEN else k
                inner = toks[k + 1 : close]
                if inner and all(x.kind in ("ident", "number") or x.text in "+-*()" for x in inner) and \
                        close + 1 < len(toks) and toks[close + 1].text in (";", "{", "=", "["):
                    bound = inner
            for x in bound or []:
                if x.kind == "ident" and re.fullmatch(r"k[A-Z]\w*", x.text):
                    names.add(x.text)
    return names


LAYOUT_DECL_RE = re.compile(r"\binline\s+constexpr\s+[\w:]+\s+(k[A-Z]\w*)\s*=")


def catalogue(repo: Path = REPO) -> list[Mutant]:
    muts = []
    layout = layout_constants(repo)
    for f in CORE_FILES:
        p = repo / f
        if not p.exists():
            continue
        src = p.read_text()
        sites = selective_sites(f, src)
        lines = src.splitlines()
        for m in catalogue_file(f, src):
            m.selective = any(a <= m.start and m.end <= b for a, b in sites)
            if f == "core/include/sams/limits.hpp":
                d = LAYOUT_DECL_RE.search(lines[m.line - 1])
                if d and d.group(1) in layout:
                    m.layout = d.group(1)
            m.diff = "".join(difflib.unified_diff(
                src.splitlines(True), m.apply(src).splitlines(True), "a/" + f, "b/" + f, n=2))
            muts.append(m)
    return muts


def select(muts: list[Mutant], args) -> list[Mutant]:
    sel = muts
    if getattr(args, "exclude_file", None):
        sel = [m for m in sel if not any(m.file == f or m.file.endswith("/" + f) for f in args.exclude_file)]
    if args.file:
        files = [f.rstrip("/") for f in args.file]
        sel = [m for m in sel if any(m.file == f or m.file.endswith("/" + f) or fnmatch.fnmatch(m.file, f) for f in files)]
    if args.operator:
        sel = [m for m in sel if any(m.operator == o or m.operator.startswith(o + ".") or m.operator.startswith(o) for o in args.operator)]
    if args.ids:
        wanted = list(dict.fromkeys(i for chunk in args.ids for i in chunk.split(",") if i))
        byid = {m.id: m for m in sel}
        missing = [i for i in wanted if i not in byid]
        if missing:
            sys.exit("unknown mutant ids: " + ", ".join(missing))
        sel = [byid[i] for i in wanted]
    if args.sample:
        sel = sample(sel, args.sample, args.seed, getattr(args, "stratify", "file") or "none")
    if args.limit:
        sel = sel[: args.limit]
    return sel


def sample(muts: list[Mutant], n: int, seed: int, stratify: str = "file") -> list[Mutant]:
    """A reproducible sample of n mutants. stratify=file (or operator, the operator family):
    every stratum gets its share n * size / total by largest remainder, at least one each when n
    allows, drawn at random within the stratum; none: a plain random sample."""
    rng = random.Random(seed)
    n = min(n, len(muts))
    if stratify == "none":
        out = rng.sample(muts, n)
    else:
        key = (lambda m: m.file) if stratify == "file" else (lambda m: m.operator.split(".")[0])
        strata: dict[str, list[Mutant]] = {}
        for m in muts:
            strata.setdefault(key(m), []).append(m)
        names = sorted(strata)
        total = len(muts)
        quota = {k: n * len(strata[k]) / total for k in names}
        take = {k: int(quota[k]) for k in names}
        if n >= len(names):
            for k in names:
                take[k] = max(1, take[k])
        left = n - sum(take.values())
        for k in sorted(names, key=lambda k: (-(quota[k] - int(quota[k])), k)):
            if left <= 0:
                break
            if take[k] < len(strata[k]):
                take[k] += 1
                left -= 1
        while sum(take.values()) > n:  # the minimum of one each overshot: trim the largest
            k = max(names, key=lambda k: (take[k], k))
            take[k] -= 1
        out = []
        for k in names:
            out.extend(rng.sample(strata[k], min(take[k], len(strata[k]))))
    out.sort(key=lambda m: (CORE_FILES.index(m.file), m.start))
    return out


# --------------------------------------------------------------------------------------------
# Jobs: a copy of the repository and a build directory each
# --------------------------------------------------------------------------------------------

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


def sync_tree(src_root: Path, dst_root: Path, sub: str = "", keep=()) -> int:
    """Makes dst_root/sub a copy of src_root/sub; copies only files whose bytes differ (so their
    timestamps, and the build, stay), deletes files that are not in the source. Returns changes."""
    changes = 0
    base = src_root / sub if sub else src_root
    wanted = set()
    for dirpath, dirnames, filenames in os.walk(base):
        rel_dir = os.path.relpath(dirpath, src_root)
        rel_dir = "" if rel_dir == "." else rel_dir
        dirnames[:] = [d for d in dirnames if not _skip(os.path.join(rel_dir, d) if rel_dir else d)]
        for fn in filenames:
            rel = os.path.join(rel_dir, fn) if rel_dir else fn
            if _skip(rel):
                continue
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
        for dirpath, dirnames, filenames in os.walk(dbase):
            rel_dir = os.path.relpath(dirpath, dst_root)
            rel_dir = "" if rel_dir == "." else rel_dir
            dirnames[:] = [d for d in dirnames if not _skip(os.path.join(rel_dir, d) if rel_dir else d)]
            for fn in filenames:
                rel = os.path.join(rel_dir, fn) if rel_dir else fn
                if not _skip(rel) and rel not in wanted:
                    (dst_root / rel).unlink()
                    changes += 1
    return changes


@dataclass
class TierTest:
    name: str
    command: list[str]
    cwd: str
    env: dict
    kind: str  # gtest, property, plain
    baseline_s: float = 0.0
    targets: list = field(default_factory=list)  # what ninja builds just before the test runs


CANARY_FILES = [f for f in CORE_FILES if f.endswith(".hpp")]


def mode_of(opts) -> str:
    return "common" if getattr(opts, "common_mode", False) else "overlay"


def compute_sensitivity(opts) -> dict:
    """Common mode: which object files hold code of which core header: one build of the tier's
    targets with a marker section in every function body of every core header (workdir/common/
    deps), then a scan of the objects. A mutant inside a function body of header F then rebuilds
    only the objects that hold F's code (core/src, the sanitized copies, the reference's double
    and MPFR instantiations, ...); every other object that includes F is byte-identical to the
    unmutated one, because the float code is instantiated once in core/src (extern templates)."""
    job = Job("deps", opts, mode="common")
    t0 = time.time()
    job.prepare(run_tests=False, canaries=True)
    table = {f: [] for f in CANARY_FILES}
    marks = {f: f".sams_canary_{CORE_FILES.index(f)}\0".encode() for f in CANARY_FILES}
    for obj in sorted(job.build.rglob("*.o")):
        data = obj.read_bytes()
        rel = str(obj.relative_to(job.build))
        for f, mark in marks.items():
            if mark in data:
                table[f].append(rel)
    (job.root / "sensitivity.json").write_text(json.dumps(table, indent=1) + "\n")
    job.log(f"sensitivity map in {time.time() - t0:.0f} s: " + ", ".join(f"{Path(f).name} {len(v)}" for f, v in table.items()))
    return table


# Properties of the fast tier (the properties issue): core-only, then reference-judged.
CORE_PROPERTIES = ["in1", "ovf1", "det1", "hull"]
REFERENCE_PROPERTIES = ["bm", "sz", "sc", "num"]

NINJA_OBJECT_RE = re.compile(r"^build (\S+\.o): CXX_COMPILER__(\w+?)_[A-Za-z]+ (\S+)", re.M)


def defined_symbols(objs, local=False) -> dict[str, str]:
    """Mangled name -> nm type letter of the symbols the objects define (global, weak and unique
    ones; with local=True also the local ones)."""
    out: dict[str, str] = {}
    objs = [str(o) for o in objs]
    for i in range(0, len(objs), 200):
        p = subprocess.run(["nm", "--defined-only", "-A"] + objs[i : i + 200], capture_output=True, text=True)
        for line in p.stdout.splitlines():
            parts = line.rsplit(" ", 2)
            if len(parts) != 3:
                continue
            _, kind, name = parts
            if local or kind.isupper() or kind in "uvwi":
                out.setdefault(name, kind)
    return out


def demangle(names) -> list[str]:
    names = list(names)
    if not names:
        return []
    p = subprocess.run(["c++filt"], input="\n".join(names) + "\n", capture_output=True, text=True)
    return p.stdout.splitlines() if p.returncode == 0 else names


class Job:
    def __init__(self, index, opts, mode: str | None = None):
        self.index = index
        self.opts = opts
        self.mode = mode or mode_of(opts)
        self.root = Path(opts.workdir) / self.mode / (index if isinstance(index, str) else f"job{index}")
        self.src = self.root / "src"
        self.ov = self.root / "ov"  # overlay mode: ov/core/include is SAMS_CORE_OVERLAY
        self.snapshot = Path(opts.workdir) / "snapshot"
        self.build = self.root / "build"
        self.tests: list[TierTest] = []
        self.targets: list[str] = []
        self.sensitivity = None
        self.excluded: dict[str, str] = {}
        self.baseline_total = 0.0
        self.core_objects: dict[str, str] = {}  # object (relative to build) -> target
        self.core_hashes: dict[str, str] = {}  # sams_core's objects, unmutated
        self.foreign: set[str] = set()  # sams symbols defined by the build's non-core objects
        self.symbol_check: dict = {}

    def log(self, msg):
        print(f"[{self.mode} job{self.index}] {msg}", file=sys.stderr, flush=True)

    def nice(self, cmd):
        return ["nice", "-n", str(self.opts.nice)] + cmd

    def mutant_path(self, f: str) -> Path:
        """Where the mutant of core file f is written: the overlay copy of core/include in overlay
        mode (core/src files, compiled only into the core, in the job's source copy)."""
        if self.mode == "overlay" and f.startswith("core/include/"):
            return self.ov / f
        return self.src / f

    def configure(self):
        want = str(self.ov / "core/include") if self.mode == "overlay" else ""
        cache = self.build / "CMakeCache.txt"
        have = None
        if cache.exists():
            m = re.search(r"^SAMS_CORE_OVERLAY:PATH=(.*)$", cache.read_text(errors="replace"), re.M)
            have = m.group(1) if m else ""
        if (self.build / "build.ninja").exists() and have == want:
            return
        subprocess.run(self.nice(["cmake", "-S", str(self.src), "-B", str(self.build), "-G", "Ninja",
                                  "-DCMAKE_BUILD_TYPE=Release", f"-DSAMS_CORE_OVERLAY={want}",
                                  f"-DSAMS_CORE_OVERLAY_DETAIL={OVERLAY_DETAIL}"]),
                       check=True, stdout=subprocess.DEVNULL)

    def prepare(self, run_tests=True, canaries=False):
        self.root.mkdir(parents=True, exist_ok=True)
        self.recover()
        n = sync_tree(self.snapshot, self.src, keep=CANARY_FILES if canaries else ())
        if self.mode == "overlay":
            n += sync_tree(self.snapshot, self.ov, "core/include")
        if canaries:
            for f in CANARY_FILES:
                text = canary_source((self.snapshot / f).read_text(), CORE_FILES.index(f))
                p = self.src / f
                if not p.exists() or p.read_text() != text:
                    p.parent.mkdir(parents=True, exist_ok=True)
                    p.write_text(text)
                    n += 1
        self.log(f"source copy {self.src}: {n} files updated")
        self.configure()
        t0 = time.time()
        for _ in range(2):  # a fresh build dir lists gtest cases and $<TARGET_FILE> only once built
            self.discover()
            r = self.ninja(["sams_core"] + self.targets, timeout=None)
            if r[0] != 0:
                raise SystemExit(f"job{self.index}: the unmutated tree does not build:\n{r[1][-3000:]}")
        self.log(f"baseline build {time.time() - t0:.0f} s")
        if self.mode == "overlay" and not canaries:
            self.scan_objects()
        if run_tests:
            self.baseline()

    def scan_objects(self):
        """Overlay mode, on the unmutated build: the objects compiled from core/src (by which
        target), the hashes of sams_core's (identical object code = equivalent mutant), and the
        symbols of namespace sams that the build's other objects define (a core object that
        defines one of them could lose it to the unmutated copy at link time)."""
        t0 = time.time()
        text = (self.build / "build.ninja").read_text()
        core_src = str(self.src / "core/src") + "/"
        self.core_objects = {}
        others = []
        for obj, target, source in NINJA_OBJECT_RE.findall(text):
            if source.startswith(core_src):
                self.core_objects[obj] = target
            elif (self.build / obj).exists():
                others.append(self.build / obj)
        self.core_hashes = {o: _sha(self.build / o) for o, t in self.core_objects.items() if t == "sams_core"}
        foreign = defined_symbols(others)
        self.foreign = {s for s in foreign if "4sams" in s}
        core_syms = defined_symbols([self.build / o for o in self.core_objects])
        names = dict(zip(core_syms, demangle(core_syms)))
        weak_detail = sorted(d for s, d in names.items() if core_syms[s] in "WVuvwi" and "sams::detail::" in d)
        renamed = sorted(d for s, d in names.items() if f"sams::{OVERLAY_DETAIL}::" in d)
        weak_sams = sorted(d for s, d in names.items() if core_syms[s] in "WVuvwi" and "sams::" in d
                           and f"sams::{OVERLAY_DETAIL}::" not in d)
        shared = sorted(names[s] for s in core_syms if s in self.foreign)
        # and the other direction: a sams symbol a core object uses but no core object defines
        # would be resolved by some other object (unmutated)
        p = subprocess.run(["nm", "-u"] + [str(self.build / o) for o in self.core_objects], capture_output=True, text=True)
        undefined = {l.split()[-1] for l in p.stdout.splitlines() if l.strip() and "4sams" in l.split()[-1]}
        all_core = defined_symbols([self.build / o for o in self.core_objects], local=True)
        outside = demangle(sorted(u for u in undefined if u not in all_core))
        self.symbol_check = {
            "core_objects": sorted(self.core_objects),
            "other_objects": len(others),
            "weak_sams_detail_symbols": weak_detail,
            "renamed_detail_symbols": len(renamed),
            "weak_sams_symbols_outside_detail": weak_sams,
            "shared_with_other_objects": shared,
            "used_but_defined_outside_core": outside,
        }
        self.log(f"objects scanned in {time.time() - t0:.1f} s: {len(self.core_objects)} core objects, "
                 f"{len(others)} others; weak sams::detail symbols in the core: {len(weak_detail)}; "
                 f"{OVERLAY_DETAIL} symbols: {len(renamed)}; weak sams:: symbols outside detail: {len(weak_sams)}; "
                 f"shared with other objects: {len(shared)}; sams symbols used but defined outside the core: {len(outside)}")
        if shared:
            self.log("core symbols also defined outside the core:\n  " + "\n  ".join(shared))

    def discover(self):
        """The fast tier: unit tests, the eight properties with their fast RC_PARAMS, corpus replay."""
        out = subprocess.run(["ctest", "--show-only=json-v1"], cwd=self.build, capture_output=True, text=True, check=True)
        info = json.loads(out.stdout)
        labels_of = {}
        tests = []
        for t in info.get("tests", []):
            props = {p["name"]: p["value"] for p in t.get("properties", [])}
            labels = props.get("LABELS", [])
            env = {}
            for e in props.get("ENVIRONMENT", []):
                k, _, v = e.partition("=")
                env[k] = v
            labels_of[t["name"]] = labels
            tests.append((t["name"], t.get("command", []), props.get("WORKING_DIRECTORY", str(self.build)), env, labels))
        self.tests = []
        targets = set()
        # unit: one run of each gtest executable (ctest runs each case as its own process)
        unit_exes = []
        for name, cmd, cwd, env, labels in tests:
            if "unit" in labels and cmd:
                if cmd[0] not in [u[0] for u in unit_exes]:
                    unit_exes.append((cmd[0], cwd, env))
        for exe, cwd, env in sorted(unit_exes):
            self.tests.append(TierTest(Path(exe).name, [exe, "--gtest_brief=1"], cwd, env, "gtest"))
            targets.add(Path(exe).name)
        if any(n.endswith("_NOT_BUILT") for n, *_ in tests):
            targets.add("sams_unit_tests")  # tests/CMakeLists.txt: builds every unit test
        if any("replay" in l and not c for n, c, w, e, l in tests):
            targets.add("sams")  # replay.properties.*: $<TARGET_FILE:sams> before it is built
        for n, c, w, e, l in tests:
            if "replay" in l and not c and n.startswith("fuzz_replay_"):
                targets.add(n[len("fuzz_"):])
        replay = [(n, c, w, e) for n, c, w, e, l in tests if "replay" in l and c]
        fuzz_replay = [x for x in replay if x[0].startswith("fuzz_replay_")]
        other_replay = [x for x in replay if not x[0].startswith("fuzz_replay_")]
        byname = {n: (c, w, e) for n, c, w, e, l in tests}
        props = []
        for g in CORE_PROPERTIES + REFERENCE_PROPERTIES:
            n = f"properties_{g}"
            if n in byname and not byname[n][0]:
                targets.add(n)  # not built yet: its command appears after the first build
            elif n in byname:
                c, w, e = byname[n]
                e = dict(e)
                if self.opts.noshrink:
                    e["RC_PARAMS"] = (e.get("RC_PARAMS", "") + " noshrink=1").strip()
                props.append(TierTest(n, c, w, e, "property"))
                targets.add(Path(c[0]).name)
        core_props = [p for p in props if p.name.split("_", 1)[1] in CORE_PROPERTIES]
        ref_props = [p for p in props if p.name.split("_", 1)[1] in REFERENCE_PROPERTIES]
        fuzz = []
        for n, c, w, e in fuzz_replay:
            target = n[len("fuzz_"):]
            if self.opts.fuzz_targets and target[len("replay_"):] not in self.opts.fuzz_targets:
                continue
            fuzz.append(TierTest(n, c, w, e, "plain"))
            targets.add(Path(c[0]).name)
        other = []
        for n, c, w, e in other_replay:
            other.append(TierTest(n, c, w, e, "plain"))
            targets.add(Path(c[0]).name)
            if "check_replay.py" in " ".join(c) or "sams" in Path(c[0]).name:
                targets.add("sams")
        # the CLI test scripts take $<TARGET_FILE:sams> as an argument
        for tt in other:
            for a in tt.command[1:]:
                if a.endswith("/bin/sams"):
                    targets.add("sams")
        targets.discard("python3")
        targets.discard(Path(sys.executable).name)
        # cheapest first: unit, fuzz replay, core properties, property replays, reference properties
        self.tests = self.tests + fuzz + core_props + other + ref_props
        self.targets = sorted(t for t in targets if not t.startswith("python"))
        # what each test needs built: the executables of its command line (bin/ of the build)
        bin_dir = (self.build / "bin").resolve()
        for tt in self.tests:
            need = []
            for a in tt.command:
                try:
                    pa = Path(a).resolve()
                except (OSError, RuntimeError):
                    continue
                if pa.parent == bin_dir and pa.name not in need:
                    need.append(pa.name)
            tt.targets = need or list(self.targets)

    def ninja(self, targets, timeout):
        """Builds the given targets; returns (returncode, log). 124: timeout."""
        cmd = self.nice(["ninja", "-C", str(self.build), f"-j{self.opts.build_jobs}"] + list(targets))
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, start_new_session=True)
        except subprocess.TimeoutExpired as e:
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
            return 124, out + f"\nninja timed out after {timeout:.0f} s"
        return p.returncode, p.stdout + p.stderr

    def run_test(self, t: TierTest, timeout: float):
        env = dict(os.environ)
        env.update(t.env)
        t0 = time.time()
        try:
            p = subprocess.Popen(self.nice(t.command), cwd=t.cwd, env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, text=True, errors="replace", start_new_session=True)
            try:
                out, _ = p.communicate(timeout=timeout)
                rc = p.returncode
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                out, _ = p.communicate()
                return "timeout", time.time() - t0, out or ""
        except OSError as e:
            return "error", time.time() - t0, str(e)
        return ("pass" if rc == 0 else "fail"), time.time() - t0, out

    def baseline(self):
        kept = []
        total = 0.0
        for t in self.tests:
            status, dt, out = self.run_test(t, timeout=self.opts.baseline_timeout)
            self.restore_corpus()
            if status != "pass":
                self.excluded[t.name] = f"{status} on the unmutated tree"
                self.log(f"baseline: {t.name} {status}, excluded from the tier\n{out[-1500:]}")
                continue
            t.baseline_s = dt
            total += dt
            kept.append(t)
        self.tests = kept
        self.baseline_total = total
        self.log(f"baseline tests {total:.1f} s: " + ", ".join(f"{t.name} {t.baseline_s:.1f}" for t in kept))

    def restore_corpus(self):
        sync_tree(self.snapshot, self.src, "corpus")

    def odr_check(self, since: float, checked: set) -> list[str]:
        """Core objects compiled for this mutant (modified after `since`) that define a symbol of
        namespace sams that a non-core object also defines."""
        objs = []
        for o in self.core_objects:
            p = self.build / o
            if o not in checked and p.exists() and p.stat().st_mtime >= since:
                objs.append(p)
                checked.add(o)
        if not objs:
            return []
        syms = defined_symbols(objs)
        return demangle(sorted(s for s in syms if s in self.foreign))

    def run_mutant(self, m: Mutant, stop_at_first=True) -> dict:
        t_start = time.time()
        path = self.mutant_path(m.file)
        original = (self.snapshot / m.file).read_text()
        assert hashlib.sha256(original.encode()).hexdigest() == m.src_sha, "snapshot differs from catalogue"
        rec = {"id": m.id, "file": m.file, "line": m.line, "col": m.col, "operator": m.operator,
               "note": m.note, "src_sha": m.src_sha, "job": self.index, "mode": self.mode,
               "excluded_tests": sorted(self.excluded)}
        if m.printing:
            rec["printing"] = True
        if self.mode == "overlay" and m.layout:
            rec["status"] = "not_applicable"
            rec["reason"] = (f"{m.layout} sizes a member array of a public type (types.hpp): mutated in the "
                             "core's headers only, the core and its callers would disagree on the struct's "
                             "layout (an ODR violation, not a bug of the core); run it with --common-mode")
            rec["wall_s"] = 0.0
            return rec
        selective = self.mode == "common" and self.opts.rebuild == "selective" and m.selective \
            and self.sensitivity is not None and m.file in self.sensitivity
        rec["rebuild"] = "overlay" if self.mode == "overlay" else ("selective" if selective else "full")
        stamp = path.stat()
        state = self.root / "mutant_in_progress.json"
        state.write_text(json.dumps({"file": m.file, "path": str(path), "mtime_ns": stamp.st_mtime_ns,
                                     "atime_ns": stamp.st_atime_ns, "selective": selective}))
        logs = []
        build_s = 0.0
        built = set()

        def build(targets):
            nonlocal build_s
            todo = [t for t in targets if t not in built]
            if not todo:
                return 0, ""
            left = max(1.0, self.opts.build_timeout - build_s)
            t0 = time.time()
            rc, log = self.ninja(todo, timeout=left)
            build_s += time.time() - t0
            logs.append(log)
            if rc == 0:
                built.update(todo)
            return rc, log

        def finish_build_stats():
            text = "".join(logs)
            rec["build_s"] = round(build_s, 1)
            rec["rebuilt"] = len(re.findall(r"Building CXX object", text))
            rec["linked"] = len(re.findall(r"Linking CXX executable", text))

        def build_failed(rc, log, target):
            if rc == 124:
                rec["status"] = "build_timeout"
            else:
                err = [l for l in log.splitlines() if "error:" in l or "undefined reference" in l]
                rec["build_error"] = (err[0] if err else log[-300:])[:300]
                rec["status"] = "build_error"
            rec["build_target"] = target

        try:
            path.write_text(m.apply(original))
            if selective:
                # the header keeps its timestamp, so ninja sees no change; the objects that hold its
                # code are deleted, so exactly those are compiled again (with the mutant)
                os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
                self.drop_objects(m.file)
            # the core first: a mutant that does not compile fails here, in seconds
            rc, log = build(["sams_core"])
            if rc != 0:
                build_failed(rc, log, "sams_core")
                finish_build_stats()
                return rec
            checked: set = set()
            odr: list[str] = []
            if self.mode == "overlay":
                changed = [o for o, h in self.core_hashes.items() if _sha(self.build / o) != h]
                rec["changed_objects"] = [Path(o).name for o in changed]
                odr += self.odr_check(t_start, checked)
                if not changed and self.opts.tce:
                    rec["status"] = "equivalent"
                    rec["equivalent_by"] = "identical object code"
                    finish_build_stats()
                    return rec
            test_s = 0.0
            budget = self.opts.mutant_timeout or (4 * self.baseline_total + 120)
            failures = []
            passed = []
            status = "survived"
            for t in self.tests:
                rc, log = build(t.targets)
                if rc != 0:
                    build_failed(rc, log, " ".join(t.targets))
                    rec["tests_passed_before"] = passed
                    finish_build_stats()
                    if odr:
                        rec["odr_shared"] = odr
                    return rec
                if self.mode == "overlay":
                    odr += self.odr_check(t_start, checked)
                left = budget - test_s
                limit = min(max(self.opts.test_timeout_min, self.opts.test_timeout_factor * t.baseline_s), max(left, 1))
                res, dt, out = self.run_test(t, timeout=limit)
                test_s += dt
                if res == "pass":
                    passed.append(t.name)
                    continue
                if res == "timeout":
                    failures.append({"test": t.name, "result": "timeout", "seconds": round(dt, 1)})
                    if status == "survived":
                        status = "timeout"
                else:
                    f = {"test": t.name, "result": "fail", "seconds": round(dt, 1)}
                    f.update(parse_failure(t, out))
                    failures.append(f)
                    if status in ("survived", "timeout") and not any(x["result"] == "fail" for x in failures[:-1]):
                        status = "killed"
                        rec["killed_by"] = f.get("case") and f"{t.name} ({f['case']})" or t.name
                        if "cases" in f:
                            rec["cases"] = f["cases"]
                # a failure of the golden hashes alone (a change detector) does not stop the run: the
                # next failing test says whether a requirement-checking test sees the mutant too
                if stop_at_first and (res == "timeout" or semantic_failures(failures)):
                    break
                if test_s > budget:
                    break
            finish_build_stats()
            rec["test_s"] = round(test_s, 1)
            rec["status"] = status
            rec["failures"] = failures
            rec["all_tests"] = not stop_at_first
            if odr:
                rec["odr_shared"] = sorted(set(odr))
            return rec
        finally:
            # the original text with a new timestamp: the next build compiles it again (the objects
            # now hold the mutant, and ninja must not take them for up to date)
            path.write_text(original)
            if selective:
                os.utime(path, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
                self.drop_objects(m.file)  # they hold the mutant: compiled again on the next build
            self.restore_corpus()
            state.unlink()
            rec["wall_s"] = round(time.time() - t_start, 1)

    def recover(self):
        """After an interrupted run: the file a mutant was written into gets its text and, for a
        selective mutant, its timestamp back, and the objects compiled from the mutant go."""
        state = self.root / "mutant_in_progress.json"
        if not state.exists():
            return
        st = json.loads(state.read_text())
        path = Path(st["path"]) if st.get("path") else self.src / st["file"]
        path.write_text((self.snapshot / st["file"]).read_text())
        if st["selective"]:
            os.utime(path, ns=(st["atime_ns"], st["mtime_ns"]))
            if self.sensitivity:
                self.drop_objects(st["file"])
            else:  # no map: make ninja rebuild everything that includes the file
                os.utime(path, None)
        self.log(f"restored {st['file']} after an interrupted mutant")
        state.unlink()

    def drop_objects(self, f):
        for rel in self.sensitivity.get(f, []):
            try:
                (self.build / rel).unlink()
            except FileNotFoundError:
                pass


def _sha(p: Path) -> str:
    try:
        return hashlib.sha256(p.read_bytes()).hexdigest()
    except FileNotFoundError:
        return ""


def parse_failure(t: TierTest, out: str) -> dict:
    info = {}
    failed = []
    for m in re.finditer(r"^\[  FAILED  \] ([A-Za-z_0-9/.]+\.[A-Za-z_0-9/]+)(?: \(|,|$)", out, re.M):
        if m.group(1) not in failed:
            failed.append(m.group(1))
    if failed:
        info["case"] = failed[0]
        info["cases_failed"] = failed
    # RapidCheck: "Falsifiable after N tests" inside the [ RUN ] block of each property
    per = {}
    for block in re.split(r"^\[ RUN      \] ", out, flags=re.M)[1:]:
        name = block.split("\n", 1)[0].strip()
        m = re.search(r"Falsifiable after (\d+) tests?(?: and (\d+) shrinks?)?", block)
        if m:
            per[name] = int(m.group(1))
    if per:
        info["falsified_after"] = per
        first = failed[0] if failed and failed[0] in per else next(iter(per))
        info["cases"] = per[first]
    m = re.search(r"Falsifiable after (\d+) tests?(?: and (\d+) shrinks?)?", out)
    if m and "cases" not in info:
        info["cases"] = int(m.group(1))
    m = re.search(r"(ERROR: AddressSanitizer: [\w-]+|runtime error: [^\n]{0,120}|Segmentation fault)", out)
    if m:
        info["sanitizer"] = m.group(1)
    tail = [l for l in out.splitlines() if l.strip()][-6:]
    info["tail"] = "\n".join(tail)[-600:]
    return info


# --------------------------------------------------------------------------------------------
# Results, report
# --------------------------------------------------------------------------------------------


def load_results() -> dict:
    res = {}
    if RESULTS.exists():
        for line in RESULTS.read_text().splitlines():
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue  # an interrupted write
            if r.get("kind") == "meta":
                continue
            # results written before the modes existed mutated core/include in place: common mode
            r.setdefault("mode", "common")
            res[(r["id"], r.get("src_sha"), r["mode"])] = r
    return res


def load_meta() -> dict:
    """last_run_meta.json: the tier of the last run, by mode (an older file is common mode's)."""
    path = HERE / "last_run_meta.json"
    if not path.exists():
        return {}
    data = json.loads(path.read_text())
    if data.get("kind") == "meta":
        return {"common": data}
    return data


def _diff_lines(diff: str) -> tuple[list[str], list[str]]:
    """The removed and the added lines of a mutant's diff, stripped: what the mutant changes,
    independent of where the code is."""
    minus = [l[1:].strip() for l in diff.splitlines() if l.startswith("-") and not l.startswith("---")]
    plus = [l[1:].strip() for l in diff.splitlines() if l.startswith("+") and not l.startswith("+++")]
    return minus, plus


def fingerprint(m: Mutant) -> dict:
    minus, plus = _diff_lines(m.diff)
    return {"file": m.file, "operator": m.operator, "removed": minus, "added": plus}


def load_equivalent_raw() -> dict:
    if EQUIVALENT.exists():
        data = json.loads(EQUIVALENT.read_text())
        return {k: v for k, v in data.items() if not k.startswith("_")}
    return {}


def load_equivalent(muts: list[Mutant] | None = None) -> tuple[dict, list[str]]:
    """equivalent.json: mutant id -> reason, or -> {"reason", "file", "operator", "removed", "added"}.
    An entry whose id is not in the catalogue any more (the code above it moved) is found again by
    its fingerprint: same file and operator, same removed and added lines (the nearest one to the
    old line if several match). Returns ({current id: reason}, [entries that match no mutant])."""
    raw = load_equivalent_raw()
    if muts is None:
        return {k: (v["reason"] if isinstance(v, dict) else v) for k, v in raw.items()}, []
    byid = {m.id: m for m in muts}
    out, stale = {}, []
    for k, v in raw.items():
        reason = v["reason"] if isinstance(v, dict) else v
        if k in byid and (not isinstance(v, dict) or not v.get("removed")
                          or _diff_lines(byid[k].diff) == (v["removed"], v["added"])):
            out[k] = reason
            continue
        if isinstance(v, dict) and v.get("removed") is not None:
            try:
                old_line = int(k.split(":")[1])
            except (IndexError, ValueError):
                old_line = 0
            hits = [m for m in muts if m.file == v["file"] and m.operator == v["operator"]
                    and _diff_lines(m.diff) == (v["removed"], v["added"]) and m.id not in out]
            if hits:
                best = min(hits, key=lambda m: abs(m.line - old_line))
                out[best.id] = reason + f" (entry {k}, found again by its diff)"
                continue
        stale.append(k)
    return out, stale


_lock = threading.Lock()
CHUNK = 25  # mutants of one file a job takes at a time


def append_result(rec):
    with _lock:
        with RESULTS.open("a") as f:
            f.write(json.dumps(rec, sort_keys=True) + "\n")
            f.flush()
            os.fsync(f.fileno())


def cmd_run(args):
    global RESULTS
    if getattr(args, "results", None):
        RESULTS = Path(args.results)
    mode = mode_of(args)
    muts = select(catalogue(), args)
    done = load_results()
    todo = [m for m in muts if (m.id, m.src_sha, mode) not in done or args.rerun]
    print(f"{mode} mode: {len(muts)} selected, {len(muts) - len(todo)} already have a result, {len(todo)} to run",
          file=sys.stderr)
    if not todo:
        return cmd_report(args) if args.report else 0
    t_run = time.time()
    workdir = Path(args.workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    snap = workdir / "snapshot"
    n = sync_tree(REPO, snap)
    print(f"snapshot of {REPO} in {snap}: {n} files updated", file=sys.stderr)
    # the catalogue was made from the repository; the snapshot must hold the same core/
    for f in sorted({m.file for m in todo}):
        sha = next(m.src_sha for m in todo if m.file == f)
        if hashlib.sha256((snap / f).read_bytes()).hexdigest() != sha:
            sys.exit(f"{f} changed while the snapshot was taken; run again")
    jobs = [Job(i, args) for i in range(args.jobs)]
    sensitivity = None
    if mode == "common" and args.rebuild == "selective" and any(m.selective for m in todo):
        sensitivity = compute_sensitivity(args)
    for j in jobs:
        j.sensitivity = sensitivity
    # Work comes in chunks of one file's mutants (so that a job recompiles the same translation
    # units again and again), at most CHUNK each, taken by whichever job is free: a job starts as
    # soon as its own copy is built, and the two jobs finish together.
    # --interleave N: blocks of N mutants per file in turn, so that a time-boxed run samples every file.
    by_file: dict[str, list[Mutant]] = {}
    for m in todo:
        by_file.setdefault(m.file, []).append(m)
    chunks: list[list[Mutant]] = []
    if args.interleave:
        lists = [list(v) for _, v in sorted(by_file.items(), key=lambda kv: CORE_FILES.index(kv[0]))]
        while any(lists):
            for ms in lists:
                if ms:
                    chunks.append(ms[: args.interleave])
                    del ms[: args.interleave]
    else:
        size = max(1, min(CHUNK, (len(todo) + len(jobs) - 1) // len(jobs)))
        for f, ms in sorted(by_file.items(), key=lambda kv: -len(kv[1])):
            chunks.extend(ms[i : i + size] for i in range(0, len(ms), size))
    pending = list(chunks)
    deadline = time.time() + args.time_budget if args.time_budget else None
    counter = {"done": 0, "ready": None}

    def write_meta(job: Job):
        meta = {"kind": "meta", "mode": mode, "time": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                "git": _git_describe(), "tests": [t.name for t in job.tests], "targets": job.targets,
                "test_targets": {t.name: t.targets for t in job.tests},
                "excluded_tests": job.excluded, "baseline_test_s": round(job.baseline_total, 1),
                "jobs": args.jobs, "prepare_s": round(time.time() - t_run, 1)}
        if mode == "overlay":
            meta["symbol_check"] = job.symbol_check
        all_meta = load_meta()
        all_meta[mode] = meta
        (HERE / "last_run_meta.json").write_text(json.dumps(all_meta, indent=2) + "\n")

    def worker(job: Job):
        job.prepare()
        with _lock:
            if counter["ready"] is None:
                counter["ready"] = time.time()
                write_meta(job)
        while True:
            with _lock:
                if not pending:
                    return
                chunk = pending.pop(0)
            for m in chunk:
                if deadline and time.time() > deadline:
                    job.log("time budget used up; stopping (resume with the same command)")
                    with _lock:
                        pending.clear()
                    return
                rec = job.run_mutant(m, stop_at_first=not args.all_tests)
                rec["time"] = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
                append_result(rec)
                with _lock:
                    counter["done"] += 1
                    k = counter["done"]
                job.log(f"{k}/{len(todo)} {m.id}: {rec['status']}"
                        f"{' by ' + rec['killed_by'] if rec.get('killed_by') else ''}"
                        f"{' (' + rec['equivalent_by'] + ')' if rec.get('equivalent_by') else ''}"
                        f" (build {rec.get('build_s', 0)} s, tests {rec.get('test_s', 0)} s, wall {rec.get('wall_s', 0)} s)"
                        f"{' ODR: ' + '; '.join(rec['odr_shared']) if rec.get('odr_shared') else ''}")

    _parallel([lambda j=j: worker(j) for j in jobs])
    t_ready = counter["ready"] or time.time()
    all_meta = load_meta()
    if mode in all_meta:  # the run's throughput, for the report's cost estimate
        all_meta[mode]["last_run"] = {"mutants": counter["done"], "jobs": args.jobs,
                                      "seconds": round(time.time() - t_ready, 1),
                                      "prepare_s": round(t_ready - t_run, 1), "all_tests": bool(args.all_tests)}
        (HERE / "last_run_meta.json").write_text(json.dumps(all_meta, indent=2) + "\n")
    print(f"{counter['done']} mutants in {time.time() - t_run:.0f} s ({t_ready - t_run:.0f} s until the first job was "
          f"ready; {args.jobs} jobs)", file=sys.stderr)
    if args.report:
        return cmd_report(args)
    return 0


def _parallel(calls):
    """Runs the calls in threads; re-raises the first failure (SystemExit included)."""
    errors = []

    def wrap(c):
        try:
            c()
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=wrap, args=(c,)) for c in calls]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]


def _git_describe():
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "core"], cwd=REPO, capture_output=True, text=True).stdout.strip()
        return {"commit": head, "core_modified": bool(dirty)}
    except OSError:
        return {}


COUNTED = ("killed", "survived", "timeout")
# Change detectors: tests that compare outputs with stored hashes. They kill any mutant that
# changes a bit of the demo vehicle's zones, including harmless ones; the report gives the kill
# rate with and without them (without: some test that checks a requirement fails).
GOLDEN = {"test_determinism": {"Determinism.GoldenHashes"}}


def semantic_failures(failures):
    out = []
    for f in failures or []:
        golden = GOLDEN.get(f["test"])
        cases = f.get("cases_failed")
        if golden and cases and set(cases) <= golden:
            continue
        out.append(f)
    return out


def _summarize(rs):
    c = {s: 0 for s in ("killed", "survived", "timeout", "build_error", "equivalent", "identical_code",
                        "not_applicable")}
    for r in rs:
        if r["status"] == "equivalent":  # identical object code (overlay mode)
            c["identical_code"] += 1
        elif r["equivalent"] and r["status"] != "killed":
            c["equivalent"] += 1
        else:
            c[r["status"]] = c.get(r["status"], 0) + 1
    counted = c["killed"] + c["survived"] + c["timeout"]
    c["counted"] = counted
    c["with_result"] = len(rs)
    c["killed_without_golden"] = sum(1 for r in rs if r["killed_without_golden"] and not r["equivalent"])
    c["kill_rate_without_golden"] = round(c["killed_without_golden"] / counted, 4) if counted else None
    c["kill_rate"] = round(c["killed"] / counted, 4) if counted else None
    c["detection_rate"] = round((c["killed"] + c["timeout"]) / counted, 4) if counted else None
    return c


def _mean(xs):
    xs = [x for x in xs if x is not None]
    return round(sum(xs) / len(xs), 1) if xs else None


def mode_report(mode, muts, results, equivalent, notes, meta, sanity) -> dict:
    """The report of one mode's results (a result of the other mode never enters it)."""
    byid = {m.id: m for m in muts}
    current = {}
    stale = 0
    for (mid, sha, md), r in results.items():
        if md != mode:
            continue
        m = byid.get(mid)
        if m is not None and m.src_sha == sha:
            current[mid] = r
        else:
            stale += 1
    rows = []
    for m in muts:
        r = current.get(m.id)
        if r is None:
            continue
        status = r["status"]
        if status == "build_timeout":
            status = "timeout"
        eq = m.id in equivalent
        rows.append({"id": m.id, "file": m.file, "operator": m.operator, "family": m.operator.split(".")[0],
                     "status": status, "equivalent": eq, "equivalent_reason": equivalent.get(m.id),
                     "equivalent_by": r.get("equivalent_by"), "printing": m.printing,
                     "killed_by": r.get("killed_by"), "cases": r.get("cases"), "note": m.note,
                     "build_s": r.get("build_s"), "test_s": r.get("test_s"), "wall_s": r.get("wall_s"),
                     "rebuilt": r.get("rebuilt"), "linked": r.get("linked"),
                     "changed_objects": r.get("changed_objects"), "odr_shared": r.get("odr_shared"),
                     "diff": m.diff, "failures": r.get("failures", []), "build_error": r.get("build_error"),
                     "reason": r.get("reason"), "all_tests": r.get("all_tests", False),
                     "killed_without_golden": status == "killed" and bool(semantic_failures(r.get("failures")))})
    counted_rows = [r for r in rows if not r["printing"]]
    printing_rows = [r for r in rows if r["printing"]]
    per_file = {}
    for f in CORE_FILES:
        rs = [r for r in rows if r["file"] == f]
        if rs:
            per_file[f] = _summarize(rs)
            if f in PRINTING_FILES:
                per_file[f]["printing"] = PRINTING_FILES[f]
    per_op = {op: _summarize([r for r in counted_rows if r["family"] == op]) for op in sorted({r["family"] for r in counted_rows})}
    per_variant = {op: _summarize([r for r in counted_rows if r["operator"] == op])
                   for op in sorted({r["operator"] for r in counted_rows})}
    killers = {}
    for r in counted_rows:
        if r["status"] == "killed" and not r["equivalent"]:
            k = (r["killed_by"] or "?").split(" (")[0]
            killers[k] = killers.get(k, 0) + 1
    kills_any = {}
    for r in counted_rows:
        if r["status"] == "killed" and not r["equivalent"] and r["all_tests"]:
            for f in r["failures"]:
                if f["result"] == "fail":
                    kills_any[f["test"]] = kills_any.get(f["test"], 0) + 1
    only_golden = [r["id"] for r in counted_rows if r["status"] == "killed" and not r["equivalent"] and not r["killed_without_golden"]]
    cat = [m for m in muts if not (mode == "overlay" and m.layout)]
    cat_per_file, cat_per_op, cat_per_variant = {}, {}, {}
    for m in muts:
        cat_per_file[m.file] = cat_per_file.get(m.file, 0) + 1
        fam = m.operator.split(".")[0]
        cat_per_op[fam] = cat_per_op.get(fam, 0) + 1
        cat_per_variant[m.operator] = cat_per_variant.get(m.operator, 0) + 1
    # cost: the wall time of a mutant (write, builds, tests, restore) on one job
    timed = [r for r in rows if r["status"] != "not_applicable"]
    wall = [r["wall_s"] if r["wall_s"] is not None else (r["build_s"] or 0) + (r["test_s"] or 0) for r in timed]
    by_status = {}
    for r, w in zip(timed, wall):
        k = "identical_code" if r["status"] == "equivalent" else r["status"]
        by_status.setdefault(k, []).append(w)
    cost = {
        "mutants_run": len(timed),
        "mean_build_s": _mean([r["build_s"] for r in timed]),
        "mean_test_s": _mean([r["test_s"] for r in timed]),
        "mean_wall_s": _mean(wall),
        "mean_wall_s_by_status": {k: _mean(v) for k, v in sorted(by_status.items())},
        "n_by_status": {k: len(v) for k, v in sorted(by_status.items())},
        "median_wall_s": sorted(wall)[len(wall) // 2] if wall else None,
        "catalogue_size": len(cat),
        "prepare_s": (meta or {}).get("prepare_s"),
        "last_run": (meta or {}).get("last_run"),
    }
    if wall:
        per = sum(wall) / len(wall)
        if mode == "common":
            # mutants outside a header function body rebuild every object that includes the file
            full = [m for m in cat if not m.selective and m.file.endswith(".hpp")]
            full_s = 300.0
            rc_path = HERE / "rebuild_cost.json"
            if rc_path.exists():
                vals = [v["seconds"] for k, v in json.loads(rc_path.read_text()).items() if not k.startswith("_") and k.endswith(".hpp")]
                full_s = max(vals) if vals else full_s
            cost["full_rebuild_mutants"] = len(full)
            cost["full_rebuild_s"] = full_s
            total = per * (len(cat) - len(full)) + full_s * len(full)
        else:
            total = per * len(cat)
        cost["estimated_full_catalogue_hours_1_job"] = round(total / 3600, 1)
        cost["estimated_full_catalogue_hours_2_jobs"] = round(total / 3600 / 2, 1)
    survivors = [r for r in counted_rows if r["status"] == "survived" and not r["equivalent"]]
    eq_killed = [r["id"] for r in rows if r["equivalent"] and r["status"] == "killed"]
    rep = {
        "mode": mode,
        "tier": (meta or {}).get("tests"),
        "excluded_tests": (meta or {}).get("excluded_tests"),
        "symbol_check": (meta or {}).get("symbol_check"),
        "catalogue": {"total": len(muts), "applicable": len(cat), "per_file": cat_per_file,
                      "per_operator": cat_per_op, "per_variant": dict(sorted(cat_per_variant.items()))},
        "overall": _summarize(counted_rows),
        "printing": {"files": PRINTING_FILES, **_summarize(printing_rows)},
        "per_file": per_file,
        "per_operator": per_op,
        "per_variant": per_variant,
        "killed_by": dict(sorted(killers.items(), key=lambda kv: -kv[1])),
        "kills_per_test": dict(sorted(kills_any.items(), key=lambda kv: -kv[1])),
        "killed_only_by_golden_hashes": [{"id": i, "diff": byid[i].diff, "why": notes.get(i)} for i in only_golden],
        "cost": cost,
        "stale_results": stale,
        "survivors": [{"id": r["id"], "operator": r["operator"], "note": r["note"], "diff": r["diff"],
                       "why": notes.get(r["id"]), "odr_shared": r["odr_shared"]} for r in survivors],
        "odr_suspects": [{"id": r["id"], "status": r["status"], "odr_shared": r["odr_shared"]} for r in rows if r["odr_shared"]],
        "timeouts": [{"id": r["id"], "diff": r["diff"], "failures": r["failures"]} for r in counted_rows if r["status"] == "timeout" and not r["equivalent"]],
        "equivalent": [{"id": r["id"], "reason": r["equivalent_reason"], "status": r["status"]} for r in rows if r["equivalent"]],
        "identical_code": [r["id"] for r in rows if r["status"] == "equivalent"],
        "not_applicable": [{"id": r["id"], "reason": r["reason"]} for r in rows if r["status"] == "not_applicable"],
        "equivalent_but_killed": eq_killed,
        "sanity": [s for s in sanity if s.get("mode", "common") == mode],
        "mutants": [{k: v for k, v in r.items() if k not in ("diff",)} for r in rows],
    }
    return rep


def load_sanity() -> list:
    path = HERE / "sanity.json"
    if not path.exists():
        return []
    data = json.loads(path.read_text())
    for s in data:
        s.setdefault("mode", "common")  # written before the modes existed: in-place mutation
    return data


def cmd_report(args):
    muts = catalogue()
    results = load_results()
    equivalent, equivalent_stale = load_equivalent(muts)
    notes = {}
    notes_path = HERE / "survivor_notes.json"
    if notes_path.exists():
        notes = {k: v for k, v in json.loads(notes_path.read_text()).items() if not k.startswith("_")}
    meta = load_meta()
    sanity = load_sanity()
    reps = {mode: mode_report(mode, muts, results, equivalent, notes, meta.get(mode), sanity) for mode in MODES}
    report = {
        "generated": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "git": _git_describe(),
        "about": "Top level: overlay mode (only the production float32 build mutated, the reference and "
                 "the tests intact), the measurement of issue 7. common_mode: the same catalogue with the "
                 "mutant in core/include itself (the reference carries the same bug). The two are never mixed.",
        **reps["overlay"],
        "equivalent_list_stale": sorted(equivalent_stale),
        "common_mode": reps["common"],
    }
    REPORT_JSON.write_text(json.dumps(report, indent=1) + "\n")
    REPORT_MD.write_text(render_md(report))
    o = report["overall"]
    print(f"wrote {REPORT_JSON} and {REPORT_MD}: overlay mode {o['with_result']} mutants with a result (printing "
          f"excluded), kill rate {o['kill_rate']}; common mode {reps['common']['overall']['with_result']}, kill rate "
          f"{reps['common']['overall']['kill_rate']}", file=sys.stderr)
    if report["equivalent_list_stale"]:
        print("equivalent.json has entries that match no mutant of the catalogue (the code changed; argue them again): "
              + ", ".join(report["equivalent_list_stale"]), file=sys.stderr)
    if args.fail_under is not None:
        rate = o["kill_rate"] or 0.0
        eq_killed = report["equivalent_but_killed"]
        if rate < args.fail_under or eq_killed:
            print(f"kill rate {rate} below {args.fail_under}" if rate < args.fail_under else
                  f"mutants marked equivalent were killed: {eq_killed}", file=sys.stderr)
            return 1
    return 0


def _pct(x):
    return "–" if x is None else f"{100 * x:.1f} %"


def _row(c):
    run = c["with_result"]
    return (f"{run} | {c['killed']} | {c['survived']} | {c['timeout']} | {c['equivalent']} | {c['identical_code']} | "
            f"{c['not_applicable']} | {c['build_error']} | {_pct(c['kill_rate'])} | {_pct(c['kill_rate_without_golden'])} |")


TABLE_HEAD = ("| catalogue | run | killed | survived | timeout | equivalent (argued) | identical code | "
              "not applicable | build error | kill rate | without golden |")
TABLE_RULE = "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
EMPTY = "0 |" + " |" * 7 + " – | – |"


def render_mode(rep, L, level="##", brief=False):
    o = rep["overall"]
    L.append(f"Fast tier: {', '.join('`' + t + '`' for t in (rep.get('tier') or []))}.\n")
    if rep.get("excluded_tests"):
        L.append("Excluded (failing on the unmutated tree): " + ", ".join(f"`{k}` ({v})" for k, v in rep["excluded_tests"].items()) + ".\n")
    L.append(f"**{o['killed']} killed of {o['counted']} counted mutants: kill rate {_pct(o['kill_rate'])}** "
             f"(detection {_pct(o['detection_rate'])}; {o['survived']} survived, {o['timeout']} timeout, "
             f"{o['equivalent']} argued equivalent, {o['identical_code']} with identical object code, "
             f"{o['not_applicable']} not applicable, {o['build_error']} build errors). Catalogue: "
             f"{rep['catalogue']['total']} mutants, {o['with_result']} with a result (status printing not counted).\n")
    L.append(f"Without the golden hashes (`Determinism.GoldenHashes`, a change detector that fails on any bit of "
             f"the demo zones): {o['killed_without_golden']} killed, **kill rate {_pct(o['kill_rate_without_golden'])}**; "
             f"{len(rep['killed_only_by_golden_hashes'])} mutants are killed by the golden hashes alone.\n")
    p = rep["printing"]
    if p["with_result"]:
        L.append(f"Status printing ({', '.join('`' + f + '`' for f in p['files'])}; not in the kill rate): "
                 f"{p['killed']} killed, {p['survived']} survived, {p['identical_code']} identical code, "
                 f"{p['build_error']} build errors of {p['with_result']}.\n")
    sc = rep.get("symbol_check")
    if sc:
        L.append(f"Link check of the unmutated overlay build ({len(sc['core_objects'])} core objects, "
                 f"{sc['other_objects']} others): weak `sams::detail` symbols in the core: "
                 f"{len(sc['weak_sams_detail_symbols'])}; helpers under `sams::{OVERLAY_DETAIL}`: "
                 f"{sc['renamed_detail_symbols']}; weak `sams::` symbols outside detail: "
                 f"{len(sc['weak_sams_symbols_outside_detail'])} (the float entry points' explicit instantiations); "
                 f"core symbols also defined by a non-core object: {len(sc['shared_with_other_objects'])}; sams "
                 f"symbols the core uses but does not define: {len(sc.get('used_but_defined_outside_core', []))}. "
                 f"Mutants whose core shares a sams symbol with a non-core object: {len(rep.get('odr_suspects') or [])}.\n")
    L.append(f"{level} Per file\n")
    L.append("| file " + TABLE_HEAD)
    L.append("| --- " + TABLE_RULE)
    for f, n in rep["catalogue"]["per_file"].items():
        c = rep["per_file"].get(f)
        name = f"`{f}`" + (" (printing, not counted)" if f in PRINTING_FILES else "")
        L.append(f"| {name} | {n} | " + (_row(c) if c else EMPTY))
    if not brief:
        L.append(f"\n{level} Per operator\n")
        L.append("| operator " + TABLE_HEAD)
        L.append("| --- " + TABLE_RULE)
        for fam, n in rep["catalogue"]["per_operator"].items():
            c = rep["per_operator"].get(fam)
            L.append(f"| **{fam}** | {n} | " + (_row(c) if c else EMPTY))
            for op, v in rep["catalogue"].get("per_variant", {}).items():
                if op.split(".")[0] != fam:
                    continue
                c = rep["per_variant"].get(op)
                L.append(f"| `{op}` | {v} | " + (_row(c) if c else EMPTY))
        L.append(f"\n{level} Killing tests\n")
        L.append("First killer: the first failing test in the tier's order (unit, fuzz replay, core-only properties, "
                 "property replays, reference-judged properties). Kills: mutants the test fails on at all "
                 "(only mutants run with every test, e.g. the sanity mutants).\n")
        L.append("| test | first killer of | kills |")
        L.append("| --- | ---: | ---: |")
        names = list(dict.fromkeys(list(rep["killed_by"]) + list(rep["kills_per_test"])))
        for k in names:
            L.append(f"| `{k}` | {rep['killed_by'].get(k, 0)} | {rep['kills_per_test'].get(k, 0)} |")
    if rep.get("sanity"):
        L.append(f"\n{level} Sanity mutations of the properties issue\n")
        L.append("Each run with every test of the tier (no stop at the first failure).\n")
        L.append("| mutation | id | result | first killer | every failing test (cases until the failure) |")
        L.append("| --- | --- | --- | --- | --- |")
        for s in rep["sanity"]:
            fails = "; ".join(
                f"`{f['test']}`" + (f" {f['case']}" if f.get("case") else "") + (f" after {f['cases']} cases" if f.get("cases") else "")
                + (" (timeout)" if f["result"] == "timeout" else "")
                for f in s.get("failures", []))
            L.append(f"| {s['name']} | `{s['id']}` | {s['status']} | {s.get('killed_by') or '–'} | {fails or '–'} |")
    c = rep["cost"]
    L.append(f"\n{level} Cost\n")
    if rep["mode"] == "overlay":
        by = ", ".join(f"{k} {v} s (n={c['n_by_status'][k]})" for k, v in c["mean_wall_s_by_status"].items())
        L.append(f"{c['mutants_run']} mutants run; wall time per mutant on one job (write, build sams_core, then "
                 f"the next test's targets just before it runs, tests, restore; ninja -j1, nice 10, shared 2-core "
                 f"machine): mean {c['mean_wall_s']} s, median {c['median_wall_s']} s; by result: {by}. "
                 f"The {c['catalogue_size']} applicable mutants take about {c.get('estimated_full_catalogue_hours_1_job')} h "
                 f"on one job, {c.get('estimated_full_catalogue_hours_2_jobs')} h with `--jobs 2`, plus the jobs' first "
                 f"build (a full build of the tier per job, once per work directory).\n")
        lr = c.get("last_run")
        if lr and lr.get("mutants"):
            L.append(f"Last run: {lr['mutants']} mutants in {lr['seconds']:.0f} s with {lr['jobs']} job(s) "
                     f"({lr['seconds'] / lr['mutants']:.1f} s per mutant of wall time), after {lr['prepare_s']:.0f} s "
                     f"of preparation.\n")
    else:
        L.append(f"{c['mutants_run']} mutants run; mean build {c['mean_build_s']} s, mean tests {c['mean_test_s']} s, "
                 f"mean wall {c['mean_wall_s']} s per mutant on one job. A mutant inside a function body of a header "
                 f"recompiles only the objects that hold that header's code (selective rebuild); the "
                 f"{c.get('full_rebuild_mutants')} mutants outside function bodies recompile every object that includes "
                 f"the file, ~{c.get('full_rebuild_s', 0):.0f} s each. The catalogue ({c.get('catalogue_size')} mutants) "
                 f"takes about {c.get('estimated_full_catalogue_hours_1_job')} h on one job, "
                 f"{c.get('estimated_full_catalogue_hours_2_jobs')} h with `--jobs 2`.\n")
    if rep.get("stale_results"):
        L.append(f"{rep['stale_results']} older results are for an earlier text of their file and are not counted.\n")
    if rep.get("odr_suspects"):
        L.append(f"\n{level} ODR suspects\n")
        L.append("Mutants whose compiled core defines a symbol of namespace sams that a non-core object also defines "
                 "(the linker may have kept the unmutated copy):\n")
        for s in rep["odr_suspects"]:
            L.append(f"- `{s['id']}` ({s['status']}): " + "; ".join(f"`{x}`" for x in s["odr_shared"]))
        L.append("")
    L.append(f"\n{level} Survivors\n")
    if not rep["survivors"]:
        L.append("None.\n")
    for s in rep["survivors"]:
        L.append(f"{level}# `{s['id']}`\n")
        if s.get("note"):
            L.append(f"{s['note']}.\n")
        L.append(f"Why it survives: {s.get('why') or 'not analysed'}\n")
        L.append("```diff\n" + s["diff"] + "```\n")
    if brief:
        return
    if rep.get("killed_only_by_golden_hashes"):
        L.append(f"\n{level} Killed by the golden hashes alone\n")
        L.append("Every requirement-checking test passes on these mutants; only the change detector fails.\n")
        for s in rep["killed_only_by_golden_hashes"]:
            L.append(f"{level}# `{s['id']}`\n")
            if s.get("why"):
                L.append(f"{s['why']}\n")
            L.append("```diff\n" + s["diff"] + "```\n")
    if rep["timeouts"]:
        L.append(f"\n{level} Timeouts\n")
        for s in rep["timeouts"]:
            L.append(f"- `{s['id']}` ({', '.join(f['test'] for f in s['failures'])})")
        L.append("")
    if rep["equivalent"]:
        L.append(f"\n{level} Equivalent mutants (equivalent.json)\n")
        L.append("| id | reason | result |")
        L.append("| --- | --- | --- |")
        for e in rep["equivalent"]:
            L.append(f"| `{e['id']}` | {e['reason']} | {e['status']} |")
    if rep.get("identical_code"):
        L.append(f"\n{level} Identical object code\n")
        L.append("The compiled production core (sams_core's objects) is byte-identical to the unmutated one: "
                 "equivalent by construction, no test run.\n")
        L.append(", ".join(f"`{i}`" for i in rep["identical_code"]) + "\n")
    if rep.get("not_applicable"):
        L.append(f"\n{level} Not applicable in overlay mode\n")
        for s in rep["not_applicable"]:
            L.append(f"- `{s['id']}`: {s['reason']}")
        L.append("")


def render_md(rep) -> str:
    L = []
    L.append("# Mutation testing of core/ (issue 7)\n")
    L.append(f"Generated {rep['generated']} from `{(rep.get('git') or {}).get('commit', '?')[:12]}` by "
             "`python3 reports/mutation/mutate.py report`. A mutant is one seeded bug in `core/`; it is "
             "*killed* when a test of the fast tier fails, *survived* when every test passes. Kill rate = "
             "killed / (killed + survived + timeout); mutants that do not compile, mutants whose compiled core is "
             "byte-identical to the unmutated one, mutants argued equivalent (`equivalent.json`) and mutants of "
             "status printing (`core/src/status.cpp`) are not counted. Detection rate also counts timeouts.\n")
    L.append("**Overlay mode** (the measurement): only the production float32 build is mutated (the core's "
             "translation units read their headers from a mutated copy of `core/include`, with namespace "
             "`sams::detail` renamed so no unmutated copy of a helper can be linked in); the tests, the properties, "
             "the fuzz harnesses and the double/MPFR reference compile against the unmutated headers.\n")
    render_mode(rep, L)
    if rep.get("equivalent_list_stale"):
        L.append("\n`equivalent.json` has entries that match no mutant of the catalogue (the code changed; argue them again): "
                 + ", ".join(f"`{i}`" for i in rep["equivalent_list_stale"]) + "\n")
    cm = rep.get("common_mode")
    if cm and cm["overall"]["with_result"]:
        L.append("\n# Common mode (experiment, `--common-mode`)\n")
        L.append("The mutant is written into `core/include` itself, so the reference's double and MPFR "
                 "instantiations carry the same bug as the float core: only oracles that do not share the "
                 "template (fixed expectations, independent geometry) can see it. Kept apart from the "
                 "measurement above.\n")
        render_mode(cm, L, level="##", brief=True)
    return "\n".join(L) + "\n"


# --------------------------------------------------------------------------------------------


# The six sanity mutations of the properties issue, found by what they change (ids move with
# the code): (name, file, operator, a removed line contains, an added line contains).
SANITY = [
    ("q_A dropped (q = q_B + q_num)", "core/include/sams/detail/safety_zone_impl.hpp", "delete.term",
     "radius->q = q_a + q_b + q_num;", "radius->q = q_b + q_num;"),
    ("0 candidate dropped from step 1* (interval_candidates)", "core/include/sams/detail/braking_model_impl.hpp",
     "delete.if", "if (lo < S(0) && S(0) < hi) {", None),
    ("cos for sin in T (make_motion)", "core/include/sams/detail/safety_zone_impl.hpp", "call.swap",
     "const S sh = sin(half);", "const S sh = cos(half);"),
    ("tan(beta/2) -> tan(beta) (emit_motion_points)", "core/include/sams/detail/safety_zone_impl.hpp",
     "special.tan_full_angle", "first.sin_half / first.cos_half", None),
    ("sector maximum rounded down (store_sector's ++whole removed)", "core/include/sams/detail/sampling_impl.hpp",
     "delete.incdec", "++whole;", None),
    ("s_j/v_j check removed (braking_time_too_long)", "core/include/sams/detail/vehicle_impl.hpp", "delete.if",
     "if (static_cast<W>(s) > W(kMaxCharacteristicTime) * static_cast<W>(v)) {", None),
]


def sanity_mutants(muts):
    found = []
    for name, f, op, removed, added in SANITY:
        hits = []
        for m in muts:
            if m.file != f or m.operator != op:
                continue
            minus = [l[1:] for l in m.diff.splitlines() if l.startswith("-") and not l.startswith("---")]
            plus = [l[1:] for l in m.diff.splitlines() if l.startswith("+") and not l.startswith("+++")]
            if any(removed in l for l in minus) and (added is None or any(added in l for l in plus)):
                hits.append(m)
        if len(hits) != 1:
            sys.exit(f"sanity mutant '{name}': {len(hits)} matches in the catalogue")
        found.append((name, hits[0]))
    return found


def cmd_sanity(args):
    """The six sanity mutants with every test of the tier (no stop at the first failure)."""
    pairs = sanity_mutants(catalogue())
    mode = mode_of(args)
    args.ids = [",".join(m.id for _, m in pairs)]
    args.all_tests = True
    args.rerun = True
    args.file = args.operator = args.exclude_file = None
    args.sample = args.limit = None
    report, args.report = args.report, False
    rc = cmd_run(args)
    res = load_results()
    out = [s for s in load_sanity() if s.get("mode") != mode]
    for name, m in pairs:
        r = res.get((m.id, m.src_sha, mode), {})
        out.append({"name": name, "id": m.id, "mode": mode, "status": r.get("status"), "killed_by": r.get("killed_by"),
                    "cases": r.get("cases"), "failures": [{k: v for k, v in f.items() if k != "tail"} for f in r.get("failures", [])],
                    "rebuild": r.get("rebuild"), "wall_s": r.get("wall_s"), "diff": m.diff})
    (HERE / "sanity.json").write_text(json.dumps(out, indent=1) + "\n")
    for o in out:
        if o["mode"] != mode:
            continue
        print(f"{o['name']}: {o['status']} by {o['killed_by']}; failing: "
              + ", ".join(f"{f['test']}{' ' + f['case'] if f.get('case') else ''}{' after ' + str(f['cases']) + ' cases' if f.get('cases') else ''}" for f in o["failures"]))
    if report:
        rc = cmd_report(args) or rc
    return rc


def _jobs_for(args):
    workdir = Path(args.workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    n = sync_tree(REPO, workdir / "snapshot")
    print(f"snapshot of {REPO} in {workdir / 'snapshot'}: {n} files updated", file=sys.stderr)
    return [Job(i, args) for i in range(args.jobs)]


def cmd_baseline(args):
    """Prepares the jobs (copy, configure, build) and runs the tier on the unmutated tree."""
    jobs = _jobs_for(args)
    _parallel([j.prepare for j in jobs])
    for j in jobs:
        print(json.dumps({"job": j.index, "mode": j.mode, "targets": j.targets, "excluded": j.excluded,
                          "tests": {t.name: {"seconds": round(t.baseline_s, 2), "targets": t.targets} for t in j.tests},
                          "total_s": round(j.baseline_total, 1), "symbol_check": j.symbol_check}, indent=1))
    return 0


def cmd_cost(args):
    """Rebuild cost of each core file: its timestamp is bumped and the tier's targets rebuilt (in
    overlay mode the overlay's copy of a header: only the core's TUs recompile)."""
    job = _jobs_for(args)[0]
    job.prepare(run_tests=False)
    rows = {"_what": f"{job.mode} mode: every target of the tier rebuilt after a core file's timestamp changed "
                     f"(mutate.py cost), ninja -j{args.build_jobs}, nice {args.nice}"}
    files = args.file or CORE_FILES
    for f in files:
        p = job.mutant_path(f)
        os.utime(p, None)
        t0 = time.time()
        rc, log = job.ninja(["sams_core"] + job.targets, timeout=None)
        rows[f] = {"seconds": round(time.time() - t0, 1), "rebuilt": len(re.findall(r"Building CXX object", log)),
                   "linked": len(re.findall(r"Linking CXX", log))}
        print(f, rows[f], file=sys.stderr, flush=True)
    out = HERE / ("rebuild_cost.json" if job.mode == "common" else "rebuild_cost_overlay.json")
    out.write_text(json.dumps(rows, indent=1) + "\n")
    return 0


def cmd_list(args):
    muts = select(catalogue(), args)
    for m in muts:
        extra = []
        if m.printing:
            extra.append("[printing]")
        if m.layout:
            extra.append(f"[layout: {m.layout}]")
        print(f"{m.id}\t{m.note}{' ' if m.note and extra else ''}{' '.join(extra)}")
        if args.verbose:
            print(m.diff)
    fam = {}
    for m in muts:
        fam[m.operator] = fam.get(m.operator, 0) + 1
    print(f"{len(muts)} mutants: " + ", ".join(f"{k} {v}" for k, v in sorted(fam.items())), file=sys.stderr)
    return 0


def cmd_show(args):
    byid = {m.id: m for m in catalogue()}
    for i in args.id:
        m = byid.get(i)
        if m is None:
            sys.exit(f"unknown id {i}")
        print(m.id, m.note)
        print(m.diff)
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)

    def selection(p):
        p.add_argument("--file", action="append", help="a core/ file (repeatable; a glob matches too)")
        p.add_argument("--operator", action="append", help="operator family or family.variant (repeatable)")
        p.add_argument("--ids", action="append", help="comma-separated mutant ids (repeatable)")
        p.add_argument("--limit", type=int, help="at most N mutants (after --sample)")
        p.add_argument("--sample", type=int, help="a reproducible sample of N mutants of the selection")
        p.add_argument("--stratify", choices=("file", "operator", "none"), default="file",
                       help="strata of --sample: every file (or operator family) gets its share (default file)")
        p.add_argument("--seed", type=int, default=7, help="seed of --sample")
        p.add_argument("--exclude-file", action="append", help="leave out mutants of this file (repeatable)")

    p = sub.add_parser("list")
    selection(p)
    p.add_argument("-v", "--verbose", action="store_true")
    p = sub.add_parser("show")
    p.add_argument("id", nargs="+")

    def job_options(p):
        p.add_argument("--common-mode", action="store_true",
                       help="the common-mode experiment: mutate core/include itself, so the reference (double, "
                            "MPFR) carries the same bug; default: overlay mode, only the float32 core mutated")
        p.add_argument("--jobs", type=int, default=1, help="parallel jobs, each with its own copy and build dir")
        p.add_argument("--build-jobs", type=int, default=1, help="ninja -j of each job")
        p.add_argument("--nice", type=int, default=10)
        p.add_argument("--workdir", default=str(DEFAULT_WORKDIR),
                       help="scratch copies and build dirs (WORKDIR/snapshot, WORKDIR/<mode>/jobN); kept for resuming")
        p.add_argument("--baseline-timeout", type=float, default=900)
        p.add_argument("--fuzz-targets", nargs="*", default=None,
                       help="fuzz replay targets of the tier, e.g. braking hull (default: every replay_* test)")
        p.add_argument("--shrink", dest="noshrink", action="store_false",
                       help="let RapidCheck shrink a counterexample (default noshrink=1: a kill needs no shrinking)")

    def mutant_options(p):
        p.add_argument("--build-timeout", type=float, default=1800, help="build seconds per mutant")
        p.add_argument("--rebuild", choices=("selective", "full"), default="selective",
                       help="common mode: selective: a mutant in a header function body recompiles only the objects "
                            "that hold that header's code (found with marker sections, see compute_sensitivity); "
                            "full: every object that includes the file")
        p.add_argument("--no-tce", dest="tce", action="store_false",
                       help="overlay mode: run the tests even when the compiled core is identical to the unmutated one")
        p.add_argument("--mutant-timeout", type=float, default=0, help="test time per mutant; default 4 x baseline + 120 s")
        p.add_argument("--test-timeout-factor", type=float, default=6.0)
        p.add_argument("--test-timeout-min", type=float, default=30.0)
        p.add_argument("--time-budget", type=float, default=0, help="stop taking new mutants after this many seconds")
        p.add_argument("--interleave", type=int, default=0,
                       help="take N mutants of each file in turn (a time-boxed run then samples every file)")
        p.add_argument("--report", action="store_true", help="write the report afterwards")
        p.add_argument("--fail-under", type=float, default=None,
                       help="with --report: exit 1 when overlay mode's kill rate is lower, or a mutant listed as "
                            "equivalent is killed")

    p = sub.add_parser("baseline")
    job_options(p)
    p = sub.add_parser("cost")
    job_options(p)
    p.add_argument("--file", action="append")
    p = sub.add_parser("run")
    selection(p)
    job_options(p)
    mutant_options(p)
    p.add_argument("--all-tests", dest="all_tests", action="store_true",
                   help="run every test of the tier on each mutant (builds every target), so that every killer "
                        "is known; default: stop at the first failing test")
    p.add_argument("--stop-at-first", dest="all_tests", action="store_false", help="the default")
    p.add_argument("--rerun", action="store_true", help="run mutants that already have a result")
    p.add_argument("--results", help="append to this file instead of reports/mutation/results.jsonl")
    p = sub.add_parser("sanity")
    job_options(p)
    mutant_options(p)
    p = sub.add_parser("report")
    p.add_argument("--fail-under", type=float, default=None,
                   help="exit 1 when overlay mode's kill rate is lower, or a mutant listed as equivalent is killed")
    args = ap.parse_args(argv)
    return {"list": cmd_list, "run": cmd_run, "report": cmd_report, "show": cmd_show,
            "baseline": cmd_baseline, "cost": cmd_cost, "sanity": cmd_sanity}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
