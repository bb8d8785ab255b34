#!/usr/bin/env bash
# MC/DC of core/ (COV-1): a clang 19 build with source-based coverage and MC/DC (build-mcdc/),
# the fast tier's core tests (unit, core-only properties at the fast tier's seed, fuzz replays of
# the core's targets), merged profile, llvm-cov export, and the per-file summary with every
# condition shown, justified (core/MCDC-JUSTIFICATIONS.md) or unexplained:
#   bash scripts/mcdc.sh            -> build-mcdc/mcdc.json, build-mcdc/mcdc.txt (llvm-cov show)
# Re-measures from scratch each run (old profiles are removed), so moved conditions are re-read.
# Exit status 1 while a condition is unexplained or a justification stale (reports/mcdc.py), 77
# without clang 19. Cold (no build-mcdc/): 8 min 54 s on the 2-core machine, 1 min 27 s when the
# build is current, so ctest runs it in the nightly tier (nightly_mcdc).
# Only the core's own translation units are instrumented (SAMS_MCDC, core/CMakeLists.txt), and
# the unit tests of step 3*'s fallbacks, which instantiate the core's helpers only as the core does
# (tests/CMakeLists.txt).
# -Wno-enum-constexpr-conversion: Boost 1.74's MPL (the reference's Boost.Geometry) is an error
# under clang 19 otherwise; it is not core code.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SAMS_MCDC_BUILD:-build-mcdc}"
llvm=/usr/lib/llvm-19/bin
command -v clang++-19 >/dev/null && [ -x "$llvm/llvm-cov" ] || { echo "mcdc: clang 19 / llvm-19 not installed"; exit 77; }
targets=(sams_unit_tests toolchain_slp_float_roundtrip properties_in1 properties_ovf1 properties_det1 properties_hull replay_braking replay_hull)
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER=clang++-19 -DCMAKE_C_COMPILER=clang-19 \
  -DSAMS_MCDC=ON -DCMAKE_CXX_FLAGS=-Wno-enum-constexpr-conversion -DCMAKE_EXE_LINKER_FLAGS= >"$build/configure.log" 2>&1 \
  || { tail -30 "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target "${targets[@]}" >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
# The fallbacks' test object may instantiate the core's helpers for W = double only (the float
# core's own instantiation): another type's copy would count for the core's lines.
other=$(nm -C "$build/tests/CMakeFiles/test_sampling_fallback.dir/test_sampling_fallback.cpp.o" |
  grep -o 'sams_mcdc_detail::[A-Za-z_]*<[^>]*>' | grep -v '<double>$' | sort -u || true)
[ -z "$other" ] || { echo "mcdc: test_sampling_fallback instantiates core helpers for another type: $other"; exit 1; }
rm -rf "$build/profiles" && mkdir -p "$build/profiles"
# %m: one file per binary, %p: per process (ctest runs tests in parallel). The unit tests, the
# corpus replays of the core's fuzz targets, and the core-only property groups at the fast tier's
# seed and case count (ctest's own settings of those tests).
export LLVM_PROFILE_FILE="$PWD/$build/profiles/%p-%m.profraw"
ctest --test-dir "$build" -L unit -j2 --output-on-failure >"$build/ctest.log" 2>&1 &&
  ctest --test-dir "$build" -R '^(fuzz_replay_(braking|hull)|properties_(in1|ovf1|det1|hull))$' -j2 \
    --output-on-failure >>"$build/ctest.log" 2>&1 || {
    echo "mcdc: a test failed in the coverage build (see $build/ctest.log)"; tail -20 "$build/ctest.log"; exit 1; }
unset LLVM_PROFILE_FILE
"$llvm/llvm-profdata" merge -sparse "$build"/profiles/*.profraw -o "$build/core.profdata"
# Every binary that ran: the unit tests (tests/CMakeLists.txt names them test_*) and the rest.
objects=()
for exe in "$build"/bin/test_* "$build"/bin/properties_{in1,ovf1,det1,hull} "$build"/bin/replay_{braking,hull}; do
  objects+=(-object "$exe")
done
first="${objects[1]}"
rest=("${objects[@]:2}")
core_files=(core/src/*.cpp core/capi/*.cpp core/include/sams/*.hpp core/include/sams/detail/*.hpp)
"$llvm/llvm-cov" export -format=text -instr-profile="$build/core.profdata" "$first" "${rest[@]}" \
  "${core_files[@]}" >"$build/llvm-cov-export.json"
"$llvm/llvm-cov" show -show-mcdc -show-branches=count -instr-profile="$build/core.profdata" "$first" "${rest[@]}" \
  "${core_files[@]}" >"$build/mcdc.txt"
python3 reports/mcdc.py --export "$build/llvm-cov-export.json" --out "$build/mcdc.json"
