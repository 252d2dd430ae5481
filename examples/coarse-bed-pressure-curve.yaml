# The coarse-bed validation run of the gas coupling (scripts/validate.sh runs it and records the
# figures in docs/validation.md; CI runs tests/cases/short-bed-pressure-curve.yaml, a short
# version): 12,000 spheres of d_p = 1 mm poured into the seed's 60 d_p width (60 x 6 x 150 d_p,
# periodic in y) and settled (a 29 mm bed), then a gas velocity sweep on cells of 3 d_p with
# Ergun/Wen-Yu drag: U = 0.1 and 0.2 m/s (below U_mf, about 0.36 m/s by Ergun at the bed's
# porosity: the fixed bed, whose pressure drop follows Ergun's curve) and 0.8 m/s (a bubbling and
# slugging bed whose time-averaged dynamic pressure drop carries the bed's buoyant weight).
# summary.json gas.sweep holds each level's mean over the second half of its hold, with the
# particles' vertical momentum balance (gas + floor + side walls - weight = momentum rate).
# Why 12,000 and a 1 s average: what the pressure drop misses of the weight is what the floor and
# the side walls carry, plus the change of the bed's momentum over the window. In the 6000-sphere
# bed of the same box (14 d_p deep) the floor carried 0.023-0.03 of the weight at every velocity
# from 0.6 to 1.2 m/s (particles resting on the distributor under the dense regions between
# bubbles) and the pressure drop read 0.955-0.975; twice as deep, the floor's share halves.
# Measured (2026-12-15, the CI test's code, 2 threads; 1 thread gives the same bits): 0.959 and
# 0.960 of Ergun at the bed's mean porosity 0.406 (dp/W 0.196, 0.44; the floor carries the
# rest), and 0.988 of the buoyant weight at 0.8 m/s, where the gas carries 0.990, the floor 0.014,
# the side walls 0.001 and the bed's momentum change over the window 0.005, the balance closing
# to 1e-5 and drop x area = gas force to 0.2 %. The same case one commit earlier (a pressure
# solve differing in its last bits, so another trajectory): 0.977 (floor 0.013, walls 0.011).
# About 35 minutes on 2 cores.
name: coarse-bed-pressure-curve
seed: 3

particles:
  - count: 12000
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
  height: 0.150             # 150 d_p, open at the top for the gas

insertion:
  region_bottom: 0.002
  region_top: 0.080         # [m]: a denser fill pours and settles sooner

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
  cells: [20, 1, 50]        # cells of 3 d_p, one across the thickness
  sweep:
    velocities: [0.1, 0.2, 0.8]   # [m/s]
    hold_time: [0.06, 0.06, 2.0]  # [s] of gas time each: the last averaged over 1 s
  dem_steps_per_gas_step: 50
  drag_law: ergun_wen_yu
  start: after_settling
  probe_height: 0.120       # [m], above the bed and its slugs
