# The seed's fine sizes beside 50 um (aspect-ratios-50um.yaml): 25 and 100 um at its nine aspect
# ratios, A_H = 2.1e-21 J, the velocities as multiples of each size's Baeyens-Geldart U_mf (0.44
# and 5.2 mm/s), from a fixed bed to the bubbling bed (Figs 12, 13, 15, 17). Each size scales the
# box with it (60 x 6 x 480 d_p).
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities_over_umf: [0.5, 1.0, 1.5, 2.0, 3.0, 4.5, 6.5, 8.5, 10.5, 13, 16, 20, 26]
umf_correlation: baeyens_geldart
steady_window: 0.03
grid:
  diameters: [25.0e-6, 100.0e-6]
  aspect_ratios: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
