#!/usr/bin/env python3
"""Draws particle snapshots of a thin bed as the seed's figures do: each spheroid as its shadow
on the x-z plane (seen along y), coloured by a per-particle quantity, with a colour bar and the
time. One snapshot gives a PNG; a run directory gives a PNG of its last snapshot, or with
--animate a GIF of all of them.

  render-snapshot.py SNAPSHOT.h5|RUN_DIR [--color speed|force_ratio|coordination|cluster|...]
                     [--output PATH] [--animate] [--vmin V --vmax V] [--fps N] [--dpi N]

--color takes speed (|v|), force_ratio (F_pf,z / m g, the gas force over the weight),
coordination, cluster (bond clusters; particles alone in grey), contact_cluster, chain
(chain members by chain, others grey), cohesive_neighbours, or any per-particle dataset name.
The shadow of the ellipsoid x^T Q^-1 x <= 1 (Q = R diag(a^2, b^2, c^2) R^T) along y is the ellipse
with the x-z block of Q as its matrix: its eigenvalues are the squared semi-axes.
"""
import argparse
import glob
import os
import sys

import numpy as np


def load(path):
    import h5py
    with h5py.File(path, "r") as f:
        s = {name: f[name][()] for name in f.keys() if not name.startswith("gas_grid") and f[name].ndim <= 2}
        s["time"] = float(f.attrs["time"])
        s["step"] = int(f.attrs["step"])
    return s


def shadow_ellipses(s):
    """Widths, heights (full axes) and angles (degrees) of each particle's x-z shadow."""
    t = s["axes_tensor"].reshape(-1, 3, 3) / 2.0  # R diag(a, b, c) R^T: its square is Q
    q = t @ t
    block = q[:, [0, 2]][:, :, [0, 2]]  # rows and columns x, z
    values, vectors = np.linalg.eigh(block)  # ascending
    major = np.sqrt(np.maximum(values[:, 1], 0.0))
    minor = np.sqrt(np.maximum(values[:, 0], 0.0))
    angle = np.degrees(np.arctan2(vectors[:, 1, 1], vectors[:, 0, 1]))
    return 2 * major, 2 * minor, angle


QUANTITIES = {
    "speed": ("speed |v| [m/s]", lambda s: np.linalg.norm(s["velocity"], axis=1)),
    "force_ratio": ("F$_{pf,z}$ / m g", lambda s: s["gas_force_over_weight"]),
    "coordination": ("coordination number", lambda s: s["coordination"].astype(float)),
    "cohesive_neighbours": ("neighbours held by cohesion alone", lambda s: s["cohesive_neighbours"].astype(float)),
}
LABELS = {"cluster": ("bond_cluster", "bond_cluster_size"), "contact_cluster": ("contact_cluster", None),
          "chain": ("bond_cluster", "chain_length")}


def colours(s, key, vmin, vmax):
    """(values or RGBA, colour-bar label, colormap, norm) for a snapshot."""
    import matplotlib
    if key in LABELS:
        label_name, size_name = LABELS[key]
        if label_name not in s:
            sys.exit(f"render-snapshot: the snapshot has no '{label_name}' (written by fluidize 2026-12 and later)")
        labels = s[label_name]
        unique, inverse, counts = np.unique(labels, return_inverse=True, return_counts=True)
        member = counts[inverse] >= 2
        if key == "chain":
            member = s[size_name] > 0
        # A fixed colour per label (a hash of the label), so a cluster keeps its colour over a series.
        palette = matplotlib.colormaps["tab20"]
        rgba = palette((labels * 2654435761 % 2**32) % 20 / 19.0)
        rgba[~member] = (0.8, 0.8, 0.8, 1.0)
        return rgba, None, None, None
    if key in QUANTITIES:
        label, of = QUANTITIES[key]
        if key == "force_ratio" and "gas_force_over_weight" not in s:
            sys.exit("render-snapshot: the snapshot has no gas force (a DEM-only run?)")
        values = of(s)
    elif key in s and s[key].ndim == 1:
        label, values = key, s[key].astype(float)
    else:
        sys.exit(f"render-snapshot: --color {key}: not a known quantity or a per-particle dataset of the snapshot")
    lo = np.min(values) if vmin is None else vmin
    hi = np.max(values) if vmax is None else vmax
    if hi <= lo:
        hi = lo + 1.0
    return values, label, matplotlib.colormaps["viridis"], matplotlib.colors.Normalize(lo, hi)


