#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and produces the report for the
# built-in demo vehicle (or the vehicle file given as $1) in reports/out/<UTC time>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
config="${1:-scenes/demo.json}"
stamp="$(date -u +%Y%m%dT%H%M%SZ)"
out="reports/out/$stamp"
mkdir -p "$out"
# Straight, curve, spin and reverse boxes (paper Fig. 20-23), each as JSON and as a drawing.
while read -r name v w; do
  build/bin/sams zone --config "$config" --v "$v" --w "$w" --svg "$out/zone_$name.svg" > "$out/zone_$name.json"
  echo "zone $name: v $v, w $w -> $out/zone_$name.svg"
done <<'BOXES'
straight 1.96:2.04 -0.08:0.08
curve 1.96:2.04 0.34:0.66
spin -0.02:0.02 0.9:1.1
reverse -1.0:-0.8 -0.1:0.1
BOXES
build/bin/sams bench --n 8 --cycles 2000 > "$out/bench.json"
echo "bench: $(cat "$out/bench.json")"
ln -sfn "$stamp" reports/out/latest
echo "report: reports/out/latest/"
