#!/usr/bin/env bash
# The start-up figures of docs/PERFORMANCE.md ("Process start-up"), as medians:
#   help   the wall time of `bioloc --help`;
#   gap    a 2001-scan simulated tracking run (`bioloc simulate --world maze --scenario
#          tracking --duration 200`): the whole `bioloc localize` process against the run's
#          own wall_s (--summary-json).
# Each run is timed from bash's $EPOCHREALTIME just before the fork to just after the wait
# (no `date` process in between). Also prints the shared libraries each binary maps and the
# dynamic loader's relocation statistics (LD_DEBUG=statistics) for `--help`.
#
# Usage: scripts/startup_times.sh [BUILD_DIR [RUNS [OTHER_BUILD_DIR]]]   (default: build 30)
# With OTHER_BUILD_DIR the two binaries take turns, run by run, so that both see the same
# load on a shared machine (compare before and after a change). There, first give the
# shell's autogroup the CPUs (docs/PERFORMANCE.md):  echo -20 > /proc/self/autogroup
set -euo pipefail
cd "$(dirname "$0")/.."

runs=${2:-30}
binaries=("${1:-build}/apps/bioloc")
if [ -n "${3:-}" ]; then binaries+=("$3/apps/bioloc"); fi
for b in "${binaries[@]}"; do
  if [ ! -x "$b" ]; then
    echo "startup_times.sh: no $b (cmake --build BUILD_DIR --target bioloc)" >&2
    exit 2
  fi
done
if ! [[ "$runs" =~ ^[0-9]+$ ]] || [ "$runs" -lt 1 ]; then
  echo "startup_times.sh: RUNS must be a positive integer, not '$runs'" >&2
  exit 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Microseconds since the epoch, without a fork.
now_us() { echo "${EPOCHREALTIME/[.,]/}"; }
# The median of the numbers on stdin (one a line).
median() {
  sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
# Milliseconds that `"$@" > /dev/null` takes.
time_ms() {
  local t0 t1
  t0=$(now_us)
  "$@" > /dev/null
  t1=$(now_us)
  awk -v us="$((t1 - t0))" 'BEGIN { printf "%.3f\n", us / 1000 }'
}

for b in "${binaries[@]}"; do
  echo "== $b: $(ldd "$b" | grep -c '=>') shared libraries (ldd)"
  LD_DEBUG=statistics "$b" --help 2>&1 > /dev/null |
    grep -E "total startup time|number of relocations:" | sed 's/^ *[0-9]*: *//'
done

case_dir="$work/maze-tracking-2001"
"${binaries[0]}" simulate --world maze --scenario tracking --seed 1 --duration 200 \
  --output "$case_dir" > /dev/null 2>&1
echo "== localize on a simulated maze tracking case:" \
  "$(grep -c '^ROBOTLASER1' "$case_dir/run.log") scans, posecell, default threads"

for b in "${binaries[@]}"; do "$b" --help > /dev/null; done  # warm the page cache
for _ in $(seq "$runs"); do
  for i in "${!binaries[@]}"; do time_ms "${binaries[$i]}" --help >> "$work/help.$i"; done
done
for _ in $(seq "$runs"); do
  for i in "${!binaries[@]}"; do
    process=$(time_ms "${binaries[$i]}" localize --case "$case_dir" --output "$work/e.tum" \
      --summary-json "$work/s.json" --quiet)
    wall_s=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["wall_s"])' \
      "$work/s.json")
    awk -v p="$process" -v w="$wall_s" 'BEGIN { printf "%.3f %.3f %.3f\n", p, w * 1000, p - w * 1000 }' \
      >> "$work/gap.$i"
  done
done

for i in "${!binaries[@]}"; do
  echo "== ${binaries[$i]} ($runs runs each)"
  echo "bioloc --help:      median $(median < "$work/help.$i") ms (min $(sort -g "$work/help.$i" | head -1))"
  echo "localize process:   median $(cut -d' ' -f1 "$work/gap.$i" | median) ms"
  echo "its wall_s:         median $(cut -d' ' -f2 "$work/gap.$i" | median) ms"
  echo "process - wall_s:   median $(cut -d' ' -f3 "$work/gap.$i" | median) ms"
done
