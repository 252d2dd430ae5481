# The coarse-bed acceptance run of the gas coupling (tests/cli/coarse_bed_acceptance.cmake runs it
# in CI): 6000 spheres of d_p = 1 mm poured into the seed's 60 d_p width (60 x 6 x 120 d_p,
# periodic in y) and settled, then a gas velocity sweep on cells of 3 d_p with Ergun/Wen-Yu drag:
# U = 0.1 and 0.2 m/s (below U_mf, about 0.36 m/s by Ergun at the bed's porosity: the fixed bed,
# whose pressure drop follows Ergun's curve) and 0.8 m/s (a slugging bed whose time-averaged
# dynamic pressure drop carries the bed's buoyant weight). summary.json gas.sweep holds each
# level's mean over the second half of its hold, with the particles' vertical momentum balance.
# Measured 2026-12-15 (the CI test, 2 threads; 1 thread gives the same bits): 0.923 and 0.924 of
# Ergun at the bed's mean porosity 0.409 (dp/W 0.185, 0.41; the floor carries the rest), and
# 0.966 of the buoyant weight at 0.8 m/s, where the gas carries 0.970 of the weight, the floor
# 0.023 (particles lying on the distributor under the bubbles and dense regions) and the side
# walls 0.002, the balance closing to 1e-4 and drop x area = gas force to 0.5 %. Other runs of
# the same bed (earlier commits, different trajectories): 0.955-0.975 at 0.6, 0.8, 1.0 and
# 1.2 m/s, the floor carrying 0.023-0.03 in each. With hoelzer_sommerfeld the fixed bed gives
# 0.66-0.68 of Ergun, as the
# frozen-bed test. About 20 minutes on 2 cores.
name: coarse-bed-pressure-curve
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
  end_time: 3.0             # [s]: a cap; the run ends when the sweep does

output:
  snapshot_interval: 0.5
  timeseries_interval: 0.005
  checkpoint_interval: 0.2
  progress_interval: 10

gas:
  cells: [20, 1, 40]        # cells of 3 d_p, one across the thickness
  sweep:
    velocities: [0.1, 0.2, 0.8]   # [m/s]
    hold_time: [0.06, 0.06, 1.2]  # [s] of gas time each
  dem_steps_per_gas_step: 50
  drag_law: ergun_wen_yu
  start: after_settling
  probe_height: 0.090       # [m], above the bed
