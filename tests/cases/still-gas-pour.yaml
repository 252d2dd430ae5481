# A gentle pour: 150 cohesive spheres of 50 um fall 1.4 mm through still gas (gas on from the
# start at U = 0), at about their terminal speed, and settle; the run then ends as a pour does.
# The step is sized for the gas's bound (time.approach_speed: gas, the Stokes speed 0.10 m/s,
# below the 0.17 m/s of the fall).
name: still-gas-pour
seed: 5
particles:
  - count: 150
    diameter: 5.0e-5
    aspect_ratio: 1.0
    density: 1349.5
material:
  youngs_modulus: 1.0e7
  poisson_ratio: 0.3
  friction: 0.3
  rolling_friction: 5.0e-7
  normal_damping: 0.3
  tangential_damping: 0.3
  hamaker_constant: 2.1e-21
cohesion:
  h_min: 1.0e-9
domain:
  width: 6.0e-4
  thickness: 3.0e-4
  height: 3.0e-3
insertion:
  region_bottom: 1.0e-4
  region_top: 1.4e-3
settle:
  min_time: 0.015
  check_interval: 0.001
time:
  end_time: 0.2
  approach_speed: gas
output:
  timeseries_interval: 0.001
  progress_interval: 100
gas:
  cells: [4, 1, 20]
  superficial_velocity: 0
  dem_steps_per_gas_step: 50
  start: immediately
