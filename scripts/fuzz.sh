#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`: clang, ASan + UBSan, coverage on the
# libraries) and runs each for SECONDS (default 60) from a temporary copy of its seed
# corpus in tests/fuzz/corpus/<target>, so the repository's corpus is never modified.
#
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]      (default: every tests/fuzz/*.cpp)
#        BIOLOC_FUZZ_RUNS=N scripts/fuzz.sh ...     (deterministic: seed 1, N inputs each)
# Crashing inputs are kept in build-fuzz/artifacts/<target>/; the new corpus entries are
# discarded. Exits non-zero if a target fails to build or any run finds a crash, a leak,
# undefined behaviour, a timeout (10 s per input) or runs out of memory (2 GB).
# docs/ROBUSTNESS.md explains how to reproduce a crash and how to run longer.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
if [ $# -gt 0 ]; then shift; fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -eq 0 ]; then
  echo "fuzz.sh: SECONDS must be a positive integer, not '$seconds'" >&2
  exit 2
fi
if ! command -v clang++ > /dev/null; then
  echo "fuzz.sh: clang++ is required (Debian: apt-get install clang libclang-rt-14-dev)" >&2
  exit 2
fi

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for source in tests/fuzz/*.cpp; do targets+=("$(basename "$source" .cpp)"); done
fi

cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j"$(nproc)"

# Readers that take a path get their input through a scratch file: on tmpfs when there
# is one, which makes those targets several times faster.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Leaks are errors; UBSan findings abort (the preset already builds with
# -fno-sanitize-recover=undefined).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# BIOLOC_FUZZ_RUNS=N: a fixed seed and N inputs per target (SECONDS stays a cap), so a run
# is the same on every machine for a given commit: what CI uses. Unset: SECONDS of fresh
# random exploration, for finding new bugs.
bound=()
if [ -n "${BIOLOC_FUZZ_RUNS:-}" ]; then bound=(-runs="$BIOLOC_FUZZ_RUNS" -seed=1); fi

# One target: its run, its report on failure, and its summary line in $work/$target.summary.
fuzz_target() {
  local target=$1
  local binary="build-fuzz/tests/fuzz/$target"
  local seeds="tests/fuzz/corpus/$target"
  local corpus="$work/$target"
  local artifacts="build-fuzz/artifacts/$target"
  local log="$work/$target.log"
  local result=ok status=0
  mkdir -p "$corpus" "$artifacts"
  if [ -d "$seeds" ]; then cp -r "$seeds/." "$corpus/"; fi
  echo "== $target: ${seconds} s from $(find "$corpus" -type f | wc -l) seeds"
  if ! "$binary" "$corpus" -max_total_time="$seconds" "${bound[@]}" -timeout=10 \
    -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    > "$log" 2>&1; then
    result=FAILED
    status=1
    # The report: the sanitizer or libFuzzer message and the saved input.
    grep -E -A40 "ERROR:|runtime error|fuzz invariant|deadly signal|Test unit written" "$log" |
      head -80 || tail -40 "$log"
  fi
  local runs cov
  runs=$(grep -Eo "stat::number_of_executed_units: [0-9]+" "$log" | grep -Eo "[0-9]+$" || echo "?")
  cov=$(grep -Eo "cov: [0-9]+" "$log" | tail -1 | grep -Eo "[0-9]+" || echo "?")
  printf '%-28s %-7s %12s executions  %6s edges\n' "$target" "$result" "$runs" "$cov" \
    > "$work/$target.summary"
  return "$status"
}

for target in "${targets[@]}"; do
  if [ ! -x "build-fuzz/tests/fuzz/$target" ]; then
    echo "fuzz.sh: no fuzz target '$target' (build-fuzz/tests/fuzz/$target)" >&2
    exit 2
  fi
done

# The targets run side by side, one per core: each is a single-threaded process.
# shellcheck source=scripts/job_pool.sh
source scripts/job_pool.sh
pool_start "$(nproc)"
for target in "${targets[@]}"; do
  pool_add "$target" "$work/$target.out" fuzz_target "$target"
done
status=0
pool_wait || status=1

echo
echo "fuzz.sh: ${seconds} s per target"
for target in "${targets[@]}"; do cat "$work/$target.summary" 2> /dev/null || echo "$target lost"; done
exit $status
