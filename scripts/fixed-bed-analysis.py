#!/usr/bin/python3
"""Why a fixed bed's pressure drop sits below the drag law at the bed's mean porosity: the
experiment's fixed-bed points taken apart cell by cell.

    /usr/bin/python3 scripts/fixed-bed-analysis.py DIR [--below 0.8]

DIR is a `fluidize experiment` directory (or one series of it). For every point whose drop is
below 0.8 of the weight (a fixed bed), from its last checkpoint (the gas porosity, pressure and
velocity fields) and case.yaml, it prints:
  measured   the dynamic pressure drop over the steady window (results.csv) [Pa]
  law(eps_bed) the law's gradient at the bed's mean porosity eps_bed = 1 - V / (A H) times the bed
             height H = 2 x the particles' mean height (the reference of summary.json and results)
  layers     the law layer by layer at each layer's mean cell porosity, summed over the height:
             what a bed uniform across its width but with the solver's vertical porosity profile
             would read
  cells      the same with each layer's columns in parallel (the gas takes the looser columns:
             the local superficial velocities share one gradient per layer and average to U)
  wall flux  the share of the gas through the two wall columns at mid-bed, from the face
             velocities, against their share of the width
the columns' porosity across the bed (wall to wall), and layer by layer the gradient the solver
holds between two layer centres (from its layer-mean pressures) against the law at those layers'
cells in parallel: the bed's interior against its floor and surface layers. Spheres only; drag laws
ergun_wen_yu (Gidaspow) and hoelzer_sommerfeld (with Di Felice's voidage correction), as
fluid/drag_laws.hpp writes them. Needs numpy, h5py and yaml (Debian: python3-numpy, python3-h5py,
python3-yaml).
"""
import csv
import math
import sys
from pathlib import Path

import h5py
import numpy as np
import yaml


def gradient(law, eps, U, d, rho, mu):
    """The fixed-bed pressure gradient [Pa/m] of a uniform bed of spheres at superficial U."""
    if eps >= 1.0 or U == 0:
        return 0.0
    slip = U / eps
    if law == "ergun_wen_yu":
        if eps < 0.8:
            beta_per_solid = 150 * (1 - eps) * mu / (eps * d * d) + 1.75 * rho * slip / d
        else:
            re = rho * d * U / mu
            re_cd = 24 * (1 + 0.15 * re**0.687) if re < 1000 else 0.44 * re
            beta_per_solid = 0.75 * re_cd * eps**-2.65 * mu / (d * d)
        return (1 - eps) / eps * beta_per_solid * slip
    # Hoelzer-Sommerfeld for a sphere (phi = 1) with Di Felice's voidage exponent.
    re = rho * d * U / mu
    re_cd = 8 + 16 + 3 * math.sqrt(re) + 0.42 * re
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re)) ** 2) if re > 0 else 3.7
    force = 0.125 * math.pi * mu * d * eps ** (1 - chi) * re_cd * slip
    volume = math.pi * d**3 / 6
    return (1 - eps) / volume * force / eps


def parallel_gradient(law, eps_cells, U, d, rho, mu):
    """The gradient one layer of cells in parallel sustains at mean superficial velocity U."""
    if any(e >= 1.0 for e in eps_cells):
        return 0.0  # an empty cell passes any flow
    def mean_velocity(P):
        total = 0.0
        for e in eps_cells:
            lo, hi = 0.0, 1.0
            while gradient(law, e, hi, d, rho, mu) < P:
                hi *= 2
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if gradient(law, e, mid, d, rho, mu) < P else (lo, mid)
            total += 0.5 * (lo + hi)
        return total / len(eps_cells)
    lo, hi = 0.0, max(gradient(law, e, U, d, rho, mu) for e in eps_cells)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mean_velocity(mid) < U else (lo, mid)
    return 0.5 * (lo + hi)


