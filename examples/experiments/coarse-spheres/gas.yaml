# The gas case of the coarse-sphere experiment (experiment.yaml): the packing's particles, material
# and box, gas on from the start (the run starts from the settled packing), Ergun/Wen-Yu drag on
# cells of 3 d_p, each velocity held until steady (the experiment sets gas.hold) and at most 0.6 s.
name: coarse-spheres-gas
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
time:
  end_time: 0.6
output:
  timeseries_interval: 0.005
  checkpoint_interval: 0.1
  progress_interval: 10
gas:
  cells: [10, 1, 26]
  superficial_velocity: 0.1
  dem_steps_per_gas_step: 50
  drag_law: ergun_wen_yu
  start: immediately
  probe_height: 0.060
