# The seed's Hamaker series beside its default (aspect-ratios-50um.yaml): 50 um at its nine
# aspect ratios without cohesion (A_H = 0) and with twice the default (4.2e-21 J), the same twelve
# velocities (Figs 14, 16).
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities: [0.001, 0.002, 0.003, 0.005, 0.007, 0.010, 0.013, 0.016, 0.020, 0.025, 0.030, 0.040]
steady_window: 0.03
grid:
  hamaker_constants: [0, 4.2e-21]
  aspect_ratios: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
