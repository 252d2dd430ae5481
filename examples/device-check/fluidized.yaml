# GPU-vs-CPU statistics check (scripts/device-check.sh): 600 spheres of 1 mm poured with the gas
# on at 1 m/s, about 3 U_mf (0.33 m/s by Wen-Yu): a fluidized bed, whose pressure drop carries
# its weight whatever the packing. The two builds' trajectories part (their math libraries round
# differently); their time averages must not.
name: device-check-fluidized
seed: 24
particles:
  - count: 600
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
  end_time: 0.4
output:
  timeseries_interval: 0.002
  progress_interval: 2000
gas:
  cells: [4, 1, 20]
  superficial_velocity: 1.0
  dem_steps_per_gas_step: 20
  start: immediately
