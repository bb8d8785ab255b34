# SPDX-License-Identifier: MIT
"""The evidence bundle's target section (TGT-1, DET-1 across platforms): the figures that ctest
`target.qemu` (target/run_target.py) wrote into BUILD/target/report.json — per target (Cortex-M4F
on mps2-an386, Cortex-M7 on mps2-an500) code size, RAM, worst-case stack (static bound and
painted measurement), instructions per demo cycle and whether every output equals the host's bit
for bit. Nothing is measured here; a bundle made without that test says so."""
from __future__ import annotations

import html
import json
from pathlib import Path

COMMAND = "ctest --test-dir build -L target"


def step_target(build: Path) -> dict | None:
    """report.json of the last target.qemu run, or None when it has not run in this build."""
    f = build / "target" / "report.json"
    if not f.exists():
        return None
    report = json.loads(f.read_text())
    report["file"] = str(f)
    return report


def _cell(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "<b>no</b>"
    if isinstance(v, int):
        return f"{v:,}"
    return html.escape(str(v))


def target_html(report: dict | None, x86_instructions_per_cycle: float | None = None) -> str:
    out = ["<h2 id='target'>On target: Cortex-M4F and Cortex-M7 under QEMU (TGT-1)</h2>"]
    if not report:
        out.append(f"<p id='target-summary' class='not-judged'>no target report: <code>{COMMAND}</code> has not run "
                   "in this build (it needs gcc-arm-none-eabi and qemu-system-arm, scripts/deps.sh).</p>")
        return "".join(out)
    targets = report.get("targets", {})
    out.append(f"<p id='target-summary'>The fixed-scene program (<code>target/</code>: the demo vehicle and the "
               f"8-gon of <code>sams bench --n 8</code>, each with the demo box) on each machine, against the host "
               f"build's {_cell(report.get('host_outputs'))} outputs; from <code>{COMMAND}</code> "
               f"(<code>{html.escape(report.get('file', ''))}</code>, {_cell(report.get('generated'))}).</p>")
    rows = [
        ("machine", "machine"), ("bit-identical with the host", "bit_identical"),
        ("step 3*'s path (wide_streamed: no work buffer)", "scan_path"),
        ("instructions per demo cycle", "instructions_per_cycle"),
        ("instructions per 8-gon cycle", "instructions_per_cycle_ngon8"),
        ("code bytes (.text)", "code_bytes"), ("RAM bytes (.data + .bss)", "ram_bytes"),
        ("sizeof Vehicle", "vehicle_bytes"), ("sizeof ZoneStorage", "zone_storage_bytes"),
        ("Vehicle + ZoneStorage", "vehicle_and_zone_storage_bytes"),
        ("stack bound bytes (static, -fstack-usage)", "stack_bound_bytes"),
        ("painted stack bytes (measured)", "painted_stack_bytes"),
    ]
    names = list(targets)
    out.append("<table id='target-table'><tr><th>figure</th>" +
               "".join(f"<th>{html.escape(n)} ({html.escape(targets[n].get('core', ''))})</th>" for n in names) + "</tr>")
    for label, key in rows:
        out.append(f"<tr><td>{label}</td>" + "".join(
            f"<td class='{('pass' if targets[n].get(key) else 'fail') if key == 'bit_identical' else ''}'>"
            f"{_cell(targets[n].get(key))}</td>" for n in names) + "</tr>")
    out.append("</table>")
    arrays = sorted({a for n in names for a in (targets[n].get("bytes_by_array") or {})},
                    key=lambda a: (not a.startswith("Vehicle"), a))
    if arrays:
        out.append("<table id='target-bytes'><tr><th>bytes of</th>" +
                   "".join(f"<th>{html.escape(n)}</th>" for n in names) + "</tr>")
        for a in arrays:
            out.append(f"<tr><td><code>{html.escape(a)}</code></td>" + "".join(
                f"<td>{_cell((targets[n].get('bytes_by_array') or {}).get(a))}</td>" for n in names) + "</tr>")
        out.append("</table>")
    if x86_instructions_per_cycle:
        out.append(f"<p id='target-x86'>x86-64 for comparison: {x86_instructions_per_cycle:,.0f} instructions per "
                   "<code>sams bench --n 8</code> cycle (callgrind, the benchmark section).</p>")
    for n in names:
        t = targets[n]
        out.append(f"<details><summary>{html.escape(n)}: method and details</summary><p>"
                   f"{html.escape(t.get('instructions_method', ''))}. Stack bound per function: "
                   f"{html.escape(json.dumps(t.get('stack_bound_by_function')))}; painted: "
                   f"{html.escape(json.dumps(t.get('painted_stack_by_function')))}. Per step (demo): "
                   f"{html.escape(json.dumps(t.get('instructions_by_step')))}. The core library's undefined symbols "
                   f"(<code>arm-none-eabi-nm -u</code>): <code>{html.escape(' '.join(t.get('core_undefined_symbols', [])))}"
                   "</code>.</p></details>")
    return "".join(out)
