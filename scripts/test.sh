#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite, then each fuzz target for
# 20 s (scripts/fuzz.sh, its own build directory build-fuzz/). CI runs exactly this.
# Usage: scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j2
scripts/fuzz.sh 20
