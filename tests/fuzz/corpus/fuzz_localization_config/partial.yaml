posecell:
  cell_size_xy: 0.2
  observation: occupancy_max
  refinement: false
mcl:
  sensor_model: amcl_cube
  max_particles: 5000
  seed: 7
