# The tiny experiment over two aspect ratios (tests/cli/experiment_grid.sh): a series per shape,
# each its own packing and two points. It checks the command, not the physics.
packing: packing.yaml
gas_case: gas.yaml
velocities: [0.3, 0.8]
steady_window: 0.002
snapshot_interval: 0.002   # every point keeps snapshots for pictures
grid:
  aspect_ratios: [1.0, 1.5]
