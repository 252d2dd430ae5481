# The seed's gas case for its fine cohesive campaigns: the packing's particles, material and box
# (packing-50um.yaml), the gas on from the start of each point (the run starts from the settled
# packing) on the seed's 20 x 1 x 160 cells with Hoelzer-Sommerfeld drag, each velocity held until
# steady (the experiment sets gas.hold) and at most 0.3 s.
name: seed-gas-50um
seed: 11
particles:
  - count: 18000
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
  cutoff_weight_fraction: 0.01
  walls: true
domain:
  width: 3.0e-3
  thickness: 3.0e-4
  height: 2.4e-2
insertion:
  region_bottom: 1.0e-4
  region_top: 1.32e-2
time:
  end_time: 0.3
  # Contacts in the fluidized bed are slower than the pour's: the step is sized for the gas's
  # bound (Stokes speed + 2 U, 0.10-0.18 m/s at 50 um), guarded (docs/case-file.md, time).
  approach_speed: gas
output:
  timeseries_interval: 0.0005
  checkpoint_interval: 0.005
  progress_interval: 60
gas:
  cells: [20, 1, 160]
  superficial_velocity: 0.001
  dem_steps_per_gas_step: 50
  drag_law: hoelzer_sommerfeld
  start: immediately
