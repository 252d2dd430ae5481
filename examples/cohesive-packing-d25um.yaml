# A cohesive poured packing of 25 um spheres (the seed's size series, Fig. 2): 2000 spheres of
# the seed's material (Table 2) with its default Hamaker constant, poured from a loose cloud
# (10 % solids) into a box 20 x 6 x 120 d_p, periodic in y, and left to settle. The seed's bed
# is 60 d_p wide with 18,000 particles; 20 d_p keeps 2000 particles about 15 d_p deep, enough
# for the porosity region clear of floor, walls and surface (kernels/analysis/packing_analysis.hpp).
# scripts/cohesive-packings.sh runs the series. Keys and units: docs/case-file.md. All values SI.
name: cohesive-packing-d25um
seed: 1

particles:
  - count: 2000
    diameter: 2.5e-05         # d_p [m]
    aspect_ratio: 1.0
    density: 1349.5           # [kg/m^3]

material:
  youngs_modulus: 1.0e7       # [Pa]
  poisson_ratio: 0.3
  friction: 0.3
  rolling_friction: 2.5e-07   # [m] = 0.01 d_p (the seed gives no value)
  normal_damping: 0.3
  tangential_damping: 0.3
  hamaker_constant: 2.1e-21   # [J], the seed's default

cohesion:
  h_min: 1.0e-9               # [m], the seed's
  cutoff_weight_fraction: 0.01  # h_max: sphere-sphere force = 1 % of m g
  walls: true

domain:
  width: 0.0005               # 20 d_p
  thickness: 0.00015          # 6 d_p, periodic
  height: 0.003               # 120 d_p
  periodic_y: true
  lid: false

gravity: [0, 0, -9.81]

insertion:
  region_bottom: 5e-05        # 2 d_p
  region_top: 0.002232        # a 10 % solids cloud, 89 d_p tall
  initial_speed: 0.0

settle:
  enabled: true
  max_kinetic_energy_per_weight: 1.0e-6
  min_time: 0.035             # about 1.5 x the fall time from the top
  check_interval: 0.002

time:
  safety_factor: 0.2
  end_time: 0.5               # upper bound; settling ends the run earlier

output:
  snapshot_interval: 0
  timeseries_interval: 0
  checkpoint_interval: 0
  progress_interval: 10.0
