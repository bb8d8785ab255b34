#!/usr/bin/env bash
# Builds every fuzz target with clang + libFuzzer + ASan + UBSan into ${OUT:-build-fuzz/bin}.
# Usage: fuzz/build-libfuzzer.sh [target ...]   (default: all targets)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${OUT:-$root/build-fuzz/bin}"
obj="$root/build-fuzz/obj"
mkdir -p "$out" "$obj"
cxx="${CXX_FUZZ:-clang++-14}"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
       -ffp-exception-behavior=strict -ffp-contract=off -DSAMS_LIBFUZZER -I"$root/core/include" -I"$root")
targets=("$@")
if ((${#targets[@]} == 0)); then targets=(braking hull); fi
core_objs=()
for src in "$root"/core/src/*.cpp; do
  o="$obj/core_$(basename "${src%.cpp}").o"
  if [[ ! -f "$o" || "$src" -nt "$o" || -n "$(find "$root/core/include" -newer "$o" -print -quit)" ]]; then
    "$cxx" "${flags[@]/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,}" -c "$src" -o "$o"
  fi
  core_objs+=("$o")
done
for t in "${targets[@]}"; do
  "$cxx" "${flags[@]}" "$root/fuzz/fuzz_$t.cpp" "${core_objs[@]}" -o "$out/$t"
  echo "built $out/$t"
done
