#!/usr/bin/env bash
# Builds and runs the test suites under sanitizers (CMake presets in CMakePresets.json):
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer, every library suite
#   tsan  ThreadSanitizer, the suites that run TBB code (core, pose cells, MCL, robustness)
# Usage: scripts/sanitize.sh [asan|tsan|all]   (default: all)
# Exits non-zero on any build failure, test failure or sanitizer report.
# docs/ROBUSTNESS.md lists what each covers, how long each takes and the suppressions.
set -euo pipefail
cd "$(dirname "$0")/.."

which=${1:-all}
case "$which" in
  asan | tsan | all) ;;
  *)
    echo "usage: scripts/sanitize.sh [asan|tsan|all]" >&2
    exit 2
    ;;
esac

bash scripts/bootstrap.sh
jobs=$(nproc)
# shellcheck source=scripts/job_pool.sh
source scripts/job_pool.sh

# Every library suite; test_sim and test_apps (the simulator and the CLI end to end) add
# build time but no code paths the library suites do not reach. Longest first (65, 29,
# 23, 17, 12 s and less, under ASan on this 2-core machine), so that the last suite to
# finish is a short one.
asan_suites=(test_maps test_robustness test_frontend test_posecell test_mcl test_landmarks
  test_io test_viewcells test_core)

# How many tests each suite ran, from its log's gtest summary.
test_counts() {
  local logs=$1 suite
  shift
  for suite in "$@"; do
    [ -f "$logs/$suite.log" ] || continue
    echo "   $suite: $(grep -Eo '[0-9]+ tests? from [0-9]+ test suites? ran' "$logs/$suite.log" |
      tail -n 1)"
  done
}

run_asan() {
  echo "== ASan + UBSan: ${asan_suites[*]}"
  # Leaks count as errors; the first report aborts the test binary (a failed test).
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cmake --preset asan > /dev/null
  cmake --build --preset asan -j"$jobs" --target "${asan_suites[@]}"
  # The suites run side by side ($jobs at a time), longest first (the order above).
  mkdir -p build-asan/logs
  pool_start "$jobs"
  for suite in "${asan_suites[@]}"; do
    binary="build-asan/tests/$suite"
    [ -x "$binary" ] || continue
    pool_add "$suite" "build-asan/logs/$suite.log" "$binary" --gtest_brief=1
  done
  pool_wait
  test_counts build-asan/logs "${asan_suites[@]}"
}

# The TBB code paths: both localizers, the driver and the fault-injection suite. The
# apps/frontend/maps/sim suites are single-threaded file I/O and add nothing under TSan.
tsan_suites=(test_robustness test_posecell test_mcl test_core)  # longest first

run_tsan() {
  echo "== TSan: ${tsan_suites[*]}"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/robustness/tsan.supp"
  cmake --preset tsan > /dev/null
  cmake --build --preset tsan -j"$jobs" --target "${tsan_suites[@]}" tsan_canary
  # The canary races on purpose in a parallelFor and a parallelReduce body: TSan must say
  # so, or the suppressions and loop annotations would be hiding bioloc's own races.
  for mode in for reduce; do
    if build-tsan/tests/tsan_canary "$mode" > build-tsan/canary-"$mode".log 2>&1 ||
      ! grep -q "data race" build-tsan/canary-"$mode".log ||
      ! grep -q "tsan_canary.cpp" build-tsan/canary-"$mode".log; then
      echo "sanitize.sh: TSan missed the deliberate race of tsan_canary $mode" >&2
      exit 1
    fi
    echo "-- tsan_canary $mode: race reported, as it must be"
  done
  mkdir -p build-tsan/logs
  pool_start "$jobs"
  for suite in "${tsan_suites[@]}"; do
    binary="build-tsan/tests/$suite"
    [ -x "$binary" ] || continue  # a suite without sources is not built
    # The large-map budget test is skipped under TSan (memory x5-10); fork() in a
    # multi-threaded TSan process is unsupported, so the killed-writer test is skipped too.
    pool_add "$suite" "build-tsan/logs/$suite.log" "$binary" --gtest_brief=1 \
      --gtest_filter="-LargeMap.*:AtomicOutput.KilledWriterLeavesNoTruncatedTrajectory"
  done
  pool_wait
  test_counts build-tsan/logs "${tsan_suites[@]}"
}

start=$SECONDS
if [ "$which" = asan ] || [ "$which" = all ]; then run_asan; fi
asan_done=$SECONDS
if [ "$which" = tsan ] || [ "$which" = all ]; then run_tsan; fi
echo "sanitize.sh: asan $((asan_done - start)) s, tsan $((SECONDS - asan_done)) s"
