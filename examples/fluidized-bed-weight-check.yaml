# The check of the seed's protocol above U_mf: 6000 spheres of d_p = 1 mm poured into the seed's
# 60 d_p width (60 x 6 x 120 d_p, periodic in y, a 15 mm bed) and settled, then gas at
# U = 0.8 m/s on cells of 3 d_p, with the seed's Hoelzer-Sommerfeld drag. The bed bubbles rather
# than slugs, and the dynamic pressure drop averaged over the second half of the gas phase
# carries most of the bed's buoyant weight: about 0.95 of it (summary.json
# gas.pressure_drop_over_bed_weight). With Ergun/Wen-Yu drag the same bed gave 0.955-0.975, the
# floor carrying 0.023-0.03 of the weight (particles lying on the distributor under the dense
# regions between bubbles, floor_force_over_weight) and the side walls a few 0.001. A bed this
# shallow (14 d_p) leaves the floor's share near the issue's 3 %: the CI's check of it,
# coarse-bed-pressure-curve.yaml, pours twice as many.
# About 14 minutes on 2 cores.
name: fluidized-bed-weight-check
seed: 3

particles:
  - count: 6000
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
  width: 0.060              # 60 d_p
  thickness: 0.006          # 6 d_p, periodic
  height: 0.120             # 120 d_p, open at the top for the gas

insertion:
  region_bottom: 0.002

settle:
  min_time: 0.05
  max_kinetic_energy_per_weight: 1.0e-5
  max_velocity: 0.01        # [m/s]

time:
  end_time: 1.4             # [s]: about 1.2 s of gas after the pour

output:
  snapshot_interval: 0.5
  timeseries_interval: 0.005
  checkpoint_interval: 0.2
  progress_interval: 5

gas:
  cells: [20, 1, 40]        # cells of 3 d_p, one across the thickness
  superficial_velocity: 0.8 # [m/s]
  dem_steps_per_gas_step: 50
  drag_law: hoelzer_sommerfeld
  start: after_settling
  probe_height: 0.090       # [m], above the bed
