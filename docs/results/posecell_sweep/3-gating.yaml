# Run 3 of the pose-cell sweep (docs/POSECELL_SWEEP.md): update gating (a scan updates
# when the robot moved d OR turned a, so both thresholds vary together) and fine steps of
# the rest, on both tracking cases, refined and raw.
name: pose-cell sweep 3, gating and fine steps
cases:
  - {path: ../../../data/sim-maze-tracking, landmarks: false}
  - {path: ../../../data/fr079-tracking, landmarks: false}
methods:
  - {name: refined, method: posecell}
  - {name: raw, method: posecell, config: {posecell: {refinement: false}}}
grid:
  base: true
  product:
    posecell.update_min_d: [0.05, 0.1, 0.25]
    posecell.update_min_a: [0.05, 0.1, 0.2]
  one_at_a_time:
    posecell.field_sigma: [0.07, 0.13]
    posecell.excitation_sigma_theta: [0.045]
    posecell.global_inhibition: [0.01, 0.03]
seeds: [1]
