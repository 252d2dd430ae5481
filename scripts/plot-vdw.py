#!/usr/bin/python3
"""Plots the tables of `fluidize vdw` (the seed's Fig. 1c and Fig. 7) as PNG files.

    /usr/bin/python3 scripts/plot-vdw.py OUTDIR

reads OUTDIR/fig1c_potential.csv and OUTDIR/fig7_force_weight.csv and writes
OUTDIR/fig1c_potential.png and OUTDIR/fig7_force_weight.png. Needs numpy and matplotlib
(Debian: python3-numpy, python3-matplotlib).
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def shape_label(alpha):
    kind = "sphere" if alpha == 1 else ("oblate" if alpha < 1 else "prolate")
    return f"alpha = {alpha:g} ({kind})"


def plot_potential(out):
    rows = read_rows(out / "fig1c_potential.csv")
    curves = defaultdict(list)
    for r in rows:
        curves[float(r["aspect_ratio"])].append((float(r["h_m"]), float(r["potential_J"])))
    d_p = float(rows[0]["d_p_m"])
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for alpha in sorted(curves):
        h, u = np.array(curves[alpha]).T
        ax.loglog(h * 1e9, -u, label=shape_label(alpha), lw=2 if alpha == 1 else 1.3,
                  color="k" if alpha == 1 else None)
    ax.axvline(1.0, color="grey", ls=":", lw=1)
    ax.text(1.05, ax.get_ylim()[0] * 3, "h_min = 1 nm", color="grey", fontsize=8)
    ax.set_xlabel("surface separation h (nm)")
    ax.set_ylabel("-U_A (J)")
    ax.set_title(f"Interaction potential, face to face, d_p = {d_p * 1e6:g} um (seed Fig. 1c)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig1c_potential.png", dpi=150)
    plt.close(fig)


def plot_force_weight(out):
    rows = read_rows(out / "fig7_force_weight.csv")
    curves = defaultdict(list)
    for r in rows:
        curves[(r["mode"], float(r["aspect_ratio"]))].append((float(r["d_p_m"]), float(r["force_over_weight"])))
    sphere = np.array(curves[("sphere", 1.0)]).T
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, panel, keep in ((axes[0], "(a) oblate", lambda a: a < 1), (axes[1], "(b) prolate", lambda a: a > 1)):
        alphas = sorted({a for (_, a) in curves if keep(a)})
        colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, alpha in enumerate(alphas):
            for mode, style in (("face_to_face", "-"), ("head_to_head", "--")):
                if (mode, alpha) in curves:
                    d, ratio = np.array(curves[(mode, alpha)]).T
                    ax.loglog(d * 1e6, ratio, style, color=colors[k % len(colors)],
                              label=f"alpha = {alpha:g}, {mode.replace('_', ' ')}")
        ax.loglog(sphere[0] * 1e6, sphere[1], "k-", lw=2, label="sphere")
        ax.axhline(1.0, color="grey", ls=":", lw=1)
        ax.set_xlabel("particle size d_p (um)")
        ax.set_title(f"{panel}: van der Waals force at h_min over weight", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("F_vdw / (m g)")
    fig.suptitle("Seed Fig. 7", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "fig7_force_weight.png", dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    plot_potential(out)
    plot_force_weight(out)
    print(f"wrote {out / 'fig1c_potential.png'} and {out / 'fig7_force_weight.png'}")


if __name__ == "__main__":
    main()
