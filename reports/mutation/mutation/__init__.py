# SPDX-License-Identifier: MIT
"""Mutation testing of core/ (issue 7); mutate.py is the entry point and its docstring the manual.

project (paths, core files, modes) -> tokens (C++ tokens) -> operators (mutants of one file) ->
catalogue (every mutant, selection, shards, equivalent.json) -> tree, job (copies and builds) ->
execute (one mutant on a job) -> run (many mutants, jobs side by side) -> store (results.jsonl and
meta, merged across shards) -> report (the numbers) -> render (report.md); cli parses the command line.
"""
