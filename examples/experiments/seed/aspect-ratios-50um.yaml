# The seed's headline campaign: 50 um spheroids with A_H = 2.1e-21 J at its nine aspect ratios,
# twelve velocities from a fixed bed to about twice its U_mb (0.010-0.021 m/s), each shape poured
# once (Figs 2, 11, 13, 15, 17). Run (a cluster: DIR/slurm.sh after --packing-only):
#   fluidize experiment examples/experiments/seed/aspect-ratios-50um.yaml -o out/seed-50um --jobs N
# Its cost on 2 cores, from measured points: docs/validation.md.
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities: [0.001, 0.002, 0.003, 0.005, 0.007, 0.010, 0.013, 0.016, 0.020, 0.025, 0.030, 0.040]
steady_window: 0.03
grid:
  aspect_ratios: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
