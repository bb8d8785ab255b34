#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""ctest target.qemu (SPEC TGT-1): the fixed-scene program on Cortex-M4F and Cortex-M7 under QEMU
against the host build, every output bit compared, and the target figures in report.json.

  run_target.py --build BUILD --out OUT --host EXE --qemu QEMU [--skip REASON]

Builds the images (cmake --build BUILD --target sams_target), runs the host program and each
image (qemu-system-arm -icount shift=0: one instruction per virtual ns, deterministic), and
fails naming the first output that differs. Writes OUT/report.json, per target:
  instructions_per_cycle  one demo compute_zone, from SysTick under -icount (startup.cpp
                          calibrates instructions per tick on a loop of known length)
  ram_bytes               .data + .bss of the image (Vehicle, ZoneStorage, the program's state)
  vehicle_and_zone_storage_bytes  sizeof Vehicle + sizeof ZoneStorage (the 16 KiB goal of
                          issue 17), and bytes_by_array: where they are
  code_bytes              .text (code and constants) + .ARM.exidx; flash_bytes adds .data's image
  stack_bound_bytes       static worst case of the calls of prepare_vehicle and compute_zone (the
                          larger; with the calling thunk's frame, as painted), stack_bound.py over
                          -fstack-usage / -fcallgraph-info=su; the functions alone in
                          stack_bound_by_function
  painted_stack_bytes     the larger of the two measured by painting the stack in QEMU
  bit_identical           every non-comment output line equals the host's
Exit 77 (ctest: skipped) with --skip, when the cross compiler or QEMU is missing.
"""
from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import stack_bound  # noqa: E402

TARGETS = {"m4f": ("mps2-an386", "Cortex-M4F"), "m7": ("mps2-an500", "Cortex-M7")}
QEMU_TIMEOUT_S = 120
# What the core library may leave undefined (SPEC TGT-1: no heap, no stdio): libm, memset/memcpy,
# and the compiler runtime's soft-float helpers (libgcc: __aeabi_*, on M4F for double).
ALLOWED_UNDEFINED = re.compile(r"^(__aeabi_\w+|memcpy|memset|memmove|"
                               r"(sqrt|sin|cos|sincos|atan2|hypot|fabs|floor|ceil|nextafter|fma|ldexp|frexp|"
                               r"copysign|fmax|fmin|round|trunc|exp|log|pow|acos|asin|atan|tan)f?)$")


def bytes_by_array(text: str) -> dict[str, int]:
    """The program's '# bytes NAME N NAME N ...' line: Vehicle's and ZoneStorage's arrays."""
    m = re.search(r"^# bytes (.*)$", text, re.M)
    if not m:
        return {}
    words = m.group(1).split()
    return {words[i]: int(words[i + 1]) for i in range(0, len(words) - 1, 2)}


def outputs(text: str) -> list[str]:
    return [line for line in text.splitlines() if line and not line.startswith("#")]


def figures(text: str) -> dict[str, int]:
    found = {}
    for line in text.splitlines():
        if m := re.match(r"^# figure (\S+) (\S+) (\d+)$", line):
            found[f"{m.group(1)}.{m.group(2)}"] = int(m.group(3))
    return found


def first_difference(host: list[str], target: list[str]) -> str | None:
    for i, (a, b) in enumerate(zip(host, target)):
        if a != b:
            name = " ".join(a.split()[:2])
            return f"output {i + 1} '{name}': host {a.split()[-1]}, target {b.split()[-1]}"
    if len(host) != len(target):
        return f"{len(host)} outputs on the host, {len(target)} on the target"
    return None


def section_sizes(elf: Path) -> dict[str, int]:
    text = subprocess.run(["arm-none-eabi-size", "-A", "-d", str(elf)], check=True, capture_output=True,
                          text=True).stdout
    sizes = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
            sizes[parts[0]] = int(parts[1])
    return sizes


def undefined_symbols(library: Path) -> list[str]:
    text = subprocess.run(["arm-none-eabi-nm", "-u", str(library)], check=True, capture_output=True,
                          text=True).stdout
    return sorted({line.split()[-1] for line in text.splitlines() if line.strip().startswith("U ")})


def run_qemu(qemu: str, machine: str, elf: Path, out: Path) -> tuple[int, str, float]:
    out.unlink(missing_ok=True)
    start = time.monotonic()
    proc = subprocess.run([qemu, "-M", machine, "-nographic", "-monitor", "none", "-serial", "none",
                           "-icount", "shift=0", "-semihosting-config", "enable=on,target=native,chardev=c",
                           "-chardev", f"file,id=c,path={out}", "-kernel", str(elf)],
                          capture_output=True, text=True, timeout=QEMU_TIMEOUT_S)
    elapsed = time.monotonic() - start
    text = out.read_text() if out.exists() else ""
    if proc.stderr.strip():
        text += "\n# qemu stderr: " + proc.stderr.strip()
    return proc.returncode, text, elapsed


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--host", type=Path, required=True)
    ap.add_argument("--qemu", default="")
    ap.add_argument("--skip", default="")
    ap.add_argument("--no-build", action="store_true", help="use the images as they are")
    args = ap.parse_args()
    report_file = args.out / "report.json"
    # A report of an earlier run must not stand for this one (the evidence page reads it).
    report_file.unlink(missing_ok=True)
    if args.skip:
        print(f"target.qemu SKIPPED: {args.skip}")
        return 77
    if not args.no_build:
        subprocess.run(["cmake", "--build", str(args.build), "--target", "sams_target"], check=True)
    host_text = subprocess.run([str(args.host)], check=True, capture_output=True, text=True).stdout
    (args.out / "host.txt").write_text(host_text)
    host = outputs(host_text)
    report: dict = {"generated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "host_outputs": len(host),
                    "targets": {}}
    failures = []
    for cpu, (machine, core) in TARGETS.items():
        build = args.out / cpu
        elf = build / "fixed_scenes.elf"
        rc, text, seconds = run_qemu(args.qemu, machine, elf, args.out / f"{cpu}.txt")
        diff = first_difference(host, outputs(text))
        if rc != 0 or "# done ok" not in text:
            tail = "\n".join(text.splitlines()[-5:])
            failures.append(f"{cpu}: qemu exited {rc} without '# done ok':\n{tail}")
        if diff:
            failures.append(f"{cpu} ({core}) differs from the host: first at {diff}")
        fig = figures(text)
        sizes = section_sizes(elf)
        bounds = stack_bound.bounds(build, elf)
        sizeof = re.search(r"^# sizeof Vehicle (\d+) ZoneStorage (\d+)$", text, re.M)
        scan_path = re.search(r"^# scan_path (\w+)$", text, re.M)
        painted = {f: max(v for k, v in fig.items() if k.endswith(f"painted_stack_{f}"))
                   for f in ("prepare_vehicle", "compute_zone")} if fig else {}
        undefined = undefined_symbols(build / "libsams_core.a")
        entry = {
            "machine": machine,
            "core": core,
            "instructions_per_cycle": fig.get("demo.instructions_per_cycle"),
            "instructions_per_cycle_ngon8": fig.get("ngon8.instructions_per_cycle"),
            "instructions_by_step": {k.split(".instructions_", 1)[1]: v for k, v in fig.items()
                                     if k.startswith("demo.instructions_") and k != "demo.instructions_per_cycle"},
            "instructions_method": "SysTick at the processor clock under qemu -icount shift=0, "
                                   "calibrated in instructions per tick on a 2-instruction loop (startup.cpp)",
            "ram_bytes": sizes.get(".data", 0) + sizes.get(".bss", 0),
            "stack_reserved_bytes": sizes.get(".stack", 0),
            "code_bytes": sizes.get(".text", 0) + sizes.get(".ARM.exidx", 0),
            "flash_bytes": sizes.get(".text", 0) + sizes.get(".ARM.exidx", 0) + sizes.get(".data", 0),
            "vehicle_bytes": int(sizeof.group(1)) if sizeof else None,
            "zone_storage_bytes": int(sizeof.group(2)) if sizeof else None,
            # TGT-1's budget for a 540-sector, 8-point vehicle (issue 17): Vehicle and its
            # ZoneStorage together, and where the bytes are
            "vehicle_and_zone_storage_bytes": int(sizeof.group(1)) + int(sizeof.group(2)) if sizeof else None,
            "bytes_by_array": bytes_by_array(text),
            # step 3*'s path (float_filter, wide or wide_streamed: SAMS_SCAN_STREAMED, no work buffer)
            "scan_path": scan_path.group(1) if scan_path else None,
            # The calls as the program makes them (the thunks: the core function and the 8-byte
            # frame of the call), the figure the painted measurement is comparable with.
            "stack_bound_bytes": max(bounds["sams_target_run_prepare"], bounds["sams_target_run_zone"]),
            "stack_bound_by_function": bounds,
            "painted_stack_bytes": max(painted.values()) if painted else None,
            "painted_stack_by_function": painted,
            "core_undefined_symbols": undefined,
            "bit_identical": rc == 0 and diff is None,
            "qemu_seconds": round(seconds, 2),
        }
        # The painted figure includes the measured thunk's frame: compare it with the thunk's bound.
        for f, thunk in (("prepare_vehicle", "sams_target_run_prepare"), ("compute_zone", "sams_target_run_zone")):
            if painted.get(f, 0) > bounds[thunk]:
                failures.append(f"{cpu}: painted stack of {f} {painted[f]} B exceeds its static bound {bounds[thunk]} B")
        bad = [s for s in undefined if not ALLOWED_UNDEFINED.match(s)]
        if bad:
            failures.append(f"{cpu}: the core library needs {' '.join(bad)} (only libm, memset/memcpy and libgcc allowed)")
        report["targets"][cpu] = entry
        print(f"{cpu} ({machine}): {len(outputs(text))} outputs, bit_identical={entry['bit_identical']}, "
              f"{entry['instructions_per_cycle']} instructions per demo cycle, RAM {entry['ram_bytes']} B, "
              f"stack bound {entry['stack_bound_bytes']} B (painted {entry['painted_stack_bytes']} B)")
    report_file.write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {report_file}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
