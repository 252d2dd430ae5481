# A small fluidization experiment of coarse spheres (Geldart B: U_mb = U_mf): 3000 spheres of
# 1 mm, eight velocities from a fixed bed to a bubbling one, each from one packing. Run:
#   fluidize experiment examples/experiments/coarse-spheres/experiment.yaml -o out/coarse --jobs 2
# docs/experiments.md says what it measures; the measured results and cost are in
# docs/validation.md.
packing: packing.yaml
gas_case: gas.yaml
velocities: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
steady_window: 0.05
bubbling_threshold: 0.02
