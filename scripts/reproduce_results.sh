#!/usr/bin/env bash
# Regenerates docs/RESULTS.md's numbers and figures.
# 1. The comparison study docs/results/study.yaml (every bundled case; pose cells, MCL,
#    augmented MCL, MCL with 50 000 particles; seeds 1-3) with bioloc.study on a local
#    Dask cluster: build/results/study/runs.csv and report.md (docs/STUDIES.md).
# 2. The per-case figures docs/RESULTS.md shows (trajectories, errors over time,
#    convergence, kidnap recovery): `bioloc compare` per case, copied to docs/img/results/.
# Usage: scripts/reproduce_results.sh [runs]   (compare's seeded runs, default 3; about
#        15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
bioloc=build/apps/bioloc
python=/usr/bin/python3   # Debian's, with python3-distributed, -pandas, -yaml, -tqdm
if [[ ! -x $bioloc ]] || ! compgen -G "build/python/bioloc/_core*.so" > /dev/null; then
  BIOLOC_TARGETS="bioloc bioloc_python" bash scripts/build.sh
fi
out=build/results
img=docs/img/results
mkdir -p "$out" "$img"

echo "== study: python3 -m bioloc.study run docs/results/study.yaml --output $out/study"
# A rerun continues where an interrupted one stopped; drop $out/study to start afresh.
PYTHONPATH=build/python BIOLOC_CLI="$bioloc" "$python" -m bioloc.study run \
  docs/results/study.yaml --output "$out/study"
PYTHONPATH=build/python "$python" -m bioloc.study report "$out/study"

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
echo "Study table: $out/study/runs.csv, report: $out/study/report.md;"
echo "per-case tables above, results.json per case in $out/; figures in $img/"
