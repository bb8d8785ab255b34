#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, runs the test suite.
# Fast tier by default; SAMS_TIER=nightly also runs the tests labelled `nightly`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
tier="${SAMS_TIER:-fast}"
if [[ "$tier" == nightly ]]; then
  exec ctest --test-dir build --output-on-failure -j"$(nproc)"
fi
exec ctest --test-dir build --output-on-failure -j"$(nproc)" -LE nightly
