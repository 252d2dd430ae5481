# The shortened coarse-bed acceptance that CI runs (tests/cli/coarse_bed_acceptance.cmake): the
# case of examples/coarse-bed-pressure-curve.yaml at a quarter of its particles and a quarter of
# its gas time. 3000 spheres of d_p = 1 mm in a 30 x 6 x 80 d_p box (periodic in y), settled into
# a bed about 14 d_p deep, then a sweep with Ergun/Wen-Yu drag on cells of 3 d_p: 0.1 and 0.2 m/s
# (a fixed bed, below U_mf of about 0.36 m/s: its pressure drop must follow Ergun at the bed's
# height and porosity) and 0.8 m/s (a bubbling bed: the pressure drop must carry the buoyant
# weight less what the floor and the walls carry, and the particles' momentum balance must close).
# So shallow a bed rests 2-5 % of its weight on the floor between bubbles and its averaging window
# is 0.25 s, so the weight band is [0.93, 1.03], wider than the full run's (scripts/validate.sh).
# Measured: 0.948 of Ergun at both fixed-bed levels, 0.978 of the weight at 0.8 m/s; 82 s wall.
name: short-bed-pressure-curve
seed: 3
particles:
  - count: 3000
    diameter: 1.0e-3
    aspect_ratio: 1.0
    density: 1349.5
material:
  youngs_modulus: 1.0e7
  poisson_ratio: 0.3
  friction: 0.3
  normal_damping: 0.3
  tangential_damping: 0.3
domain:
  width: 0.030
  thickness: 0.006
  height: 0.078
insertion:
  region_bottom: 0.002
  region_top: 0.045
settle:
  min_time: 0.05
  max_kinetic_energy_per_weight: 1.0e-5
  max_velocity: 0.01
time:
  end_time: 2.0
output:
  timeseries_interval: 0.005
  checkpoint_interval: 0.2
  progress_interval: 10
gas:
  cells: [10, 1, 26]
  sweep:
    velocities: [0.1, 0.2, 0.8]
    hold_time: [0.04, 0.04, 0.5]
  dem_steps_per_gas_step: 50
  drag_law: ergun_wen_yu
  start: after_settling
  probe_height: 0.060
