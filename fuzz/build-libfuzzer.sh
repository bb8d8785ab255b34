#!/usr/bin/env bash
# Builds the fuzz targets with clang + libFuzzer + ASan + UBSan into ${OUT:-build-fuzz/bin}.
# Usage: fuzz/build-libfuzzer.sh [target ...]   (default: every target of fuzz/targets.txt)
#
# What is instrumented (coverage + sanitizers): core/, cli/config_json.cpp and its parts (the code under test)
# and each target's own file. reference/ (the double/MPFR reference and the oracles) and judge/
# (every requirement's check) are compiled -O2 with the same strict FP flags but
# without sanitizers or coverage: they are the judge, not the subject; their coverage would only
# add noise to the corpus and their instrumentation costs most of the time of an execution.
#
# Environment (defaults in brackets; .clusterfuzzlite/build.sh sets them from OSS-Fuzz's):
#   CXX_FUZZ [the newest of clang++-19, -16, -15, -14]  compiler
#   FUZZ_CXXFLAGS [-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all]
#                          instrumentation of core, cli and harness objects (also used to link)
#   FUZZ_ENGINE [-fsanitize=fuzzer]  the fuzzing engine, link only
#   FUZZ_OPT [-O2]         optimisation of the instrumented objects
#   OUT [build-fuzz/bin]   binaries; OBJ [build-fuzz/obj] objects; JOBS [2] parallel compiles
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${OUT:-$root/build-fuzz/bin}"
obj="${OBJ:-$root/build-fuzz/obj}"
jobs="${JOBS:-2}"
mkdir -p "$out" "$obj"
# The newest clang Debian 12 has: clang 19's libFuzzer and instrumentation run the targets
# 15-45 % faster than clang 14's (hull 30,000 -> 43,000 exec/s, config_json 28,000 -> 31,000).
cxx="${CXX_FUZZ:-}"
if [[ -z "$cxx" ]]; then
  for v in 19 16 15 14; do
    if command -v "clang++-$v" >/dev/null; then cxx="clang++-$v"; break; fi
  done
  cxx="${cxx:-clang++}"
fi
read -r -a instrument <<<"${FUZZ_CXXFLAGS:--fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all}"
read -r -a engine <<<"${FUZZ_ENGINE:--fsanitize=fuzzer}"
common=(-std=c++20 -g -ffp-exception-behavior=strict -ffp-contract=off -DSAMS_LIBFUZZER
        -I"$root/core/include" -I"$root" -I"$root/cli")
# -O2 as production builds the core (top-level CMakeLists.txt); UBSan and ASan checks are
# inserted before optimisation, so they stay. FUZZ_OPT overrides (OSS-Fuzz's CFLAGS carry -O1).
read -r -a opt <<<"${FUZZ_OPT--O2}"
instrumented=("${opt[@]}" "${common[@]}" "${instrument[@]}"
              -fsanitize-coverage-ignorelist="$root/fuzz/coverage-ignorelist.txt")
# The judge's objects share the C++ library of the instrumented ones (OSS-Fuzz builds with
# -stdlib=libc++ in CXXFLAGS): any -stdlib= flag of FUZZ_CXXFLAGS is passed to them too.
stdlib=()
for f in "${instrument[@]}"; do [[ "$f" == -stdlib=* ]] && stdlib+=("$f"); done
plain=(-O2 "${common[@]}" "${stdlib[@]}" -Wno-unused-command-line-argument)

targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(grep -v '^\s*#' "$root/fuzz/targets.txt" | awk 'NF {print $1}')
fi
# Column 5 of targets.txt: "no-cmp" builds that target and its core without trace-cmp (see there).
declare -A cmp_mode
while read -r name _ _ _ mode _; do
  cmp_mode[$name]="${mode:-cmp}"
done < <(grep -v '^\s*#' "$root/fuzz/targets.txt" | awk 'NF')
no_cmp=("${instrumented[@]}" -fno-sanitize-coverage=trace-cmp)
nocmp() { [[ "${cmp_mode[$1]:-cmp}" == no-cmp ]]; }

