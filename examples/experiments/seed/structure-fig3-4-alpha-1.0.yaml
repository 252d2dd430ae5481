# The seed's Figs 3 and 4 for alpha = 1.0: the 18,000 spheroids of 50 um (A_H = 2.1e-21 J) at
# 0.5 U_mb (the expanded bed, Fig. 3) and 2 U_mb (the fluidized bed, Fig. 4), with the paper's
# U_mb = 0.010 m/s for this shape, a snapshot every 0.01 s for the pictures. Run and draw:
#   fluidize experiment examples/experiments/seed/structure-fig3-4-alpha-1.0.yaml -o out/fig3-4-1.0
#   fluidize render out/fig3-4-1.0/series/alpha_1.0/points/u_<velocity> --color speed --animate
# The clusters, chains and forces per particle are in each point's timeseries.csv, snapshots and
# summary.json (docs/structure.md).
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities: [0.005, 0.020]
steady_window: 0.03
snapshot_interval: 0.01
grid:
  aspect_ratios: [1.0]
