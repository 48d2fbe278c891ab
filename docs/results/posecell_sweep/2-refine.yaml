# Run 2 of the pose-cell sweep (docs/POSECELL_SWEEP.md): local inhibition x gamma x
# excitation sigma_xy, the full product, on both tracking cases, refined and raw.
name: pose-cell sweep 2, inhibition x gamma x excitation
cases:
  - {path: ../../../data/sim-maze-tracking, landmarks: false}
  - {path: ../../../data/fr079-tracking, landmarks: false}
methods:
  - {name: refined, method: posecell}
  - {name: raw, method: posecell, config: {posecell: {refinement: false}}}
grid:
  base: true
  product:
    posecell.inhibition_coefficient: [0, 0.3]
    posecell.observation_gamma: [5, 7, 10, 15]
    posecell.excitation_sigma_xy: [0.05, 0.1, 0.15]
seeds: [1]
