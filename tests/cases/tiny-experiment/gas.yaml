# The tiny experiment's gas case: the packing's particles, material and box, gas on from the
# start, held 0.006 s per point (a gas step every 20 DEM steps, a row every 0.0002 s).
name: tiny-experiment-gas
seed: 5
particles:
  - count: 300
    diameter: 1.0e-3
    aspect_ratio: 1.0
    density: 1349.5
domain:
  width: 0.012
  thickness: 0.006
  height: 0.06
insertion:
  region_bottom: 0.002
  initial_speed: 0.05
time:
  end_time: 0.006
output:
  timeseries_interval: 0.0002
  checkpoint_interval: 0.002
  progress_interval: 100
gas:
  cells: [4, 1, 20]
  superficial_velocity: 0.1
  dem_steps_per_gas_step: 20
  start: immediately
