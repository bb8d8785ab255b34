#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The evidence page's Markdown table renderer (reports/markdown_table.py) and the table it renders,
corpus/README.md's findings: a `|` in a code span or escaped as `\\|` stays in its cell, a row
with the wrong cell count is refused with its line number, links and code render; every row of the
real table has the header's cell count, links a note that exists, and every path the table and its
notes cite exists; every kept input is cited by a note; every open finding states its numbers."""
import re
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "reports"))

import evidence  # noqa: E402
from markdown_table import MarkdownTableError, inline, markdown_table, parse_table, section, split_row  # noqa: E402

README = ROOT / "corpus" / "README.md"
CITED_PATH = re.compile(r"`(corpus/[^`<>*]+)`")
NOTE_LINK = re.compile(r"\]\((notes/[^)]+)\)")


def findings():
    body, first = section(README.read_text(), "Findings")
    return parse_table(body, first)


class SplitRow(unittest.TestCase):
    def test_bar_inside_a_code_span_stays_in_its_cell(self):
        self.assertEqual(split_row("| `a | b` | c |", 1), ["`a | b`", "c"])

    def test_escaped_bar_stays_in_its_cell(self):
        self.assertEqual(split_row(r"| \|x\| <= 1 | c |", 1), [r"\|x\| <= 1", "c"])

    def test_double_backtick_span_with_a_backtick_and_a_bar(self):
        self.assertEqual(split_row("| ``a ` | b`` | c |", 1), ["``a ` | b``", "c"])

    def test_unclosed_backtick_is_literal_and_the_bar_splits(self):
        self.assertEqual(split_row("| a ` b | c |", 1), ["a ` b", "c"])

    def test_empty_cells_and_no_outer_bars(self):
        self.assertEqual(split_row("| a |  |", 1), ["a", ""])
        self.assertEqual(split_row("a | b", 1), ["a", "b"])


class Table(unittest.TestCase):
    MD = ("intro\n"
          "| id | what |\n"
          "| --- | :-: |\n"
          "| one | `x | y` and \\|v\\| |\n"
          "| two | [note](notes/two.md) **bold** <tag> & |\n")

    def test_cells_render_code_escapes_links_bold_and_escape_html(self):
        head, body = parse_table(self.MD)
        self.assertEqual(head, ["id", "what"])
        self.assertEqual(len(body), 2)
        out = markdown_table(self.MD, "t", href=lambda h: "copied/" + h)
        self.assertIn("<td><code>x | y</code> and |v|</td>", out)
        self.assertIn("<a href='copied/notes/two.md'>note</a> <b>bold</b> &lt;tag&gt; &amp;", out)
        self.assertEqual(out.count("<tr>"), 3)

    def test_a_short_row_is_refused_with_its_line_number(self):
        md = self.MD + "| three |\n"
        with self.assertRaisesRegex(MarkdownTableError, r"^line 16: 1 cells, the header has 2"):
            parse_table(md, first_line=11)

    def test_an_unescaped_bar_is_refused_not_rendered_as_a_broken_row(self):
        md = self.MD + "| four | abs: |x| |\n"
        with self.assertRaisesRegex(MarkdownTableError, r"^line 6: 4 cells"):
            markdown_table(md, "t")

    def test_a_delimiter_row_of_the_wrong_width_is_refused(self):
        with self.assertRaisesRegex(MarkdownTableError, r"^line 2: the delimiter row has 1 cells"):
            parse_table("| a | b |\n| --- |\n| 1 | 2 |\n")

    def test_no_table_renders_nothing(self):
        self.assertEqual(markdown_table("text only\n", "t"), "")

    def test_code_span_content_is_literal(self):
        self.assertEqual(inline("`**a** [b](c) \\|`"), "<code>**a** [b](c) |</code>")

    def test_section_stops_at_the_next_heading_of_its_level(self):
        body, first = section("# A\n## Findings\nx\n### sub\ny\n## Next\nz\n", "Findings")
        self.assertEqual((body, first), ("x\n### sub\ny", 3))


class CorpusFindings(unittest.TestCase):
    def test_every_row_has_the_header_cell_count(self):
        head, body = findings()  # raises with the line number otherwise
        self.assertGreaterEqual(len(head), 5)
        self.assertGreater(len(body), 0)
        for row in body:
            self.assertEqual(len(row), len(head), row)

    def test_ids_are_unique_and_each_row_links_its_existing_note(self):
        head, body = findings()
        ids = [r[head.index("id")] for r in body]
        self.assertEqual(len(ids), len(set(ids)), "duplicate finding ids")
        for fid, row in zip(ids, body):
            note = row[head.index("note")]
            self.assertIn(f"(notes/{fid}.md)", note, f"{fid}: the note is notes/<id>.md")
            self.assertTrue((ROOT / "corpus" / "notes" / f"{fid}.md").is_file(), fid)

    def test_every_open_finding_states_its_numbers(self):
        head, body = findings()
        opened = [r for r in body if r[head.index("status")].startswith("open")]
        # Every status is "open…" or "fixed…"/"resolved…": the check below must see each open one.
        self.assertEqual(len(opened) + sum(not r[head.index("status")].startswith("open") for r in body), len(body))
        for row in opened:
            numbers = row[head.index("numbers")]
            self.assertRegex(numbers, r"\d", f"{row[0]}: an open finding needs its numbers")

    def test_every_cited_path_exists(self):
        texts = {README: README.read_text()}
        for link in NOTE_LINK.findall(README.read_text()):
            texts[README.parent / link] = (README.parent / link).read_text()
        for path, text in texts.items():
            for cited in CITED_PATH.findall(text):
                self.assertTrue((ROOT / cited).exists(), f"{path.name} cites {cited}, which does not exist")

    def test_every_kept_input_is_cited_by_a_finding(self):
        cited = set()
        for link in NOTE_LINK.findall(README.read_text()):
            cited.update(CITED_PATH.findall((README.parent / link).read_text()))
        kept = [p for d in ("regressions", "open") for p in (ROOT / "corpus" / d).rglob("*")
                if p.is_file() and p.suffix != ".md"]
        self.assertGreater(len(kept), 0)
        missing = [str(p.relative_to(ROOT)) for p in kept if str(p.relative_to(ROOT)) not in cited]
        self.assertEqual(missing, [], "inputs without a finding's note")

    def test_the_evidence_page_renders_it_and_copies_the_notes(self):
        head, body = findings()
        with tempfile.TemporaryDirectory() as out:
            page = evidence.findings_table(Path(out))
            self.assertTrue(page.startswith("<table id='findings-table'>"))
            self.assertEqual(page.count("<tr>"), len(body) + 1)
            self.assertNotIn("`", page)
            for row in body:
                self.assertIn(f"href='notes/{row[0]}.md'", page)
                self.assertTrue((Path(out) / "notes" / f"{row[0]}.md").is_file(), row[0])


if __name__ == "__main__":
    unittest.main()
