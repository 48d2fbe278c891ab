# Run 1 of the pose-cell sweep (docs/POSECELL_SWEEP.md; these specs replace
# scripts/sweep_posecell.py): one parameter at a time around the defaults, on the two
# tracking cases, with the refined output pose and with the raw packet centroid
# (`refinement: false`: refinement is output only, so the cells are the same). The bare
# network is tuned, so the cases' view cells are left out (landmarks: false).
#   python3 -m bioloc.study run docs/results/posecell_sweep/1-coarse.yaml --output build/sweep/1
#   python3 -m bioloc.study report build/sweep/1
name: pose-cell sweep 1, one parameter at a time
cases:
  - {path: ../../../data/sim-maze-tracking, landmarks: false}
  - {path: ../../../data/fr079-tracking, landmarks: false}
methods:
  - {name: refined, method: posecell}
  - {name: raw, method: posecell, config: {posecell: {refinement: false}}}
grid:
  base: true   # the defaults first; a value equal to its default runs once, as the base
  one_at_a_time:
    posecell.observation_gamma: [3, 5, 10, 20, 30]
    posecell.excitation_sigma_xy: [0.05, 0.1, 0.15, 0.2]
    posecell.excitation_sigma_theta: [0.03, 0.06, 0.09, 0.12]
    posecell.inhibition_coefficient: [0, 0.1, 0.3, 0.6]
    posecell.inhibition_sigma_xy: [0.1, 0.2, 0.3]
    posecell.inhibition_sigma_theta: [0.06, 0.12, 0.18]
    posecell.global_inhibition: [0, 0.005, 0.02, 0.05, 0.1]
    posecell.cell_size_xy: [0.05, 0.1, 0.15, 0.2]
    posecell.cell_size_theta: [0.04363323129985824, 0.061086523819801536, 0.08726646259971647]
    posecell.max_beams: [30, 60, 90, 180]
    posecell.field_sigma: [0.05, 0.1, 0.2, 0.3]
    posecell.update_min_d: [0, 0.1, 0.25]
    posecell.update_min_a: [0, 0.1, 0.2]
seeds: [1]
