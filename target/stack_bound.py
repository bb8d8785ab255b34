#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Worst-case stack of a call into the core on the target, from the compiler's own figures.

Each function's frame comes from gcc's -fstack-usage (the "N bytes (static)" of every node that
-fcallgraph-info=su writes into a .ci file per translation unit), its callees from the .ci edges.
The core has no recursion and no dynamic frames (SPEC: no heap, no recursion), so the worst case
of a function is its frame plus the worst of its callees; a cycle, a dynamic frame or an indirect
call on the way is an error, not a guess. Callees that no .ci file defines are the compiler
runtime (libgcc's soft-double helpers) and newlib (libm, memcpy/memset): their frames are read
from the linked image's disassembly (push, vpush, sub sp: every decrement of sp in the function,
summed, an upper bound for code without loops that move sp), and their callees from its bl and
tail branches.

    stack_bound.py FIRMWARE_BUILD_DIR ELF [FUNCTION...]   prints {function: bytes} as JSON
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

NODE_RE = re.compile(r'^node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE_RE = re.compile(r'^edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME_RE = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)$")
# Entry points of the bound: the core's two calls (found by their demangled names, float
# instantiation, so that a changed signature still finds them) and the program's measured thunks.
DEFAULT_ROOTS = {
    "prepare_vehicle": re.compile(r"\bsams::prepare_vehicle\(.*\[with S = float\]$"),
    "compute_zone": re.compile(r"\bsams::compute_zone\(.*\[with S = float\]$"),
    "sams_target_run_prepare": "sams_target_run_prepare",
    "sams_target_run_zone": "sams_target_run_zone",
}


class StackError(Exception):
    pass


def bare(title: str) -> str:
    """The symbol of a .ci title: local nodes are "<file>:<symbol>", external ones "<symbol>"."""
    return title.rsplit(":", 1)[-1] if title.startswith("/") else title


