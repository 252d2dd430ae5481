# The packing of the fine cohesive experiment (experiment.yaml): 1200 spheroids of d_p = 50 um,
# the seed's material (Table 2) and Hamaker constant, walls attracting as the particles do,
# poured from a 10 % solids cloud into 18 x 6 x 96 d_p (periodic in y) and settled, a bed about
# 15 d_p deep. The seed's bed is 18,000 particles, 60 d_p wide; this one keeps a series of
# points affordable on 2 cores (its cost: docs/validation.md). The experiment's grid sets the
# aspect ratio. Keys: docs/case-file.md.
name: fine-cohesive-50um-packing
seed: 7
particles:
  - count: 1200
    diameter: 5.0e-5
    aspect_ratio: 1.0
    density: 1349.5
material:
  youngs_modulus: 1.0e7
  poisson_ratio: 0.3
  friction: 0.3
  rolling_friction: 5.0e-7    # 0.01 d_p (the seed gives none)
  normal_damping: 0.3
  tangential_damping: 0.3
  hamaker_constant: 2.1e-21   # [J], the seed's default
cohesion:
  h_min: 1.0e-9               # [m], the seed's
  cutoff_weight_fraction: 0.01
  walls: true
domain:
  width: 9.0e-4               # 18 d_p: 6 gas cells of 3 d_p
  thickness: 3.0e-4           # 6 d_p, periodic
  height: 4.8e-3              # 96 d_p
insertion:
  region_bottom: 1.0e-4
  region_top: 3.0e-3          # a 10 % solids cloud
settle:
  min_time: 0.05
  max_kinetic_energy_per_weight: 1.0e-6
  check_interval: 0.003
time:
  end_time: 0.5
output:
  timeseries_interval: 0.002
  checkpoint_interval: 0.02
  progress_interval: 30