def analyse(point_dir, row, below):
    case = yaml.safe_load(open(point_dir / "case.yaml"))
    gas, kind = case["gas"], case["particles"][0]
    if kind.get("aspect_ratio", 1.0) != 1.0:
        return None
    law = gas.get("drag_law", "hoelzer_sommerfeld")
    d, rho, mu = kind["diameter"], gas.get("density", 1.205), gas.get("viscosity", 1.8e-5)
    nx, ny, nz = gas["cells"]
    height = case["domain"]["height"]
    hz = height / nz
    probe = gas.get("probe_height", 0.9 * height)
    U = float(row["velocity_m_s"])
    with h5py.File(point_dir / "checkpoint.h5", "r") as f:
        eps = f["real_arrays/gas_porosity"][:].reshape(nz, ny, nx).mean(axis=1)  # [k][i]
        uz = f["real_arrays/gas_velocity_z"][:].reshape(nz + 1, ny, nx).mean(axis=1)
        pressure = f["real_arrays/gas_pressure"][:].reshape(nz, ny, nx).mean(axis=(1, 2))
    g = -case.get("gravity", [0, 0, -9.81])[2]
    layer_ratios = []  # (layer k, its porosity, solver's gradient k..k+1 / the law's there)
    for k in range(nz - 1):
        if eps[k].mean() >= 0.99:
            break
        held = (pressure[k] - pressure[k + 1]) / hz - rho * g
        law_there = 0.5 * (parallel_gradient(law, list(eps[k]), U, d, rho, mu) +
                           parallel_gradient(law, list(eps[k + 1]), U, d, rho, mu))
        layer_ratios.append((k, eps[k].mean(), held / law_there if law_there > 0 else float("nan")))
    H, eps_bed = float(row["bed_height_m"]), float(row["bed_porosity"])
    reference = gradient(law, eps_bed, U, d, rho, mu) * H
    layers_below = [k for k in range(nz) if (k + 0.5) * hz < probe]
    layers = sum(gradient(law, eps[k].mean(), U, d, rho, mu) * hz for k in layers_below)
    cells = sum(parallel_gradient(law, list(eps[k]), U, d, rho, mu) * hz for k in layers_below)
    mid = max(1, int(0.5 * H / hz))
    flux = 0.5 * (eps[mid - 1] + eps[mid]) * uz[mid]  # superficial velocity per column at a mid-bed face
    wall_share = (flux[0] + flux[-1]) / flux.sum()
    measured = float(row["pressure_drop_Pa"])
    full_layers = [k for k in range(nz) if (k + 1) * hz <= H]
    profile = eps[full_layers].mean(axis=0) if full_layers else eps[0]
    return {"U": U, "measured": measured, "reference": reference, "layers": layers, "cells": cells,
            "wall_share": wall_share, "wall_width": 2 / nx, "eps_bed": eps_bed, "H": H, "profile": profile, "layer_ratios": layer_ratios,
            "eps_cells": float(np.mean([eps[k].mean() for k in full_layers])) if full_layers else float("nan")}


def main():
    args = sys.argv[1:]
    below = 0.8
    if "--below" in args:
        below = float(args[args.index("--below") + 1])
        del args[args.index("--below"):args.index("--below") + 2]
    if len(args) != 1:
        sys.exit("usage: fixed-bed-analysis.py DIR [--below 0.8]")
    root = Path(args[0])
    rows = [r for r in csv.DictReader(open(root / "results.csv")) if float(r["drop_over_weight"]) < below]
    print("U [m/s]  measured [Pa]  law(eps_bed)  layers  cells   measured/law  layers/law  cells/law  "
          "wall-column flux share (width share)  eps_bed  mean cell eps")
    for r in rows:
        a = analyse(root / "points" / ("u_%.5f" % float(r["velocity_m_s"])), r, below)
        if a is None:
            print(f"{r['velocity_m_s']}: not spheres, skipped")
            continue
        print(f"{a['U']:<8.4g} {a['measured']:<14.5g} {a['reference']:<13.5g} {a['layers']:<7.4g} {a['cells']:<7.4g} "
              f"{a['measured'] / a['reference']:<13.3f} {a['layers'] / a['reference']:<11.3f} "
              f"{a['cells'] / a['reference']:<10.3f} {a['wall_share']:.3f} ({a['wall_width']:.3f})"
              f"{'':25}{a['eps_bed']:.4f}   {a['eps_cells']:.4f}")
        print("   columns' porosity over the full layers, wall to wall: " +
              " ".join(f"{e:.3f}" for e in a["profile"]))
        print("   layers from the floor (porosity: solver's gradient / the law's at its cells): " +
              ", ".join(f"{e:.3f}: {q:.3f}" for _, e, q in a["layer_ratios"]))


if __name__ == "__main__":
    main()
