# The seed's Fig. 5: prolates of alpha = 3.5 at 1000, 500 and 100 um (A_H = 2.1e-21 J) at about
# 2 U_mb, coloured by F_pf,z / m g. For these sizes the paper quotes no U_mb; coarse particles
# (Geldart B) bubble at U_mf, so 2 U_mb is taken as twice Baeyens-Geldart's U_mf (the 100 um bed
# then fluidizes a little less vigorously than the paper's). The 50 um panel is
# structure-fig6-hamaker.yaml's A_H = 2.1e-21 J series. Run and draw:
#   fluidize experiment examples/experiments/seed/structure-fig5-sizes.yaml -o out/fig5
#   fluidize render out/fig5/series/<series>/points/<point> --color force_ratio --animate
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities_over_umf: [2.0]
umf_correlation: baeyens_geldart
steady_window: 0.03
snapshot_interval: 0.01
grid:
  diameters: [1000.0e-6, 500.0e-6, 100.0e-6]
  aspect_ratios: [3.5]
