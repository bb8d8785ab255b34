# SPDX-License-Identifier: MIT
"""The catalogue: every mutant of the core files (ids, diffs, which ones a selective rebuild or the
overlay's struct layout concerns), the selection a command works on (--file, --operator, --ids,
--sample, --limit, then --shard), the mutants equivalent.json argues equivalent, and the six
sanity mutants of the properties issue."""
from __future__ import annotations

import difflib
import fnmatch
import hashlib
import json
import random
import re
import sys
from pathlib import Path

from .operators import Mutant, catalogue_file
from .project import CORE_FILES, EQUIVALENT, REPO
from .tokens import KEYWORDS, OPEN, function_bodies, match_forward, tokenize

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
    if getattr(args, "shard", None):  # last: the shards partition exactly the selected list
        sel = in_shard(sel, args.shard)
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


def parse_shard(text: str) -> tuple[int, int]:
    """'I/N' (1 <= I <= N) -> (I, N)."""
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise ValueError(f"shard {text!r}: expected I/N, e.g. 2/4") from None
    if not 1 <= i <= n:
        raise ValueError(f"shard {text!r}: I must be between 1 and N")
    return i, n


def shard_of(mutant_id: str, n: int) -> int:
    """The shard (1..n) of a mutant: a stable hash of its id (SHA-256, not Python's salted hash()),
    so a mutant is in the same shard on every machine, in every run and whatever else is selected;
    a shard resumes its own mutants after an interruption."""
    return int(hashlib.sha256(mutant_id.encode()).hexdigest()[:16], 16) % n + 1


def in_shard(muts: list[Mutant], shard: tuple[int, int]) -> list[Mutant]:
    """Shard I of N of a selection, in the selection's order. The N shards partition it."""
    i, n = shard
    return [m for m in muts if shard_of(m.id, n) == i]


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
