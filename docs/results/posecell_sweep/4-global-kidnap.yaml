# Run 4 of the pose-cell sweep (docs/POSECELL_SWEEP.md): the global and kidnap cases,
# refined output only, the bare network (no view cells).
name: pose-cell sweep 4, global and kidnap cases
cases:
  - {path: ../../../data/sim-maze-global, landmarks: false}
  - {path: ../../../data/sim-maze-kidnap, landmarks: false}
  - {path: ../../../data/fr079-kidnap, landmarks: false}
methods:
  - {name: refined, method: posecell}
grid:
  base: true
  one_at_a_time:
    posecell.inhibition_coefficient: [0.1, 0.3]
    posecell.global_inhibition: [0, 0.05]
seeds: [1]
