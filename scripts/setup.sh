#!/usr/bin/env bash
# Installs dirtrel's Debian dependencies. Idempotent: does nothing when all are present.
# Usage: scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libceres-dev libeigen3-dev libsuitesparse-dev
  libgoogle-glog-dev libgflags-dev
  libboost-filesystem-dev libboost-dev
  libyaml-cpp-dev
  liburdfdom-dev
  libgtest-dev googletest
  gnuplot-nox
  python3
  clang libclang-rt-14-dev   # scripts/fuzz.sh: clang++ and its libFuzzer and sanitizer runtimes
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all dependencies present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
