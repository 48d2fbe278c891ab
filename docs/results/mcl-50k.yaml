# MCL for global localization in the simulated maze: 50 000 particles at the start (KLD
# sampling shrinks the set once it converges). 2000 particles never converge there.
mcl:
  max_particles: 50000
  min_particles: 500
