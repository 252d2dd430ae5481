# The time step sized for 5 cm/s while the particles are thrown at 1 m/s: the first contacts
# approach faster than the step is checked for, and the guard stops the run.
name: guard-approach
seed: 7
particles:
  - count: 200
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
  width: 0.012
  thickness: 0.006
  height: 0.03
insertion:
  region_bottom: 0.002
  initial_speed: 1.0
time:
  end_time: 0.2
  approach_speed: 0.05
output:
  timeseries_interval: 0.0005
  progress_interval: 100
