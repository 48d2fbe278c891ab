#!/usr/bin/env bash
# Configures and builds bioloc (Release) into build/.
# Usage: scripts/build.sh [extra cmake args]         (every target)
#        BIOLOC_TARGETS="bioloc" scripts/build.sh    (only these targets)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
targets=()
for t in ${BIOLOC_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build build -j"$(nproc)" "${targets[@]}"
