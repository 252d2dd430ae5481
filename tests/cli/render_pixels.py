#!/usr/bin/env python3
"""The picture of `fluidize render` (scripts/render-snapshot.py) checked pixel by pixel: a
snapshot of two spheroids, one prolate tilted by 30 degrees in the x-z plane and one sphere seen
behind it, drawn by speed with a fixed colour scale. Inside the prolate's shadow, along its long
axis out to 0.9 c and across it to 0.9 a, the pixels are the colour map's colour of its speed;
just beyond its ends (1.1 c) and sides (1.15 a) they are the background's or the sphere's; the
sphere is drawn in its own colour. Exit status 77 without numpy, h5py or matplotlib.
Usage: render_pixels.py RENDER_SCRIPT WORKDIR"""
import importlib.util
import os
import sys

try:
    import h5py
    import matplotlib
    import numpy as np
except ImportError:
    sys.exit(77)
matplotlib.use("Agg")

script, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
spec = importlib.util.spec_from_file_location("render_snapshot", script)
render = importlib.util.module_from_spec(spec)
spec.loader.exec_module(render)

a, c = 0.4e-3, 1.0e-3  # prolate semi-axes (a = b)
tilt = np.radians(30.0)  # the body z axis turned about y, towards +x
rot = np.array([[np.cos(tilt), 0, np.sin(tilt)], [0, 1, 0], [-np.sin(tilt), 0, np.cos(tilt)]])
prolate_centre = np.array([2.0e-3, 1.0e-3, 3.0e-3])
sphere_centre = np.array([4.2e-3, 2.0e-3, 3.0e-3])  # behind (larger y), to the right
r_sphere = 0.5e-3
speeds = [0.25, 0.75]
path = os.path.join(work, "particles_000000.h5")
with h5py.File(path, "w") as f:
    f.attrs["time"] = 0.125
    f.attrs["step"] = 1000
    f["position"] = np.array([prolate_centre, sphere_centre])
    f["velocity"] = np.array([[speeds[0], 0, 0], [0, 0, speeds[1]]])
    f["coordination"] = np.array([0, 0], dtype=np.int32)
    tensors = [rot @ np.diag([2 * a, 2 * a, 2 * c]) @ rot.T, np.diag([2 * r_sphere] * 3)]
    f["axes_tensor"] = np.array([t.reshape(9) for t in tensors])
s = render.load(path)
fig, ax = render.figure_for(s, "speed", vmin=0.0, vmax=1.0, dpi=200)
fig.canvas.draw()
pixels = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].astype(float) / 255
height = pixels.shape[0]
cmap = matplotlib.colormaps["viridis"]


def colour_at(point_xz):
    px, py = ax.transData.transform(point_xz)
    return pixels[int(round(height - py)), int(round(px))]


def near(got, want, what):
    if np.abs(got - np.asarray(want)[:3]).max() > 0.02:
        sys.exit(f"render_pixels: {what}: pixel {got} is not {np.asarray(want)[:3]}")


long_axis = rot @ np.array([0, 0, 1.0])
short_axis = rot @ np.array([1.0, 0, 0])
centre = prolate_centre[[0, 2]]
u, w = long_axis[[0, 2]], short_axis[[0, 2]]
near(colour_at(centre), cmap(speeds[0]), "the prolate's centre")
for k in (-0.9, -0.5, 0.5, 0.9):
    near(colour_at(centre + k * c * u), cmap(speeds[0]), f"{k} c along the prolate's axis")
    near(colour_at(centre + k * a * w), cmap(speeds[0]), f"{k} a across the prolate")
for k in (-1.1, 1.1):
    near(colour_at(centre + k * c * u), (1, 1, 1), f"{k} c along the axis, outside the prolate")
for k in (-1.15, 1.15):
    near(colour_at(centre + k * a * w), (1, 1, 1), f"{k} a across, outside the prolate")
near(colour_at(sphere_centre[[0, 2]]), cmap(speeds[1]), "the sphere's centre")
near(colour_at(sphere_centre[[0, 2]] + [0, 0.9 * r_sphere]), cmap(speeds[1]), "inside the sphere's top")
near(colour_at(sphere_centre[[0, 2]] + [0, 1.1 * r_sphere]), (1, 1, 1), "above the sphere")
print("render_pixels: ok")
