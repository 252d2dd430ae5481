# The seed's protocol for spheres (alpha = 1, AIChE J. 62:62-77, 2016): 18,000 particles of
# d_p = 1 mm poured into the 60 x 6 x 480 d_p bed and settled, then gas through the distributor at
# a fixed superficial velocity on the seed's 20 x 160 gas grid (cells of 3 d_p, one across the
# thickness). Run it at several velocities (change gas.superficial_velocity) for the pressure
# drop vs gas velocity curve. Keys and units: docs/case-file.md. All values SI.
name: seed-fluidization-alpha-1.0
seed: 1

particles:
  - count: 18000
    diameter: 1.0e-3        # volume-equivalent d_p [m]
    aspect_ratio: 1.0       # r_p / r_e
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
  lid: false               # the gas leaves through the open top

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
  end_time: 4.0             # the pour (about 1 s), then about 3 s of gas

output:
  snapshot_interval: 0.1
  timeseries_interval: 0.01
  checkpoint_interval: 0.5
  progress_interval: 10.0

neighbor:
  skin: 0.1

guard:
  max_overlap_fraction: 0.05

gas:
  cells: [20, 1, 160]       # the seed's grid
  superficial_velocity: 0.8 # [m/s]
  density: 1.205            # [kg/m^3], seed Table 2
  viscosity: 1.8e-5         # [Pa s], air (not given by the seed)
  dem_steps_per_gas_step: 50
  drag_law: hoelzer_sommerfeld
  start: after_settling
  probe_height: 0.150       # [m], above the settled bed (about 45 d_p)
