# A fine cohesive fluidization experiment (Geldart A: the bed expands before it bubbles): 1200
# spheroids of 50 um with the seed's Hamaker constant 2.1e-21 J, alpha 1 and 2.5, eight
# velocities from a fixed bed to about twice the seed's U_mb (0.010 and 0.0175 m/s for these
# shapes), each from one packing per shape. Run:
#   fluidize experiment examples/experiments/fine-cohesive-50um/experiment.yaml -o out/fine --jobs 2
# The measured results and cost are in docs/validation.md.
packing: packing.yaml
gas_case: gas.yaml
velocities: [0.0005, 0.001, 0.002, 0.004, 0.007, 0.010, 0.015, 0.025]
steady_window: 0.02
grid:
  aspect_ratios: [1.0, 2.5]
