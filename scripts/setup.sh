#!/usr/bin/env bash
# Installs the Debian 12 packages slurry needs to build, test and report. Safe to run twice.
set -euo pipefail
PKGS=(build-essential g++ cmake ninja-build pkg-config git
      libeigen3-dev libhdf5-dev hdf5-tools libsqlite3-dev sqlite3 libcli11-dev libspdlog-dev libfmt-dev
      libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox procps python3
      clang-14 libclang-rt-14-dev)  # clang-14 + compiler-rt: libFuzzer targets (scripts/fuzz.sh)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present" >&2
fi
