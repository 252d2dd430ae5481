# GPU-vs-CPU force check (scripts/device-check.sh): 1000 spheres of two sizes poured into a
# box, with rolling friction, against the floor and side walls, periodic in y.
name: device-check-spheres
seed: 21
particles:
  - count: 600
    diameter: 1.0e-3
    aspect_ratio: 1.0
    density: 1349.5
  - count: 400
    diameter: 1.4e-3
    aspect_ratio: 1.0
    density: 1349.5
material:
  youngs_modulus: 1.0e7
  poisson_ratio: 0.3
  friction: 0.3
  rolling_friction: 1.0e-5
  normal_damping: 0.3
  tangential_damping: 0.3
domain:
  width: 0.012
  thickness: 0.006
  height: 0.06
insertion:
  region_bottom: 0.002
  initial_speed: 0.05
time:
  end_time: 1.0
output:
  timeseries_interval: 0.001
  progress_interval: 1000
