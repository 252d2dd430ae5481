# A three-point experiment for the command-line tests (tests/cli/experiment_resume.sh): far too
# short to say anything about U_mf; it checks the command, not the physics.
packing: packing.yaml
gas_case: gas.yaml
velocities: [0.2, 0.4, 0.8]
steady_window: 0.002
bubbling_threshold: 0.02
