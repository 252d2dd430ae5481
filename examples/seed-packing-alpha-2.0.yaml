# The seed's poured packing for aspect ratio alpha = 2.0 (AIChE J. 62:62-77, 2016, Table 2):
# 18,000 spheroids, d_p = 1 mm, poured into a bed 60 x 6 x 480 d_p (periodic in y) and
# settled to rest; the packed-bed porosity is the first measurement. No cohesion
# (Hamaker 0); rolling friction 0.01 d_p, which the seed does not give. Keys and units: docs/case-file.md. All values SI.
name: seed-packing-alpha-2.0
seed: 1

particles:
  - count: 18000
    diameter: 1.0e-3        # volume-equivalent d_p [m]
    aspect_ratio: 2.0       # r_p / r_e
    density: 1349.5         # [kg/m^3]

material:
  youngs_modulus: 1.0e7     # [Pa]
  poisson_ratio: 0.3
  friction: 0.3             # mu_s
  rolling_friction: 1.0e-5    # mu_r [m] = 0.01 d_p: not given by the seed (see docs/case-file.md)
  normal_damping: 0.3       # c_n
  tangential_damping: 0.3   # c_t (not given in the seed; taken equal to c_n)
  hamaker_constant: 0       # [J]

domain:
  width: 0.060              # 60 d_p
  thickness: 0.006          # 6 d_p, periodic
  height: 0.480             # 480 d_p
  periodic_y: true
  lid: false

gravity: [0, 0, -9.81]

insertion:
  region_bottom: 0.005      # 5 d_p above the floor
  region_top: 0.300         # a loose cloud (about 9 % solids); the settled bed is about 45 d_p
  initial_speed: 0.0

settle:
  enabled: true
  max_kinetic_energy_per_weight: 1.0e-6
  min_time: 0.2
  check_interval: 0.01

time:
  safety_factor: 0.2        # dt from the Rayleigh/Hertz bound
  end_time: 3.0             # upper bound; settling ends the run earlier

output:
  snapshot_interval: 0.1
  timeseries_interval: 0.01
  checkpoint_interval: 0.5
  progress_interval: 10.0

neighbor:
  skin: 0.1

guard:
  max_overlap_fraction: 0.05
