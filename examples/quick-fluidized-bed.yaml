# A quick CFD-DEM run of the seed's protocol (docs/model.md sections 7-8): 1500 spheres of
# d_p = 1 mm poured into a 30 x 6 x 60 d_p bed (periodic in y) and settled, then gas at
# U = 0.8 m/s, above the minimum fluidization velocity (about 0.5 m/s with the
# Hoelzer-Sommerfeld law here). In so shallow a bed (about 10 d_p) the time-averaged pressure
# drop carries only part of the buoyant weight (a full run read 0.905, with 0.089 on the floor):
# the floor and the side walls carry the rest, and the momentum balance closes (summary.json
# gas.pressure_drop_over_bed_weight, floor_force_over_weight, side_wall_force_over_weight,
# momentum_balance_residual_over_weight).
# examples/coarse-bed-pressure-curve.yaml is the deeper bed in which the drop carries the
# weight. About 4 minutes on 2 cores. Keys: docs/case-file.md.
name: quick-fluidized-bed
seed: 3

particles:
  - count: 1500
    diameter: 1.0e-3        # [m]
    aspect_ratio: 1.0
    density: 1349.5         # [kg/m^3]

material:
  youngs_modulus: 1.0e7     # [Pa]
  poisson_ratio: 0.3
  friction: 0.3
  normal_damping: 0.3
  tangential_damping: 0.3

domain:
  width: 0.030              # 30 d_p
  thickness: 0.006          # 6 d_p, periodic
  height: 0.060             # 60 d_p, open at the top for the gas

insertion:
  region_bottom: 0.002

settle:
  min_time: 0.05
  max_kinetic_energy_per_weight: 1.0e-5
  max_velocity: 0.01        # [m/s]

time:
  end_time: 1.2             # [s]: about 1 s of gas after the pour

output:
  snapshot_interval: 0.05
  timeseries_interval: 0.005
  checkpoint_interval: 0.2
  progress_interval: 5

gas:
  cells: [10, 1, 20]        # cells of 3 d_p, one across the thickness (the seed's 2-D gas)
  superficial_velocity: 0.8 # [m/s]
  dem_steps_per_gas_step: 50
  drag_law: hoelzer_sommerfeld
  start: after_settling
  probe_height: 0.030       # [m], above the bed
