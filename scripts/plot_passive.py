#!/usr/bin/python3
"""Draws a passive-focus run like the thesis's figures 14-16: the normalised focus image, lines
along x, with the window the measures use at full brightness and the rest toned down, and every
measure over it, each divided by its maximum.

usage: scripts/plot_passive.py FOLDER

FOLDER is the output folder of `linefocus passive` (passive.csv, passive_image.png, window.txt);
the plot is written to FOLDER/passive.png. `linefocus passive SCENE --plots` runs this itself.

Needs only Debian's python3-matplotlib and python3-numpy (a Python without them gets a one-line
message saying which is missing).
"""
import csv
import os
import sys

from script_start import start

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_file import save_figure  # noqa: E402

# The thesis's three in its colours (1D red, Laplacian blue, DWT green), bold; the others thin.
THESIS = {"gradient": "r", "laplacian": "b", "dwt": "g",
          "gradient-compat": "r", "laplacian-compat": "b", "dwt-compat": "g"}
OTHERS = {"tenengrad": "c", "brenner": "orange", "laplacian-variance": "m",
          "normalized-variance": "y"}


def read_run(folder):
    with open(os.path.join(folder, "passive.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    fixed = {"line", "x_mm", "surface_mm", "defocus_mm"}
    names = [k for k in rows[0].keys() if k not in fixed]
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0].keys()}
    return names, cols


def window_of(folder):
    """The focus window x0:x1 (pixels) that `linefocus passive` wrote to window.txt."""
    with open(os.path.join(folder, "window.txt")) as f:
        a, b = f.read().strip().split(":")
    return int(a), int(b)


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    folder = sys.argv[1]
    if not os.path.exists(os.path.join(folder, "passive.csv")):
        print("plot_passive.py: %s: no passive.csv (not a `linefocus passive` folder?)" % folder,
              file=sys.stderr)
        return 2
    names, cols = read_run(folder)
    image = mpimg.imread(os.path.join(folder, "passive_image.png")).astype(float)
    if image.ndim == 3:
        image = image[..., 0]
    lines, width = image.shape
    x0, x1 = window_of(folder)
    shown = image.copy()
    shown[:, :x0] *= 0.4
    shown[:, x1:] *= 0.4
    # Lines run along the plot's x axis, pixels across it (the thesis rotates its images so).
    fig, ax = plt.subplots(figsize=(12, 5.5))
    ax.imshow(shown.T, cmap="gray", aspect="auto", origin="lower", extent=(0, lines, 0, 1.05),
              vmin=0, vmax=1)
    for name in names:
        v = cols[name]
        finite = v[np.isfinite(v)]
        if finite.size == 0 or finite.max() <= 0:
            continue
        thesis = name in THESIS
        ax.plot(cols["line"], v / finite.max(), color=THESIS.get(name, OTHERS.get(name)),
                linewidth=1.6 if thesis else 0.9, alpha=1.0 if thesis else 0.8,
                label="%s (min/max %.2f)" % (name, finite.min() / finite.max()))
    defocus = cols["defocus_mm"]
    title = os.path.basename(os.path.normpath(folder))
    span = np.nanmax(np.abs(defocus))
    if span > 1e-6:
        title += ": defocus 0 to %.1f mm over the scan" % span
    else:
        title += ": in focus everywhere"
    ax.set_title("Passive focusing, " + title)
    ax.set_xlabel("Line")
    ax.set_ylabel("Focus value / its maximum")
    ax.set_xlim(0, lines)
    ax.set_ylim(0, 1.05)
    ax.legend(loc="lower left", fontsize=8, framealpha=0.8)
    fig.tight_layout()
    out = os.path.join(folder, "passive.png")
    save_figure(fig, out, dpi=110)
    print("plot_passive: wrote " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
