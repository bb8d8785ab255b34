# SPDX-License-Identifier: MIT
"""A GitHub-flavoured Markdown table as an HTML table, for the evidence page (corpus/README.md's
findings). Only what that table uses: `\\|` and other backslash escapes, code spans (a `|` inside
one stays in its cell), links, **bold**. A row whose cell count differs from the header's is an
error with its line number, never a silently broken row.

Only the Python standard library is used.
"""
from __future__ import annotations

import html
import re
from typing import Callable

ESCAPABLE = set("\\`*_{}[]()#+-.!|<>~")
DELIMITER_CELL = re.compile(r"^:?-+:?$")
LINK = re.compile(r"\[([^\]]+)\]\(([^()\s]+)\)")
BOLD = re.compile(r"\*\*(.+?)\*\*")


class MarkdownTableError(ValueError):
    """A malformed table; the message starts with the 1-based line number."""


def code_span_end(s: str, i: int) -> int:
    """Index just past the code span opening at s[i] (a run of n backticks closed by a run of exactly
    n), or -1 when the run is not closed (then its backticks are literal)."""
    n = len(s[i:]) - len(s[i:].lstrip("`"))
    j = i + n
    while True:
        j = s.find("`" * n, j)
        if j < 0:
            return -1
        run = len(s[j:]) - len(s[j:].lstrip("`"))
        if run == n:
            return j + n
        j += run


def split_row(line: str, lineno: int) -> list[str]:
    """The raw cells of one table row. A bar separates cells unless it is escaped (`\\|`) or inside a
    code span; the optional bars at both ends delimit nothing."""
    s = line.strip()
    cells, cur, i = [], [], 0
    ended_on_bar = False
    while i < len(s):
        c = s[i]
        ended_on_bar = False
        if c == "\\" and i + 1 < len(s):
            cur.append(s[i:i + 2])
            i += 2
        elif c == "`":
            end = code_span_end(s, i)
            n = len(s[i:]) - len(s[i:].lstrip("`"))
            stop = end if end >= 0 else i + n
            cur.append(s[i:stop])
            i = stop
        elif c == "|":
            cells.append("".join(cur).strip())
            cur = []
            ended_on_bar = True
            i += 1
        else:
            cur.append(c)
            i += 1
    if not ended_on_bar:
        cells.append("".join(cur).strip())
    if s.startswith("|") and cells and cells[0] == "":
        cells = cells[1:]
    if not cells:
        raise MarkdownTableError(f"line {lineno}: a table row without cells")
    return cells


def inline(text: str, href: Callable[[str], str] = lambda h: h) -> str:
    """One cell's Markdown as HTML: code spans and backslash escapes first (their content is literal),
    then links and bold on the escaped rest."""
    held: list[str] = []

    def hold(fragment: str) -> str:
        held.append(fragment)
        return f"\x00{len(held) - 1}\x00"

    out, i = [], 0
    while i < len(text):
        c = text[i]
        if c == "\\" and i + 1 < len(text) and text[i + 1] in ESCAPABLE:
            out.append(hold(html.escape(text[i + 1])))
            i += 2
        elif c == "`":
            end = code_span_end(text, i)
            n = len(text[i:]) - len(text[i:].lstrip("`"))
            if end < 0:
                out.append(hold("`" * n))
                i += n
                continue
            body = text[i + n:end - n].replace("\\|", "|")
            if len(body) > 2 and body.startswith(" ") and body.endswith(" ") and body.strip():
                body = body[1:-1]
            out.append(hold(f"<code>{html.escape(body)}</code>"))
            i = end
        else:
            out.append(html.escape(c, quote=True))
            i += 1
    s = "".join(out)
    s = LINK.sub(lambda m: f"<a href='{html.escape(href(html.unescape(m.group(2))), quote=True)}'>{m.group(1)}</a>", s)
    s = BOLD.sub(r"<b>\1</b>", s)
    return re.sub("\x00(\\d+)\x00", lambda m: held[int(m.group(1))], s)


def parse_table(md: str, first_line: int = 1) -> tuple[list[str], list[list[str]]]:
    """Header and body cells of the first table in md (a header row, then a delimiter row, then the
    rows up to the first line that is not a row). first_line is md's line number in its file, for
    the error messages. Raises MarkdownTableError on a malformed table; no table gives ([], [])."""
    lines = md.splitlines()
    for k in range(len(lines) - 1):
        if lines[k].lstrip().startswith("|") and lines[k + 1].lstrip().startswith("|"):
            head = split_row(lines[k], first_line + k)
            delim = split_row(lines[k + 1], first_line + k + 1)
            if not all(DELIMITER_CELL.match(d) for d in delim):
                continue
            if len(delim) != len(head):
                raise MarkdownTableError(f"line {first_line + k + 1}: the delimiter row has {len(delim)} cells, "
                                         f"the header {len(head)}")
            body = []
            for j in range(k + 2, len(lines)):
                if not lines[j].lstrip().startswith("|"):
                    break
                row = split_row(lines[j], first_line + j)
                if len(row) != len(head):
                    raise MarkdownTableError(f"line {first_line + j}: {len(row)} cells, the header has {len(head)} "
                                             f"(an unescaped '|' outside a code span?)")
                body.append(row)
            return head, body
    return [], []


def section(md: str, heading: str) -> tuple[str, int]:
    """The text under the Markdown heading `heading` (any level) up to the next heading of the same or
    a higher level, and the file line number of its first line; ("", 1) when there is none."""
    lines = md.splitlines()
    for k, line in enumerate(lines):
        m = re.match(r"^(#+)\s+(.*?)\s*$", line)
        if m and m.group(2) == heading:
            level = len(m.group(1))
            end = next((j for j in range(k + 1, len(lines))
                        if re.match(rf"^#{{1,{level}}}\s", lines[j])), len(lines))
            return "\n".join(lines[k + 1:end]), k + 2
    return "", 1


def markdown_table(md: str, tid: str, first_line: int = 1, href: Callable[[str], str] = lambda h: h) -> str:
    """The first table of md as an HTML table with id tid ("" when md has none); href maps each link
    target (e.g. to where the page's bundle keeps the linked file)."""
    head, body = parse_table(md, first_line)
    if not head:
        return ""
    return (f"<table id='{html.escape(tid)}'><tr>" + "".join(f"<th>{inline(h, href)}</th>" for h in head) + "</tr>" +
            "".join("<tr>" + "".join(f"<td>{inline(c, href)}</td>" for c in r) + "</tr>" for r in body) + "</table>")
