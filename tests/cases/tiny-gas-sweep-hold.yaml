# tiny-gas-sweep.yaml with each level held until steady (gas.hold), at most 0.03 s: the second
# level ends early (near step 9500), and a restart after it must resume the sweep with the moved
# level ends exactly.
name: tiny-gas-sweep-hold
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
    hold_time: 0.03        # at most; each level ends once steady
  hold:
    steady_window: 0.0015
  dem_steps_per_gas_step: 20
  start: immediately
