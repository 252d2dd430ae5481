# The gas case of the fine cohesive experiment (experiment.yaml): the packing's particles,
# material and box; gas on from the start (the run starts from the settled packing) on the seed's
# cells of 3 d_p (6 x 1 x 32) with its Hoelzer-Sommerfeld drag; each velocity held until steady
# (the experiment sets gas.hold) and at most 0.2 s (the seed holds 0.3 s).
name: fine-cohesive-50um-gas
seed: 7
particles:
  - count: 1200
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
  width: 9.0e-4
  thickness: 3.0e-4
  height: 4.8e-3
insertion:
  region_bottom: 1.0e-4
  region_top: 3.0e-3
time:
  end_time: 0.2
output:
  timeseries_interval: 0.0005
  checkpoint_interval: 0.01
  progress_interval: 30
gas:
  cells: [6, 1, 32]
  superficial_velocity: 0.001
  dem_steps_per_gas_step: 50
  drag_law: hoelzer_sommerfeld
  start: immediately
