# The comparison study behind docs/RESULTS.md: every bundled case, the pose cells against
# MCL (AMCL defaults), augmented MCL and MCL with 50 000 particles, three seeded runs each
# (seeds 1-3, as `bioloc compare --runs 3`). Run by scripts/reproduce_results.sh:
#   python3 -m bioloc.study run docs/results/study.yaml --output build/results/study
#   python3 -m bioloc.study report build/results/study
name: bioloc results (bundled cases, pose cells vs MCL)
description: >
  The simulated maze (tracking, global start, two kidnaps) and the Radish Freiburg
  building 079 log (tracking, global start, two artificial kidnaps).
cases:
  - ../../data/sim-maze-tracking
  - ../../data/sim-maze-global
  - ../../data/sim-maze-kidnap
  - ../../data/fr079-tracking
  - {path: ../../data/fr079-tracking, global: true}
  - ../../data/fr079-kidnap
methods:
  - {name: posecell, method: posecell}
  - {name: mcl, method: mcl}
  - {name: mcl-augmented, method: mcl, preset: augmented}
  - {name: mcl-50k, method: mcl, config: mcl-50k.yaml}
runs: 3
