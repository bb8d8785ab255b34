#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and produces the certification evidence
# bundle for the built-in demo vehicle (or the vehicle file given as $1) in
# reports/out/<UTC time>/ (reports/out/latest points at it). SAMS_TIER=nightly goes deep.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
exec build/bin/sams evidence --config "${1:-scenes/demo.json}" --tier "${SAMS_TIER:-fast}"
