#!/usr/bin/env python3
"""One malformed-input case: `expect_error.py SAMS STATUS ARGS...` runs `SAMS ARGS...` and checks
the bad-input contract of SPEC §5: exit status 2, exactly one JSON object on stdout whose "status"
is STATUS and whose "message" is a sentence, exactly one non-empty line on stderr, no crash."""
import json
import subprocess
import sys


def main() -> int:
    sams, expected, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    run = subprocess.run([sams, *args], capture_output=True, timeout=50)
    out = run.stdout.decode("utf-8", "replace")
    err = run.stderr.decode("utf-8", "replace")
    problems = []
    if run.returncode < 0:
        problems.append(f"killed by signal {-run.returncode}")
    elif run.returncode != 2:
        problems.append(f"exit status {run.returncode}, expected 2")
    try:
        doc = json.loads(out)
    except ValueError as e:
        doc = None
        problems.append(f"stdout is not one JSON object ({e})")
    if doc is not None:
        if not isinstance(doc, dict):
            problems.append("stdout JSON is not an object")
        elif doc.get("status") != expected:
            problems.append(f"status {doc.get('status')!r}, expected {expected!r}")
        elif not isinstance(doc.get("message"), str) or not doc["message"].strip():
            problems.append("no message")
    lines = err.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if len(lines) != 1 or not lines[0].strip():
        problems.append(f"stderr has {len(lines)} lines, expected exactly one non-empty line")
    if problems:
        print("FAIL", " ".join(args))
        print("  " + "\n  ".join(problems))
        print("  stdout:", out[:2000])
        print("  stderr:", err[:2000])
        return 1
    print("ok", expected, "|", lines[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
