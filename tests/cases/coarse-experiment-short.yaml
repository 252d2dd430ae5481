# The coarse-sphere experiment cut to CI's budget (label acceptance; the full eight points are
# examples/experiments/coarse-spheres, label validation): the same packing and gas case, five
# velocities bracketing U_mf (Ergun: 0.393 m/s at the bed's porosity), shorter windows.
packing: ../../examples/experiments/coarse-spheres/packing.yaml
gas_case: ../../examples/experiments/coarse-spheres/gas.yaml
velocities: [0.2, 0.3, 0.45, 0.55, 0.65]
steady_window: 0.03
bubbling_threshold: 0.02
