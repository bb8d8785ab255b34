#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build script: every target of fuzz/targets.txt into $OUT, built by
# fuzz/build-libfuzzer.sh with the engine's compiler and flags ($CXX, $CXXFLAGS, which carry the
# sanitizer and -fsanitize=fuzzer-no-link, and $LIB_FUZZING_ENGINE at link time), plus
#   $OUT/<target>_seed_corpus.zip  the seeds of corpus/<target>/ (not the regressions: an open
#                                  finding would crash at start-up; ctest replays those)
#   $OUT/<target>.dict             fuzz/<target>.dict where there is one (config_json)
#   $OUT/<target>.options          [libfuzzer] max_len from fuzz/targets.txt
# Run directly (no Docker), e.g.:
#   CC=clang-19 CXX=clang++-19 CFLAGS="-O1 -fsanitize=address,fuzzer-no-link" \
#   CXXFLAGS="-O1 -fsanitize=address,fuzzer-no-link" LIB_FUZZING_ENGINE=-fsanitize=fuzzer \
#   OUT=/tmp/out SRC=/work WORK=/tmp/work .clusterfuzzlite/build.sh
root=""
for candidate in "$PWD" "$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)" "${SRC:-/src}/sams"; do
  if [[ -f "$candidate/fuzz/targets.txt" ]]; then root="$candidate"; break; fi
done
[[ -n "$root" ]] || { echo "build.sh: cannot find the repository (fuzz/targets.txt)" >&2; exit 1; }
: "${OUT:?}" "${CXX:?}" "${LIB_FUZZING_ENGINE:?}"
mkdir -p "$OUT"
work="${WORK:-/tmp}/sams-fuzz-obj"
mkdir -p "$work"
mapfile -t targets < <(grep -v '^\s*#' "$root/fuzz/targets.txt" | awk 'NF {print $1}')
# A subset, for one ClusterFuzzLite job per target (.github/workflows/nightly.yml writes the file;
# the builder passes no environment of ours into its container): names, one a line.
if [[ -s "$root/.clusterfuzzlite/only-targets" ]]; then
  mapfile -t targets < <(awk 'NF {print $1}' "$root/.clusterfuzzlite/only-targets")
fi
# The engine's flags replace the local defaults: no extra -O (CXXFLAGS carries its own), the
# sanitizer of this build (address, undefined, memory or coverage) from CXXFLAGS.
CXX_FUZZ="$CXX" FUZZ_CXXFLAGS="${CXXFLAGS:-}" FUZZ_ENGINE="$LIB_FUZZING_ENGINE" FUZZ_OPT="" \
  OUT="$OUT" OBJ="$work" JOBS="${JOBS:-2}" "$root/fuzz/build-libfuzzer.sh" "${targets[@]}"
while read -r name tier max_len _; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  [[ " ${targets[*]} " == *" $name "* ]] || continue
  if [[ -d "$root/corpus/$name" ]] && compgen -G "$root/corpus/$name/*" >/dev/null; then
    rm -f "$OUT/${name}_seed_corpus.zip"
    (cd "$root/corpus/$name" && zip -q -j "$OUT/${name}_seed_corpus.zip" ./*)
  fi
  if [[ -f "$root/fuzz/$name.dict" ]]; then cp "$root/fuzz/$name.dict" "$OUT/$name.dict"; fi
  printf '[libfuzzer]\nmax_len = %s\n' "$max_len" >"$OUT/$name.options"
done < <(grep -v '^\s*#' "$root/fuzz/targets.txt")
echo "build.sh: ${#targets[@]} targets in $OUT"
