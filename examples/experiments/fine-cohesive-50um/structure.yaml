# The structure of the fine cohesive bed (docs/structure.md): the 1200 spheroids of 50 um with
# alpha 2.5 and A_H = 2.1e-21 J at about 0.5 and 2 U_mb (this bed's measured U_mb is 17.1 mm/s,
# docs/validation.md), a snapshot every 0.002 s. The same pour as experiment.yaml's alpha 2.5
# series. Run and draw:
#   fluidize experiment examples/experiments/fine-cohesive-50um/structure.yaml -o out/structure --jobs 2
#   fluidize render out/structure/series/alpha_2.5/points/u_0.03500 --color cluster --animate
# Each point runs until steady, at most 0.2 s: about half an hour per point on one core.
packing: packing.yaml
gas_case: gas.yaml
velocities: [0.0085, 0.035]
steady_window: 0.02
snapshot_interval: 0.002
grid:
  aspect_ratios: [2.5]
