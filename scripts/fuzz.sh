#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) with clang++ into build-fuzz/ and runs each for a
# fixed budget; CI runs it with 20 s (scripts/test.sh), a longer run finds more.
# Usage: scripts/fuzz.sh [seconds per target, default 300]
#
# Each target starts from its seeds (tests/fuzz/corpus/<target>/; the problem-file target also
# from data/problems/ and tests/data/problems/) and from build-fuzz/corpus/<target>/, where it
# keeps what it found, so a later run goes on from there. A finding (crash, abort, sanitizer
# report, leak, timeout, more than 512 MB) is written to build-fuzz/findings/<target>-*; rerun
# it with build-fuzz/bin/fuzz_<target> <file>. Exit code: 0 without findings, 1 with.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-300}"

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/setup.sh installs clang and libclang-rt-14-dev)" >&2
  exit 1
fi
# A build type without flags of its own: the targets set -O1 and the sanitizers themselves, the
# robot plugins they load build fastest unoptimised.
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Fuzz \
  -DDIRTREL_BUILD_FUZZERS=ON -DDIRTREL_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j2 --target dirtrel_fuzzers

mkdir -p build-fuzz/findings
# ASan keeps freed memory in quarantine (256 MB by default); a smaller one leaves the 512 MB
# limit for what an input allocates.
export ASAN_OPTIONS="quarantine_size_mb=64:${ASAN_OPTIONS:-}"
failed=0
summary=""
for target in problem_file solution_json simulate_flags; do
  seeds=(tests/fuzz/corpus/"$target")
  extra=()
  if [ "$target" = problem_file ]; then
    seeds+=(data/problems tests/data/problems)
    extra+=(-dict=tests/fuzz/problem_file.dict)
  fi
  corpus=build-fuzz/corpus/"$target"
  mkdir -p "$corpus"
  log=build-fuzz/fuzz_"$target".log
  echo "fuzz: $target for $seconds s (log: $log)"
  # -timeout: one input running 10 s is a finding; the outer timeout bounds the report of one.
  status=0
  timeout -s KILL $((seconds + 900)) build-fuzz/bin/fuzz_"$target" -max_total_time="$seconds" \
    -rss_limit_mb=512 -malloc_limit_mb=256 -timeout=10 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/findings/"$target"- "${extra[@]}" "$corpus" "${seeds[@]}" \
    >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  summary+=$(printf '%-16s %6s s  %9s executions  %s  exit %d' "$target" "$seconds" \
    "${runs:-?}" "${coverage:-cov: ?}" "$status")$'\n'
  if [ "$status" -ne 0 ]; then
    failed=1
    grep -E '^(==[0-9]+==|SUMMARY|.*runtime error|.*uncaught exception|artifact_prefix)' "$log" \
      | head -20 >&2 || true
  fi
done
printf '%s' "$summary"
if [ "$failed" -ne 0 ]; then
  echo "fuzz: findings in build-fuzz/findings/:" >&2
  ls -1 build-fuzz/findings >&2
  exit 1
fi
echo "fuzz: no findings"
