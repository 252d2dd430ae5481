#!/usr/bin/env bash
# The coarse-sphere experiment (examples/experiments/coarse-spheres, 3000 spheres of 1 mm, eight
# velocities from one packing, about 5 minutes on 2 cores): U_mf from the curve within 10 % of
# Ergun's U_mf at the bed's measured porosity (the drag law the gas case uses), and U_mb within
# one point spacing (the points bracketing U_mf) of U_mf, as Geldart B powders bubble at U_mf.
# Also run on tests/cases/coarse-experiment-short.yaml (five points, CI's acceptance).
# Usage: coarse_experiment_validation.sh FLUIDIZE EXPERIMENT WORKDIR
set -euo pipefail
fluidize=$1 experiment=$2 work=$3
rm -rf "$work"
OMP_NUM_THREADS=1 "$fluidize" experiment "$experiment" -o "$work" --jobs 2 --no-plot
python3 - "$work/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
umf, umb, ergun = r["umf"], r["umb"], r["correlations"]["ergun_umf_m_s"]
print(f"U_mf {umf['velocity_m_s']:.4f} m/s (Ergun at eps {r['correlations']['porosity_used']:.3f}: {ergun:.4f}), "
      f"plateau {umf['plateau_over_weight']:.3f} of the weight, U_mb {umb['velocity_m_s']:.4f} m/s")
problems = []
if not umf["found"] or abs(umf["velocity_m_s"] / ergun - 1) > 0.10:
    problems.append("U_mf is not within 10 % of Ergun's")
spacing = umf["bracket_m_s"][1] - umf["bracket_m_s"][0]
if not umb["found"] or abs(umb["velocity_m_s"] - umf["velocity_m_s"]) > spacing:
    problems.append("U_mb is not within a point spacing of U_mf")
sys.exit("; ".join(problems) if problems else 0)
PY
