#!/usr/bin/env bash
# Builds bioloc and runs both localizers on the bundled cases, printing accuracy tables.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > build-demo.log 2>&1 || { cat build-demo.log; exit 1; }
bioloc=build/apps/bioloc
out=build/demo
mkdir -p "$out"

for case in data/sim-maze-tracking data/fr079-tracking; do
  [ -d "$case" ] || continue
  name=$(basename "$case")
  echo
  echo "=== $name ==="
  "$bioloc" info "$case" | sed -n '1,4p'
  for method in posecell mcl; do
    echo
    "$bioloc" localize --case "$case" --method "$method" --output "$out/$name-$method.tum" --quiet
    "$bioloc" evaluate --estimate "$out/$name-$method.tum" --groundtruth "$case/groundtruth.tum" \
      --meta "$case/meta.json"
  done
done
