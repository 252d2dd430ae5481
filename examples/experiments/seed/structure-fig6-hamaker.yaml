# The seed's Fig. 6 (and Fig. 8's chains): prolates of alpha = 3.5 and 50 um at A_H = 0, 2.1e-21
# and 4.2e-21 J, all at 0.042 m/s (2 U_mb of the 2.1e-21 J bed, the paper's 0.021 m/s), coloured
# by F_pf,z / m g. Without cohesion the bed fluidizes particulately; with it the paper sees
# chains, longer for the larger constant: the chains' count and lengths are in each point's
# summary.json ("structure"). Run and draw:
#   fluidize experiment examples/experiments/seed/structure-fig6-hamaker.yaml -o out/fig6
#   fluidize render out/fig6/series/<series>/points/u_0.04200 --color force_ratio
#   fluidize render out/fig6/series/<series>/points/u_0.04200 --color chain
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities: [0.042]
steady_window: 0.03
snapshot_interval: 0.01
grid:
  hamaker_constants: [0, 2.1e-21, 4.2e-21]
  aspect_ratios: [3.5]