class CallGraph:
    def __init__(self, build_dir: Path, elf: Path, objdump: str = "arm-none-eabi-objdump"):
        self.frames: dict[str, int] = {}      # symbol -> frame bytes (largest over TUs' copies)
        self.callees: dict[str, set[str]] = {}
        self.kind: dict[str, str] = {}        # symbol -> "su" (from the compiler) or "objdump"
        self.names: dict[str, str] = {}       # symbol -> demangled name (the label's first line)
        files = sorted(build_dir.rglob("*.ci"))
        if not files:
            raise StackError(f"no .ci files under {build_dir} (built without -fcallgraph-info=su?)")
        for path in files:
            self._read_ci(path)
        self._read_image(elf, objdump)

    def _read_ci(self, path: Path) -> None:
        for line in path.read_text().splitlines():
            if m := NODE_RE.match(line):
                title, label = m.groups()
                if f := FRAME_RE.search(label):
                    size, qualifier = int(f.group(1)), f.group(2)
                    if qualifier != "static":
                        raise StackError(f"{path.name}: {label.split(chr(92))[0]}: {qualifier} stack frame")
                    sym = bare(title)
                    self.frames[sym] = max(self.frames.get(sym, 0), size)
                    self.kind[sym] = "su"
                    self.names[sym] = label.split("\\n")[0]
                    self.callees.setdefault(sym, set())
            elif m := EDGE_RE.match(line):
                self.callees.setdefault(bare(m.group(1)), set()).add(bare(m.group(2)))

    def _read_image(self, elf: Path, objdump: str) -> None:
        """Frames and calls of the functions no .ci file defines, from the disassembly. Functions
        are keyed by address: the runtime's aliases (__aeabi_dadd = __adddf3) share one."""
        nm = objdump.replace("objdump", "nm")
        self.address: dict[str, int] = {}
        for line in subprocess.run([nm, str(elf)], check=True, capture_output=True, text=True).stdout.splitlines():
            parts = line.split()
            if len(parts) == 3 and parts[1] in "TtWw":
                self.address[parts[2]] = int(parts[0], 16) & ~1
        text = subprocess.run([objdump, "-d", "--no-show-raw-insn", str(elf)], check=True,
                              capture_output=True, text=True).stdout
        starts: list[int] = []
        body: dict[int, list[str]] = {}
        for line in text.splitlines():
            if m := re.match(r"^([0-9a-f]+) <([^>]+)>:$", line):
                starts.append(int(m.group(1), 16))
                body[starts[-1]] = []
            elif starts and re.match(r"^\s+[0-9a-f]+:", line):
                body[starts[-1]].append(line)
        starts.sort()

        def owner(addr: int) -> int:
            lo, hi = 0, len(starts) - 1
            while lo < hi:
                mid = (lo + hi + 1) // 2
                lo, hi = (mid, hi) if starts[mid] <= addr else (lo, mid - 1)
            return starts[lo]

        self.image: dict[int, tuple[int, set[int], bool]] = {}
        for start, lines in body.items():
            frame, calls, indirect = 0, set(), False
            for line in lines:
                m = re.match(r"^\s+[0-9a-f]+:\s+(\S+)\s*(.*)$", line)
                if not m:
                    continue
                op, args = m.group(1).split(".")[0], m.group(2)
                if op == "push" or (op == "stmdb" and args.startswith("sp!")):
                    frame += 4 * count_registers(args)
                elif op == "vpush":
                    frame += (8 if args.lstrip("{").startswith("d") else 4) * count_registers(args)
                elif op in ("sub", "subw") and re.match(r"sp, (sp, )?#\d+", args):
                    frame += int(args.split("#")[1].split()[0])
                elif op in ("str", "strd") and "[sp, #-" in args and "]!" in args:
                    frame += int(args.split("[sp, #-")[1].split("]")[0])
                elif op in ("sub", "mov") and args.startswith("sp,") and "#" not in args:
                    raise StackError(f"{start:#x}: sp set from a register ({line.strip()})")
                if op == "blx" and not args.startswith("0"):
                    indirect = True
                elif re.match(r"^(b|bl|blx|b[a-z]{2}|cbn?z)$", op):
                    if t := re.search(r"\b([0-9a-f]+) <", args):
                        target = owner(int(t.group(1), 16))
                        if target != start:  # a branch out of the function: a call or a tail call
                            calls.add(target)
            self.image[start] = (frame, calls, indirect)

    def symbol(self, root) -> str:
        """A root given as a symbol, or as a pattern of the demangled name (exactly one match)."""
        if isinstance(root, str):
            return root
        found = sorted({s for s, n in self.names.items() if root.search(n)})
        if len(found) != 1:
            raise StackError(f"{root.pattern}: {len(found)} functions match ({' '.join(found)[:200]})")
        return found[0]

    def bound(self, root) -> int:
        root = self.symbol(root)
        @lru_cache(maxsize=None)
        def worst(sym: str, depth: int) -> int:
            if depth > 200:
                raise StackError(f"call chain through {sym} deeper than 200: recursion?")
            if sym in self.kind:
                frame, callees = self.frames[sym], self.callees.get(sym, set())
            elif sym in self.address:
                return worst_at(self.address[sym], depth)
            elif sym == "__indirect_call":
                raise StackError("an indirect call on the path")
            else:
                raise StackError(f"{sym}: neither in a .ci file nor in the image")
            return frame + max((worst(c, depth + 1) for c in callees if c != sym), default=0)

        @lru_cache(maxsize=None)
        def worst_at(addr: int, depth: int) -> int:
            if depth > 200:
                raise StackError(f"call chain through {addr:#x} deeper than 200: recursion?")
            frame, callees, indirect = self.image[addr]
            if indirect:
                raise StackError(f"function at {addr:#x}: indirect call (from the image's disassembly)")
            return frame + max((worst_at(c, depth + 1) for c in callees), default=0)

        return worst(root, 0)


def count_registers(args: str) -> int:
    inner = args[args.index("{") + 1:args.index("}")]
    n = 0
    for part in inner.split(","):
        part = part.strip()
        if "-" in part:
            a, b = part.split("-")
            n += int(b[1:]) - int(a[1:]) + 1
        elif part:
            n += 1
    return n


def bounds(build_dir: Path, elf: Path, roots: dict[str, str] | None = None) -> dict[str, int]:
    graph = CallGraph(build_dir, elf)
    return {name: graph.bound(sym) for name, sym in (roots or DEFAULT_ROOTS).items()}


def main(argv: list[str]) -> int:
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    roots = {name: DEFAULT_ROOTS.get(name, name) for name in argv[3:]} or None
    try:
        by_function = bounds(Path(argv[1]), Path(argv[2]), roots)
    except StackError as e:
        print(f"stack_bound: {e}", file=sys.stderr)
        return 1
    print(json.dumps(by_function, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
