# Run 5 of the pose-cell sweep (docs/POSECELL_SWEEP.md): the chosen defaults on every
# bundled case, refined and raw, against the paper preset (raw: it has no refinement).
name: pose-cell sweep 5, final numbers
cases:
  - {path: ../../../data/sim-maze-tracking, landmarks: false}
  - {path: ../../../data/sim-maze-global, landmarks: false}
  - {path: ../../../data/sim-maze-kidnap, landmarks: false}
  - {path: ../../../data/fr079-tracking, landmarks: false}
  - {path: ../../../data/fr079-kidnap, landmarks: false}
methods:
  - {name: refined, method: posecell}
  - {name: raw, method: posecell, config: {posecell: {refinement: false}}}
  - {name: paper, method: posecell, preset: paper}
seeds: [1]
