# tiny-gas.yaml held only until steady (gas.hold): the run ends, status "steady", once the pressure
# drop, the coordination number and the kinetic energy are steady over two windows of 1.5 ms (21
# gas steps each: four per batch, the least the test judges): at step 22,500 (t = 0.081 s, the
# bed at rest), after the restart at step 15,000 of the 30,000-step restart test.
name: tiny-gas-hold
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
  superficial_velocity: 0.6
  dem_steps_per_gas_step: 20
  start: immediately
  hold:
    steady_window: 0.0015
