# The tiny experiment's packing: 300 spheres of 1 mm poured for 0.05 s (not yet at rest: enough
# for the command-line tests of `fluidize experiment`, which need a packing, not a settled one).
name: tiny-experiment-packing
seed: 5
particles:
  - count: 300
    diameter: 1.0e-3
    aspect_ratio: 1.0
    density: 1349.5
domain:
  width: 0.012
  thickness: 0.006
  height: 0.06
insertion:
  region_bottom: 0.002
  initial_speed: 0.05
time:
  end_time: 0.05
output:
  timeseries_interval: 0.0005
  progress_interval: 100
