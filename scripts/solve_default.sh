#!/usr/bin/env bash
# The default job: install dependencies, build the programs and the robot plugins (not the test
# suite), and solve the paper's pendulum minimum-time swing-up (section 6.1) with DIRTRAN.
# Writes out/pendulum/{solution.json,trajectory.csv,trajectory.png}. Usage: scripts/solve_default.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target dirtrel_programs
build/bin/dirtrel_solve --problem=data/problems/pendulum.yaml --out=out/pendulum
