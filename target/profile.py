#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Where an Arm image's instructions go, by function, from a QEMU execution trace.

QEMU counts no cycles and has no profiler here; its `-d in_asm,exec,nochain` log lists each
translated block's instructions once and every execution of a block. This attributes each
executed instruction to the function that holds it (the image's symbols), follows calls by the
blocks' entry points (a block that starts a function is a call; one inside a function on the
stack is a return to it), and prints for every function its own instructions, those of it and
its callees, and its calls; `--under F` restricts the count to what runs below functions whose
name contains F and splits the library's share (soft-float, libm) by the core function calling it.

    python3 target/profile.py build/target/m4f/fixed_scenes.elf --machine mps2-an386 --under sampling_by
"""
import argparse
import bisect
import collections
import os
import re
import subprocess
import sys
import tempfile

TRACE = re.compile(r"Trace \d+: (0x[0-9a-f]+) \[[0-9a-f]+/([0-9a-f]+)/")


def symbols(elf: str, nm: str):
    out = subprocess.run([nm, "-C", "--defined-only", "-n", elf], capture_output=True, text=True, check=True).stdout
    syms = []
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1].lower() in "tw":
            syms.append((int(parts[0], 16) & ~1, parts[2]))
    return syms


def is_core(name: str) -> bool:
    """The project's functions; the rest is the toolchain's (libgcc's soft float, newlib's libm)."""
    return "sams::" in name or name.startswith("sams_")


def profile(log: str, syms, under: str | None):
    addrs = [a for a, _ in syms]
    blocks = {}  # host pointer of a translated block -> its instruction addresses
    collecting, pending = False, []
    own, total, calls = collections.Counter(), collections.Counter(), collections.Counter()
    below, lib_by_caller = collections.Counter(), collections.Counter()
    stack: list[int] = []
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("IN:"):
                collecting, pending = True, []
            elif collecting and line.startswith("0x"):
                pending.append(int(line.split(":")[0], 16))
            elif line.startswith("Trace"):
                m = TRACE.match(line)
                if not m:
                    continue
                host, pc = m.group(1), int(m.group(2), 16)
                if collecting:
                    blocks[host], collecting = pending, False
                ins = blocks.get(host)
                if ins is None:
                    continue
                i = bisect.bisect_right(addrs, pc) - 1
                if addrs[i] == pc:
                    stack.append(i)
                    calls[i] += 1
                elif i in stack:
                    while stack[-1] != i:
                        stack.pop()
                elif stack:
                    stack[-1] = i  # a tail call, or a jump into another function
                else:
                    stack.append(i)
                n = len(ins)
                own[i] += n
                for j in set(stack):
                    total[j] += n
                if under and any(under in syms[j][1] for j in stack):
                    below[i] += n
                    if not is_core(syms[i][1]):
                        caller = next((j for j in reversed(stack) if is_core(syms[j][1])), None)
                        lib_by_caller[(caller, i)] += n
    return own, total, calls, below, lib_by_caller


def short(name: str) -> str:
    return re.sub(r"\(.*", "", name)[:100]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("elf")
    ap.add_argument("--machine", default="mps2-an386", help="mps2-an386 (Cortex-M4F) or mps2-an500 (Cortex-M7)")
    ap.add_argument("--qemu", default="qemu-system-arm")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--log", help="an existing trace instead of running QEMU")
    ap.add_argument("--under", help="count only below functions whose name contains this")
    ap.add_argument("--top", type=int, default=30)
    ap.add_argument("--expect", action="append", default=[], metavar="NAME",
                    help="fail unless a function whose name contains NAME runs below --under (repeatable)")
    ap.add_argument("--expect-absent", action="append", default=[], metavar="NAME",
                    help="fail if a function whose name contains NAME runs below --under (repeatable)")
    ap.add_argument("--skip", help="report the test skipped (exit 77) with this reason")
    args = ap.parse_args()
    if args.skip:
        print(f"skipped: {args.skip}")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        log = args.log
        if log is None:
            log = os.path.join(tmp, "trace.txt")
            out = os.path.join(tmp, "out.txt")
            subprocess.run([args.qemu, "-M", args.machine, "-nographic", "-monitor", "none", "-serial", "none",
                            "-semihosting-config", "enable=on,target=native,chardev=c",
                            "-chardev", f"file,id=c,path={out}", "-kernel", args.elf,
                            "-d", "in_asm,exec,nochain", "-D", log], check=True, timeout=600)
        syms = symbols(args.elf, args.nm)
        own, total, calls, below, lib = profile(log, syms, args.under)
    print(f"{sum(own.values())} instructions executed")
    print(f"{'total':>10} {'own':>10} {'calls':>7}  function")
    for i, n in total.most_common(args.top):
        print(f"{n:10d} {own[i]:10d} {calls.get(i, 0):7d}  {short(syms[i][1])}")
    if args.under:
        print(f"\nbelow '{args.under}': {sum(below.values())} instructions")
        for i, n in below.most_common(args.top):
            print(f"{n:10d}  {short(syms[i][1])}")
        print("\nlibrary instructions by the core function calling them")
        for (c, i), n in lib.most_common(args.top):
            print(f"{n:10d}  {short(syms[i][1])[:24]:24s} <- {short(syms[c][1]) if c is not None else '?'}")
    failed = False
    for name in args.expect:
        if not any(name in syms[i][1] for i in below):
            print(f"FAIL: nothing named like '{name}' runs below '{args.under}'")
            failed = True
    for name in args.expect_absent:
        hits = [short(syms[i][1]) for i in below if name in syms[i][1]]
        if hits:
            print(f"FAIL: '{hits[0]}' runs below '{args.under}' ({sum(below[i] for i in below if name in syms[i][1])} instructions)")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
