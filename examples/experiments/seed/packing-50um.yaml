# The seed's packing for its fine cohesive campaigns (Gan, Zhou & Yu, AIChE J. 62 (2016) 62-77,
# Table 2): 18,000 spheroids of d_p = 50 um, rho_p = 1349.5 kg/m^3, E = 1e7 Pa, nu = 0.3,
# mu_s = 0.3, c_n = 0.3, A_H = 2.1e-21 J, h_min = 1 nm, walls as the particles, in a bed
# 60 x 6 x 480 d_p (periodic in y), poured from a 10 % solids cloud and settled. The experiment
# files here set the aspect ratio, size and Hamaker constant through their grids (a size scales
# every length, so the box stays 60 x 6 x 480 d_p). Rolling friction 0.01 d_p: the seed gives none.
name: seed-packing-50um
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
  width: 3.0e-3               # 60 d_p
  thickness: 3.0e-4           # 6 d_p, periodic
  height: 2.4e-2              # 480 d_p
insertion:
  region_bottom: 1.0e-4
  region_top: 1.32e-2         # a 10 % solids cloud, 262 d_p tall
settle:
  min_time: 0.08
  max_kinetic_energy_per_weight: 1.0e-6
  check_interval: 0.005
time:
  end_time: 1.0
output:
  timeseries_interval: 0.002
  checkpoint_interval: 0.01
  progress_interval: 60
