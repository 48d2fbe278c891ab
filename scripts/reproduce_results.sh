#!/usr/bin/env bash
# Regenerates docs/RESULTS.md's tables and figures: `bioloc compare` on every bundled case,
# both methods, K seeded runs, plus the MCL variants the discussion needs. Results go to
# build/results/<study>/; the figures docs/RESULTS.md shows are copied to docs/img/results/.
# Usage: scripts/reproduce_results.sh [runs]   (default 3; about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
bioloc=build/apps/bioloc
[[ -x $bioloc ]] || bash scripts/build.sh
out=build/results
img=docs/img/results
mkdir -p "$out" "$img"

# study name | case | extra compare arguments
studies=(
  "sim-tracking|sim-maze-tracking|"
  "sim-global|sim-maze-global|"
  "sim-global-mcl50k|sim-maze-global|--methods mcl --config docs/results/mcl-50k.yaml"
  "sim-kidnap|sim-maze-kidnap|"
  "sim-kidnap-augmented|sim-maze-kidnap|--methods mcl --preset augmented"
  "fr079-tracking|fr079-tracking|"
  "fr079-global|fr079-tracking|--global"
  "fr079-kidnap|fr079-kidnap|"
  "fr079-kidnap-augmented|fr079-kidnap|--methods mcl --preset augmented"
)
for study in "${studies[@]}"; do
  IFS='|' read -r name case extra <<< "$study"
  echo "== $name: bioloc compare --case data/$case --runs $runs $extra"
  # shellcheck disable=SC2086
  $bioloc compare --case "data/$case" --runs "$runs" --output "$out/$name" --quiet $extra
  for png in "$out/$name"/*.png; do
    [[ -e $png ]] && cp "$png" "$img/$name-$(basename "$png")"
  done
done
echo
echo "Tables above; results.json per study in $out/; figures in $img/"
