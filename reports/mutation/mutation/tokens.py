# SPDX-License-Identifier: MIT
"""The C++ tokenizer the catalogue works on: tokens of a core file with comments, string and
character literals, preprocessor lines and static_assert(...) told apart, bracket matching, the
clang-format rule for binary operators, and the function bodies of a file."""
from __future__ import annotations

import re
from dataclasses import dataclass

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


def _match(toks: list[Tok], k: int, step: int, opening, closing) -> int:
    depth = 0
    j = k
    while 0 <= j < len(toks):
        if toks[j].kind == "punct" and toks[j].text in opening:
            depth += 1
        elif toks[j].kind == "punct" and toks[j].text in closing:
            depth -= 1
            if depth == 0:
                return j
        j += step
    raise ValueError("unbalanced brackets")


def match_forward(toks: list[Tok], k: int) -> int:
    """Index of the bracket closing toks[k]."""
    return _match(toks, k, 1, OPEN, CLOSE)


def match_backward(toks: list[Tok], k: int) -> int:
    """Index of the bracket opening toks[k]."""
    return _match(toks, k, -1, CLOSE, OPEN)


def spaced(src: str, t: Tok) -> bool:
    """A binary operator in clang-format layout: white space on both sides."""
    before = src[t.start - 1] if t.start > 0 else "\n"
    after = src[t.end] if t.end < len(src) else "\n"
    return before in " \t\n" and after in " \t\n"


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
