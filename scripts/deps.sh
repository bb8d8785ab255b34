#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with (run as root). Packages that
# are already installed are not fetched again, so a warm machine skips the network entirely.
set -euo pipefail
packages=(
  cmake g++ make python3
  libgtest-dev libbenchmark-dev valgrind
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  libboost-dev libmpfr-dev libgmp-dev libeigen3-dev
  librapidcheck-dev
  clang-19 libclang-rt-19-dev
  clang-tidy-19 cppcheck llvm-19 poppler-utils
  gcovr zip
  chromium
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm for the workflow linter; Debian's package unless an npm is there already (e.g. NodeSource's,
# which conflicts with it).
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The offline linter of .github/workflows/ (ctest workflows_lint, label ci).
if ! command -v action-validator >/dev/null; then
  echo "deps: npm install -g @action-validator/cli" >&2
  npm install -g --no-fund --no-audit @action-validator/cli >/dev/null
fi
