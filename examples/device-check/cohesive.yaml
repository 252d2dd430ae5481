# GPU-vs-CPU force check (scripts/device-check.sh): 50 um spheroids (alpha 2.5) and spheres
# with the seed's Hamaker constant, thrown together near the floor so that they collide, bond
# and touch the walls (wall cohesion on).
name: device-check-cohesive
seed: 23
particles:
  - count: 300
    diameter: 5.0e-5
    aspect_ratio: 2.5
    density: 1349.5
  - count: 200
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
  walls: true
domain:
  width: 6.0e-4
  thickness: 3.0e-4
  height: 3.0e-3
insertion:
  region_bottom: 0
  region_top: 9.0e-4
  initial_speed: 0.2
time:
  end_time: 1.0
output:
  timeseries_interval: 2.0e-5
  progress_interval: 1000
