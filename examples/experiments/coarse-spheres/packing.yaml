# The packing of the coarse-sphere experiment (experiment.yaml): 3000 spheres of d_p = 1 mm poured
# into a 30 x 6 x 78 d_p box (periodic in y) and settled into a bed about 14 d_p deep. Keys:
# docs/case-file.md.
name: coarse-spheres-packing
seed: 3
particles:
  - count: 3000
    diameter: 1.0e-3
    aspect_ratio: 1.0
    density: 1349.5
material:
  youngs_modulus: 1.0e7
  poisson_ratio: 0.3
  friction: 0.3
  normal_damping: 0.3
  tangential_damping: 0.3
domain:
  width: 0.030
  thickness: 0.006
  height: 0.078
insertion:
  region_bottom: 0.002
  region_top: 0.045
settle:
  min_time: 0.05
  max_kinetic_energy_per_weight: 1.0e-5
  max_velocity: 0.01
time:
  end_time: 2.0
output:
  timeseries_interval: 0.005
  checkpoint_interval: 0.2
  progress_interval: 10
