# The seed's Figs 3 and 4 for alpha = 3.5: the 18,000 spheroids of 50 um (A_H = 2.1e-21 J) at
# 0.5 U_mb (the expanded bed, Fig. 3) and 2 U_mb (the fluidized bed, Fig. 4), with the paper's
# U_mb = 0.021 m/s for this shape, a snapshot every 0.01 s for the pictures. Run and draw:
#   fluidize experiment examples/experiments/seed/structure-fig3-4-alpha-3.5.yaml -o out/fig3-4-3.5
#   fluidize render out/fig3-4-3.5/series/alpha_3.5/points/u_<velocity> --color speed --animate
# The clusters, chains and forces per particle are in each point's timeseries.csv, snapshots and
# summary.json (docs/structure.md).
packing: packing-50um.yaml
gas_case: gas-50um.yaml
velocities: [0.0105, 0.042]
steady_window: 0.03
snapshot_interval: 0.01
grid:
  aspect_ratios: [3.5]
