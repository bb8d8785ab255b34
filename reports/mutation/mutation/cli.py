# SPDX-License-Identifier: MIT
"""The command line: list, show, run, sanity, report, baseline and cost with their options
(mutate.py's docstring is the manual), and the two commands that only read the catalogue."""
from __future__ import annotations

import argparse
import os
import sys

from .catalogue import catalogue, parse_shard, select
from .project import DEFAULT_WORKDIR
from .report import cmd_report
from .run import cmd_baseline, cmd_cost, cmd_run, cmd_sanity

def cmd_list(args):
    muts = select(catalogue(), args)
    for m in muts:
        extra = []
        if m.printing:
            extra.append("[printing]")
        if m.layout:
            extra.append(f"[layout: {m.layout}]")
        if args.id_only:
            print(m.id)
            continue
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


def _shard_arg(text):
    try:
        return parse_shard(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def main(argv=None, doc=None):
    """doc: the help text (mutate.py's docstring, the tool's manual)."""
    ap = argparse.ArgumentParser(description=doc or __doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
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
        p.add_argument("--shard", type=_shard_arg, default=None, metavar="I/N",
                       help="only shard I of N of the selection (a stable hash of the id; the N shards partition "
                            "it); default: the environment's SAMS_SHARD, else everything")

    p = sub.add_parser("list")
    selection(p)
    p.add_argument("-v", "--verbose", action="store_true")
    p.add_argument("--id-only", action="store_true", help="only the ids, one a line")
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
    p.add_argument("--store", help="result store (results.jsonl, last_run_meta.json; --report writes there too); "
                                   "default reports/mutation/, with --shard I/N WORKDIR/shard-I-of-N")
    p = sub.add_parser("sanity")
    job_options(p)
    mutant_options(p)
    p = sub.add_parser("report")
    p.add_argument("--fail-under", type=float, default=None,
                   help="exit 1 when overlay mode's kill rate is lower, or a mutant listed as equivalent is killed")
    p.add_argument("--merge", nargs="+", metavar="DIR",
                   help="the report of these result stores together (e.g. the shards of a run: WORKDIR/shard-I-of-N); "
                        "default: reports/mutation/'s")
    p.add_argument("--out", help="write report.json and report.md here (default reports/mutation/)")
    args = ap.parse_args(argv)
    if args.cmd in ("list", "run") and args.shard is None and os.environ.get("SAMS_SHARD"):
        try:  # the same as --shard; the flag wins
            args.shard = parse_shard(os.environ["SAMS_SHARD"])
        except ValueError as e:
            ap.error(f"SAMS_SHARD: {e}")
    return {"list": cmd_list, "run": cmd_run, "report": cmd_report, "show": cmd_show,
            "baseline": cmd_baseline, "cost": cmd_cost, "sanity": cmd_sanity}[args.cmd](args)
