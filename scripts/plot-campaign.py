#!/usr/bin/python3
"""Plots the series of a `fluidize experiment` with a grid as the paper draws them (Gan, Zhou &
Yu, "CFD-DEM modeling of gas fluidization of fine ellipsoidal particles", AIChE J. 62 (2016)
62-77, Figs 2 and 12-17) as PNG files.

    /usr/bin/python3 scripts/plot-campaign.py DIR

reads DIR/campaign.csv (a row per series: aspect ratio, size, Hamaker constant, packed porosity,
U_mf, U_mb, the correlations) and writes, for the grid's spans:
  over aspect ratio: fig02_packed_porosity_vs_alpha.png, fig13_umf_vs_alpha.png (with eq. 11 and
    Ergun at each series' porosity), fig14_umf_vs_alpha_hamaker.png,
    fig15_umb_vs_alpha.png (both U_mb criteria; the paper's quoted 50 um values beside),
    fig16_umb_vs_alpha_hamaker.png, fig17_index_vs_alpha.png;
  over size: fig12_umf_vs_size.png (with Baeyens-Geldart and Wen-Yu).
A line per combination of the other grid keys. Needs numpy and matplotlib (Debian:
python3-numpy, python3-matplotlib).
"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's U_mb of 50 um spheroids at A = 2.1e-21 J for its nine aspect ratios (its Results).
PAPER_UMB_50UM = ([0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5],
                  [0.02, 0.013, 0.011, 0.010, 0.013, 0.015, 0.0175, 0.0195, 0.021])


def value(row, key):
    """A number of the table, NaN where the series has none (not found, not poured)."""
    text = row.get(key, "")
    try:
        return float(text)
    except ValueError:
        return float("nan")


def label(d, hamaker):
    return f"d = {d * 1e6:.3g} um, A = {hamaker:.2g} J"


def groups(rows, across):
    """The rows split by the other two grid keys, each sorted along `across`."""
    keys = [k for k in ("aspect_ratio", "diameter_m", "hamaker_J") if k != across]
    out = defaultdict(list)
    for r in rows:
        out[tuple(value(r, k) for k in keys)].append(r)
    for g in out.values():
        g.sort(key=lambda r: value(r, across))
    return keys, out


def finish(fig, ax, path, xlabel, ylabel, log=False):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if log:
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path.name


def column(g, key):
    return np.array([value(r, key) for r in g])


def over_alpha(out, rows):
    written = []
    _, by = groups(rows, "aspect_ratio")
    figures = {
        "fig02_packed_porosity_vs_alpha.png": ("packed porosity [-]", [("packed_porosity", "o-", "")]),
        "fig13_umf_vs_alpha.png": ("U_mf [m/s]", [("umf_m_s", "o-", "simulated"),
                                                 ("paper_eq11_umf_m_s", "--", "eq. 11"),
                                                 ("ergun_umf_m_s", ":", "Ergun")]),
        "fig14_umf_vs_alpha_hamaker.png": ("U_mf [m/s]", [("umf_m_s", "o-", "")]),
        "fig15_umb_vs_alpha.png": ("U_mb [m/s]", [("umb_m_s", "o-", "pressure fluctuation"),
                                                 ("umb_porosity_field_m_s", "s--", "porosity field")]),
        "fig16_umb_vs_alpha_hamaker.png": ("U_mb [m/s]", [("umb_m_s", "o-", "")]),
        "fig17_index_vs_alpha.png": ("U_mb / U_mf [-]", [("fluidization_index", "o-", "")]),
    }
    for name, (ylabel, curves) in figures.items():
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for k, ((d, hamaker), g) in enumerate(sorted(by.items())):
            a = column(g, "aspect_ratio")
            for key, style, what in curves:
                y = column(g, key)
                if np.isfinite(y).any():
                    ax.plot(a, y, style, color=f"C{k % 10}", label=f"{label(d, hamaker)} {what}".strip())
            if name == "fig15_umb_vs_alpha.png" and abs(d - 50e-6) < 1e-9 and abs(hamaker - 2.1e-21) < 1e-24:
                ax.plot(*PAPER_UMB_50UM, "k^", mfc="none", label="the paper, 50 um, A = 2.1e-21 J")
        written.append(finish(fig, ax, out / name, "aspect ratio alpha [-]", ylabel))
    return written


def over_size(out, rows):
    _, by = groups(rows, "diameter_m")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, ((alpha, hamaker), g) in enumerate(sorted(by.items())):
        d = column(g, "diameter_m")
        ax.plot(d, column(g, "umf_m_s"), "o-", color=f"C{k % 10}", label=f"alpha = {alpha:.3g}, A = {hamaker:.2g} J")
        ax.plot(d, column(g, "baeyens_geldart_umf_m_s"), "--", color=f"C{k % 10}", lw=1, label="Baeyens-Geldart")
        ax.plot(d, column(g, "wen_yu_umf_m_s"), ":", color=f"C{k % 10}", lw=1, label="Wen-Yu")
    return [finish(fig, ax, out / "fig12_umf_vs_size.png", "particle diameter d [m]", "U_mf [m/s]", log=True)]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot-campaign.py DIR")
    out = Path(sys.argv[1])
    with open(out / "campaign.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    written = []
    if len({r["aspect_ratio"] for r in rows}) >= 2:
        written += over_alpha(out, rows)
    if len({r["diameter_m"] for r in rows}) >= 2:
        written += over_size(out, rows)
    if written:
        print(f"wrote {', '.join(written)} in {out}")
    else:
        print(f"{out / 'campaign.csv'}: one aspect ratio and one size; nothing to draw across series")


if __name__ == "__main__":
    main()
