# SPDX-License-Identifier: MIT
"""Running mutants: the snapshot, the jobs side by side (threads, one copy and build each), the
work in chunks of one file's mutants, the time budget, results appended to the run's store and the
run's meta; and the commands that prepare or time the jobs (baseline, cost) or run the six sanity
mutants with every test (sanity)."""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import re
import sys
import threading
import time
from pathlib import Path

from .catalogue import catalogue, sanity_mutants, select
from .execute import run_mutant
from .job import Job, compute_sensitivity, mode_of
from .operators import Mutant
from .project import CORE_FILES, HERE, REPO, git_describe
from .report import cmd_report
from .store import Store, load_sanity
from .tree import sync_tree

CHUNK = 25  # mutants of one file a job takes at a time

_lock = threading.Lock()


def run_store(args) -> Store:
    """Where a run's results go: --store DIR; else, with --shard I/N, WORKDIR/shard-I-of-N (shards
    never write the same file, even in one work directory); else reports/mutation/. --results FILE
    replaces the store's results.jsonl."""
    shard = getattr(args, "shard", None)
    if getattr(args, "store", None):
        directory = Path(args.store)
    elif shard:
        directory = Path(args.workdir) / f"shard-{shard[0]}-of-{shard[1]}"
    else:
        directory = HERE
    return Store(directory, getattr(args, "results", None))


def cmd_run(args):
    store = run_store(args)
    mode = mode_of(args)
    muts = select(catalogue(), args)
    done = store.load_results()
    todo = [m for m in muts if (m.id, m.src_sha, mode) not in done or args.rerun]
    print(f"{mode} mode: {len(muts)} selected, {len(muts) - len(todo)} already have a result, {len(todo)} to run",
          file=sys.stderr)
    if not todo:
        return cmd_report(args, [store], out=store.dir) if args.report else 0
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
                "git": git_describe(), "tests": [t.name for t in job.tests], "targets": job.targets,
                "test_targets": {t.name: t.targets for t in job.tests},
                "excluded_tests": job.excluded, "baseline_test_s": round(job.baseline_total, 1),
                "jobs": args.jobs, "prepare_s": round(time.time() - t_run, 1)}
        if mode == "overlay":
            meta["symbol_check"] = job.symbol_check
        all_meta = store.load_meta()
        all_meta[mode] = meta
        store.write_meta(all_meta)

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
                rec = run_mutant(job, m, stop_at_first=not args.all_tests)
                rec["time"] = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
                store.append(rec)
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
    all_meta = store.load_meta()
    if mode in all_meta:  # the run's throughput, for the report's cost estimate
        all_meta[mode]["last_run"] = {"mutants": counter["done"], "jobs": args.jobs,
                                      "seconds": round(time.time() - t_ready, 1),
                                      "prepare_s": round(t_ready - t_run, 1), "all_tests": bool(args.all_tests)}
        store.write_meta(all_meta)
    print(f"{counter['done']} mutants in {time.time() - t_run:.0f} s ({t_ready - t_run:.0f} s until the first job was "
          f"ready; {args.jobs} jobs)", file=sys.stderr)
    if args.report:
        return cmd_report(args, [store], out=store.dir)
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



def cmd_sanity(args):
    """The six sanity mutants with every test of the tier (no stop at the first failure)."""
    pairs = sanity_mutants(catalogue())
    mode = mode_of(args)
    args.ids = [",".join(m.id for _, m in pairs)]
    args.all_tests = True
    args.rerun = True
    args.file = args.operator = args.exclude_file = args.shard = args.store = args.results = None
    args.sample = args.limit = None
    report, args.report = args.report, False
    rc = cmd_run(args)
    res = run_store(args).load_results()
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
