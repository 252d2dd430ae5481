# tiny-gas.yaml with a gas velocity sweep of three levels: a restart between level changes must
# resume the sweep exactly. A small coupled CFD-DEM case: 300 spheres poured with the gas on
# from the start, so a few thousand steps exercise the gas, the coupling and its checkpoint.
name: tiny-gas-sweep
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
gas:
  cells: [4, 1, 20]
  sweep:
    velocities: [0.6, 0.3, 0.6]
    hold_time: [0.005, 0.004, 0.005]
  dem_steps_per_gas_step: 20
  start: immediately
