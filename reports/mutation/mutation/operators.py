# SPDX-License-Identifier: MIT
"""The mutation operators: the Mutant record and the generic operators (relational, arithmetic,
logical, constants, calls, swapped arguments, deleted terms and statements) plus the hand-written
SPECIAL mutants, applied to the tokens of one file (catalogue_file)."""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

from .project import PRINTING_FILES
from .tokens import CLOSE, KEYWORDS, OPEN, match_backward, match_forward, spaced, tokenize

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
