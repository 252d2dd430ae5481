# A cohesion section whose upper cut-off is not above the lower one: exit status 2, the key named.
particles:
  - count: 10
    diameter: 1.0e-4
material:
  hamaker_constant: 2.1e-21
domain:
  width: 0.002
  thickness: 0.0006
  height: 0.004
cohesion:
  h_min: 2.0e-9
  h_max: 1.0e-9
time:
  end_time: 0.01
