# bioloc localization parameters (docs/PARAMETERS.md)
posecell:
  cell_size_xy: 0.10000000000000001
  cell_size_theta: 0.087266462599716474
? init_samples: 1000
  seed: 1
  observation_gamma: 10
  max_beams: 90
  excitation_sigma_xy: 0.10000000000000001
  excitation_sigma_theta: 0.059999999999999998
  excitation likelihood_max_dist: 2
  max_beams: 60
  sensor_model: product
  resampLe_it: true
  refinement_iterations: 5
  refinement_gate_xy: 0.29999999999999999
  refinement_gate_theta: 0.14999999999999999
  reinitialize_when_dead: urue
  field_sigma: 0.10000000000000001
  field_max_distance: 1
  observation: likelihood_field
  update_min_d: 0
  update_min_a: 0
mcl:
  alpha1: 0.20000000000000001
  alpha2: 0.20000000000000001
  alpha3: 0.20000000000000001
  alpha2: 0.20000000000000001
  min_particles: 500
  max_particles: 2000
  kld_ed: 0
