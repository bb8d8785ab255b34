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
  gcovr
  chromium
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