def limits(s):
    """The x and z ranges drawn: the centres' span and a largest shadow's length around it."""
    x = s["position"]
    pad = float(np.max(shadow_ellipses(s)[0])) if len(x) else 1.0
    return (x[:, 0].min() - pad, x[:, 0].max() + pad), (x[:, 2].min() - pad, x[:, 2].max() + pad)


def draw(ax, s, key, vmin=None, vmax=None):
    """Draws one snapshot into ax; returns the collection (for a colour bar) and its label."""
    from matplotlib.collections import EllipseCollection
    width, height, angle = shadow_ellipses(s)
    x = s["position"]
    order = np.argsort(-x[:, 1])  # far (large y) first, the near ones drawn over them
    values, label, cmap, norm = colours(s, key, vmin, vmax)
    collection = EllipseCollection(width[order], height[order], angle[order], units="xy",
                                   offsets=x[order][:, [0, 2]], offset_transform=ax.transData,
                                   edgecolors="none")
    if cmap is None:
        collection.set_facecolor(values[order])
    else:
        collection.set_array(values[order])
        collection.set_cmap(cmap)
        collection.set_norm(norm)
    ax.add_collection(collection)
    (x_lo, x_hi), (z_lo, z_hi) = limits(s)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(z_lo, z_hi)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(f"t = {s['time']:.4f} s")
    return collection, label


def figure_for(s, key, vmin=None, vmax=None, dpi=150):
    """A figure of one snapshot: the ellipses, and a colour bar for a quantity."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    (x_lo, x_hi), (z_lo, z_hi) = limits(s)
    aspect = (x_hi - x_lo) / (z_hi - z_lo)
    # A tall thin bed stands 7 inches high; a wide picture is 10 inches wide.
    height = 7.0 if aspect < 1.2 else max(3.0, 8.4 / aspect + 1.0)
    fig, ax = plt.subplots(figsize=(max(3.5, (height - 1.0) * aspect + 2.4), height), dpi=dpi)
    collection, label = draw(ax, s, key, vmin, vmax)
    if label is not None:
        fig.colorbar(collection, ax=ax, label=label)
    fig.tight_layout()
    return fig, ax


def snapshots_of(path):
    if os.path.isdir(path):
        files = sorted(glob.glob(os.path.join(path, "particles_*.h5")))
        if not files:
            sys.exit(f"render-snapshot: no particles_*.h5 in {path}")
        return files
    if not os.path.exists(path):
        sys.exit(f"render-snapshot: {path}: no such file or directory")
    return [path]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("input", help="a snapshot (particles_NNNNNN.h5) or a run's output directory")
    p.add_argument("--color", default="speed")
    p.add_argument("--output", help="PNG (or GIF with --animate); default next to the input")
    p.add_argument("--animate", action="store_true", help="all snapshots of a directory as a GIF")
    p.add_argument("--vmin", type=float)
    p.add_argument("--vmax", type=float)
    p.add_argument("--fps", type=int, default=8)
    p.add_argument("--dpi", type=int, default=150)
    a = p.parse_args()
    files = snapshots_of(a.input)
    base = a.input if os.path.isdir(a.input) else os.path.splitext(a.input)[0]
    if not a.animate:
        s = load(files[-1])
        out = a.output or (os.path.join(base, f"render_{a.color}.png") if os.path.isdir(a.input)
                           else f"{base}_{a.color}.png")
        fig, _ = figure_for(s, a.color, a.vmin, a.vmax, a.dpi)
        fig.savefig(out)
        print(f"render-snapshot: {out}")
        return
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.animation import PillowWriter
    series = [load(f) for f in files]
    # One colour scale for the whole series unless given.
    vmin, vmax = a.vmin, a.vmax
    if a.color not in LABELS and (vmin is None or vmax is None):
        values = np.concatenate([colours(s, a.color, None, None)[0] for s in series])
        vmin = float(values.min()) if vmin is None else vmin
        vmax = float(values.max()) if vmax is None else vmax
    out = a.output or os.path.join(base if os.path.isdir(a.input) else os.path.dirname(base) or ".",
                                   f"render_{a.color}.gif")
    fig, ax = figure_for(series[0], a.color, vmin, vmax, a.dpi)
    writer = PillowWriter(fps=a.fps)
    with writer.saving(fig, out, a.dpi):
        for s in series:
            for c in list(ax.collections):
                c.remove()
            draw(ax, s, a.color, vmin, vmax)
            writer.grab_frame()
    print(f"render-snapshot: {out} ({len(series)} frames)")


if __name__ == "__main__":
    main()