# Whether object $1 must be rebuilt with the flags $2: missing, built with other flags (the
# .flags stamp), or older than a dependency of its .d file.
stale() {
  local o="$1" d="${1%.o}.d"
  [[ -f "$o" && -f "$d" && -f "$o.flags" ]] || return 0
  [[ "$(cat "$o.flags")" == "$2" ]] || return 0
  [[ "$root/fuzz/coverage-ignorelist.txt" -nt "$o" ]] && return 0
  local f
  for f in $(sed -e 's/^[^:]*://' -e 's/\\$//' "$d"); do
    [[ "$f" -nt "$o" ]] && return 0
  done
  return 1
}
pending=0
compile() {  # compile SRC OBJ FLAGS...
  local src="$1" o="$2"
  shift 2
  if stale "$o" "$cxx $*"; then
    echo "compile $(basename "$src") -> $(basename "$o")"
    ( "$cxx" "$@" -MMD -MF "${o%.o}.d" -c "$src" -o "$o" && echo "$cxx $*" >"$o.flags" ||
      { rm -f "$o" "$o.flags"; touch "$obj/.failed"; } ) &
    pending=$((pending + 1))
    if ((pending >= jobs)); then wait -n || true; pending=$((pending - 1)); fi
  fi
}

rm -f "$obj/.failed"
needs_reference=1 needs_config=0  # every target judges with judge/ (and so the reference)
for t in "${targets[@]}"; do
  case "$t" in
    config_json) needs_config=1 ;;
  esac
done
core_objs=() core_nocmp_objs=() ref_objs=() config_objs=()
want_cmp=0 want_nocmp=0
for t in "${targets[@]}"; do
  if nocmp "$t"; then want_nocmp=1; else want_cmp=1; fi
done
for src in "$root"/core/src/*.cpp; do
  base="$(basename "${src%.cpp}")"
  if ((want_cmp)); then
    compile "$src" "$obj/core_$base.o" "${instrumented[@]}"
    core_objs+=("$obj/core_$base.o")
  fi
  if ((want_nocmp)); then
    compile "$src" "$obj/core_$base.nocmp.o" "${no_cmp[@]}"
    core_nocmp_objs+=("$obj/core_$base.nocmp.o")
  fi
done
if ((needs_reference)); then
  # The reference sources the targets use (the rest of reference/, e.g. the simulator, is not needed).
  for name in reference_double reference_mpfr oracle_points oracle_geometry oracle_braking oracle_swept oracle_tangent oracle_scan; do
    src="$root/reference/$name.cpp"
    o="$obj/reference_$name.o"
    compile "$src" "$o" "${plain[@]}"
    ref_objs+=("$o")
  done
  # judge/ without the DET-1 allocation counter (it replaces the global operator new) and without
  # BM-3's judges (bm3, bm3_survey: they brake in the simulator, which no fuzz target links).
  for src in "$root"/judge/*.cpp; do
    name="$(basename "${src%.cpp}")"
    [[ "$name" == alloc_count || "$name" == bm3 || "$name" == bm3_survey ]] && continue
    o="$obj/judge_$name.o"
    compile "$src" "$o" "${plain[@]}"
    ref_objs+=("$o")
  done
fi
if ((needs_config)); then
  for name in config_json config_interval physics_defaults; do
    o="$obj/cli_$name.o"
    compile "$root/cli/$name.cpp" "$o" "${instrumented[@]}"
    config_objs+=("$o")
  done
  # The footprint's moments behind the physics defaults (cli/physics_defaults.cpp).
  o="$obj/reference_simulator.o"
  compile "$root/reference/simulator.cpp" "$o" "${plain[@]}"
  config_objs+=("$o")
fi
for t in "${targets[@]}"; do
  if nocmp "$t"; then
    compile "$root/fuzz/fuzz_$t.cpp" "$obj/fuzz_$t.o" "${no_cmp[@]}"
  else
    compile "$root/fuzz/fuzz_$t.cpp" "$obj/fuzz_$t.o" "${instrumented[@]}"
  fi
done
wait
if [[ -f "$obj/.failed" ]]; then echo "build-libfuzzer.sh: a compile failed" >&2; exit 1; fi
for t in "${targets[@]}"; do
  if nocmp "$t"; then
    objs=("$obj/fuzz_$t.o" "${core_nocmp_objs[@]}")
  else
    objs=("$obj/fuzz_$t.o" "${core_objs[@]}")
  fi
  libs=()
  case "$t" in
    config_json) objs+=("${config_objs[@]}") ;;
  esac
  objs+=("${ref_objs[@]}")
  libs=(-lmpfr -lgmp)
  "$cxx" "${instrument[@]}" "${engine[@]}" "${objs[@]}" "${libs[@]}" ${LDFLAGS:-} -o "$out/$t"
  echo "built $out/$t"
done
