# tiny-gas with a snapshot every 0.004 s: the structure outputs test reads them.
name: tiny-gas-snapshots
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
  end_time: 1.0
output:
  timeseries_interval: 0.0005
  progress_interval: 100
  snapshot_interval: 0.004
gas:
  cells: [4, 1, 20]
  superficial_velocity: 0.6
  dem_steps_per_gas_step: 20
  start: immediately
