#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# .clusterfuzzlite/build.sh as the ClusterFuzzLite / OSS-Fuzz builder runs it (compile script of
# base-builder, address sanitizer, libFuzzer), without Docker: its variables with clang-19 of
# this machine; then every target of fuzz/targets.txt must be in $OUT as a libFuzzer binary that
# starts, with its .options file, and its seed corpus zip when corpus/<target>/ has files.
# The builder's CXXFLAGS also carry -stdlib=libc++ (its own libc++); it is added when this
# machine's clang-19 can use libc++, and left out (with a note) otherwise.
#   fuzz/tests/test_clusterfuzzlite_build.sh [WORKDIR]   (default: a temporary folder, removed)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="${1:-$(mktemp -d /tmp/sams-cflite-XXXXXX)}"
[[ $# -ge 1 ]] || trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/out" "$tmp/work"
export CC=clang-19 CXX=clang++-19
export SANITIZER=address FUZZING_ENGINE=libfuzzer FUZZING_LANGUAGE=c++ ARCHITECTURE=x86_64
export CFLAGS="-O1 -fno-omit-frame-pointer -gline-tables-only -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION -fsanitize=address -fsanitize-address-use-after-scope -fsanitize=fuzzer-no-link"
export CXXFLAGS="$CFLAGS"
if echo '#include <vector>
int main() { return std::vector<int>{}.size(); }' | clang++-19 -stdlib=libc++ -x c++ - -o "$tmp/libcxx-probe" 2>/dev/null; then
  CXXFLAGS="$CXXFLAGS -stdlib=libc++"
else
  echo "note: clang-19 has no libc++ here: CXXFLAGS without the builder's -stdlib=libc++"
fi
export LIB_FUZZING_ENGINE=-fsanitize=fuzzer
export SRC="$root/.." OUT="$tmp/out" WORK="$tmp/work"
if [[ -s "$root/.clusterfuzzlite/only-targets" ]]; then
  echo "FAIL: .clusterfuzzlite/only-targets limits build.sh to $(tr '\n' ' ' <"$root/.clusterfuzzlite/only-targets"); remove it"
  exit 1
fi
start=$(date +%s)
(cd "$root" && bash .clusterfuzzlite/build.sh)
echo "build.sh: $(( $(date +%s) - start )) s"
fail=0
while read -r name _ _ _; do
  bin="$OUT/$name"
  if [[ ! -x "$bin" ]]; then echo "FAIL: $name is not in \$OUT"; fail=1; continue; fi
  # Not nm | grep -q: grep's early exit would SIGPIPE nm, and pipefail would call that a failure.
  if ! grep -q "LLVMFuzzerTestOneInput" < <(nm "$bin" 2>/dev/null); then echo "FAIL: $name has no LLVMFuzzerTestOneInput"; fail=1; fi
  if ! "$bin" -runs=0 >"$tmp/$name.log" 2>&1; then echo "FAIL: $name -runs=0: $(tail -3 "$tmp/$name.log")"; fail=1; fi
  if ! grep -q "^max_len = " "$OUT/$name.options" 2>/dev/null; then echo "FAIL: $name has no .options"; fail=1; fi
  if compgen -G "$root/corpus/$name/*" >/dev/null && ! unzip -tq "$OUT/${name}_seed_corpus.zip" >/dev/null; then
    echo "FAIL: $name has no seed corpus zip"; fail=1
  fi
  echo "$name: $(stat -c %s "$bin") bytes, $(unzip -l "$OUT/${name}_seed_corpus.zip" 2>/dev/null | tail -1 | awk '{print $2}') seeds"
done < <(grep -v '^\s*#' "$root/fuzz/targets.txt" | awk 'NF')
exit $fail
