#!/usr/bin/python3
"""Plots the results of `fluidize experiment` as the paper draws them (Gan, Zhou & Yu, AIChE J.
62 (2016) 62-77, Figs 9-11) as PNG files.

    /usr/bin/python3 scripts/plot-experiment.py DIR

reads DIR/results.csv, DIR/results.json and DIR/points/*/timeseries.csv and writes
DIR/pressure_drop_vs_velocity.png (the drop over the bed's buoyant weight per area against the
superficial velocity, with its standard deviation, the steady points filled, U_mf and U_mb
marked and the correlations' U_mf beside them) and DIR/pressure_drop_vs_time.png (each point's
dynamic pressure drop against time, its steady window shaded). Needs numpy and matplotlib
(Debian: python3-numpy, python3-matplotlib).
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plot_curve(out, rows, results):
    w = results["bed_buoyant_weight_per_area_Pa"]
    u = np.array([float(r["velocity_m_s"]) for r in rows])
    y = np.array([float(r["drop_over_weight"]) for r in rows])
    e = np.array([float(r["pressure_drop_std_Pa"]) for r in rows]) / w
    steady = np.array([r["steady"] == "1" for r in rows])
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.errorbar(u, y, yerr=e, fmt="none", ecolor="0.5", capsize=3)
    ax.plot(u[steady], y[steady], "o", color="C0", label="steady window")
    ax.plot(u[~steady], y[~steady], "o", mfc="none", color="C0", label="not steady")
    umf, umb = results["umf"], results["umb"]
    if umf["found"]:
        ax.axvline(umf["velocity_m_s"], color="C1", label=f"U_mf = {umf['velocity_m_s']:.4g} m/s")
        grid = np.linspace(0, umf["velocity_m_s"], 50)
        ax.plot(grid, umf["fixed_bed_linear_s_m"] * grid + umf["fixed_bed_quadratic_s2_m2"] * grid**2, "--",
                color="C1", lw=1)
        ax.axhline(umf["plateau_over_weight"], color="C1", ls=":", lw=1)
    if umb["found"]:
        ax.axvline(umb["velocity_m_s"], color="C2", label=f"U_mb = {umb['velocity_m_s']:.4g} m/s")
    c = results["correlations"]
    for key, name, style in (("wen_yu_umf_m_s", "Wen-Yu", "-."), ("ergun_umf_m_s", "Ergun", (0, (1, 3))),
                             ("paper_eq11_umf_m_s", "eq. 11", (0, (5, 5)))):
        if c[key] <= 1.5 * u.max():
            ax.axvline(c[key], color="0.4", ls=style, lw=1, label=f"{name} U_mf {c[key]:.3g} m/s")
    ax.set_xlabel("superficial gas velocity U [m/s]")
    ax.set_ylabel("pressure drop / (buoyant weight / area) [-]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "pressure_drop_vs_velocity.png", dpi=150)


def plot_series(out, rows):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, r in enumerate(rows):
        name = "u_%.5f" % float(r["velocity_m_s"])
        series = read_rows(out / "points" / name / "timeseries.csv")
        t = np.array([float(s["time"]) for s in series if s["gas_active"] != "0"])
        dp = np.array([float(s["pressure_drop_dynamic"]) for s in series if s["gas_active"] != "0"])
        ax.plot(t, dp, lw=0.8, color=f"C{k % 10}", label=f"U = {float(r['velocity_m_s']):.4g} m/s")
        ax.axvspan(float(r["window_begin_s"]), float(r["window_end_s"]), color=f"C{k % 10}", alpha=0.08)
    ax.set_xlabel("time since the gas was switched on [s]")
    ax.set_ylabel("dynamic pressure drop [Pa]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "pressure_drop_vs_time.png", dpi=150)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot-experiment.py DIR")
    out = Path(sys.argv[1])
    rows = read_rows(out / "results.csv")
    if not rows:
        sys.exit(f"{out / 'results.csv'}: no finished points to plot")
    results = json.loads((out / "results.json").read_text())
    plot_curve(out, rows, results)
    plot_series(out, rows)
    print(f"wrote {out / 'pressure_drop_vs_velocity.png'} and {out / 'pressure_drop_vs_time.png'}")


if __name__ == "__main__":
    main()
