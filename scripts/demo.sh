#!/usr/bin/env bash
# Builds bioloc and compares both localizers on the bundled cases: a simulated maze and
# the real Radish Freiburg 079 log, tracking and kidnapped. Prints the paper's Table I
# layout for each (and the kidnap recoveries); results and figures go to
# build/demo/<case>/.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the CLI and the Python module its figures are drawn with: the tests and benchmarks
# are for scripts/test.sh.
if ! BIOLOC_TARGETS="bioloc bioloc_python" bash scripts/build.sh > build-demo.log 2>&1; then
  cat build-demo.log
  exit 1
fi
for case in sim-maze-tracking fr079-tracking sim-maze-kidnap fr079-kidnap; do
  build/apps/bioloc compare --case "data/$case" --methods posecell,mcl --output "build/demo/$case"
done
echo
echo "Figures and results.json: build/demo/<case>/"
