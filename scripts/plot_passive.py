#!/usr/bin/python3
"""Draws a passive-focus run like the thesis's figures 14-16: every focus measure along the scan,
each divided by its maximum, with the defocus under the window on a second axis (right), and
below it the normalised focus image, lines along x, the focus window the measures use outlined
and labelled and the rest toned down.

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

# The thesis's three in its colours (1D red, Laplacian blue, DWT green), solid and bold; the
# others thinner, each with a colour and a line style of its own, so that no two look alike.
STYLES = {"gradient": ("tab:red", "-", 1.8), "laplacian": ("tab:blue", "-", 1.8),
          "dwt": ("tab:green", "-", 1.8),
          "gradient-compat": ("tab:red", "-", 1.8), "laplacian-compat": ("tab:blue", "-", 1.8),
          "dwt-compat": ("tab:green", "-", 1.8),
          "tenengrad": ("tab:purple", "--", 1.1), "brenner": ("tab:orange", "-.", 1.1),
          "laplacian-variance": ("tab:brown", (0, (1, 1.2)), 1.4),
          "normalized-variance": ("black", (0, (6, 2, 1, 2, 1, 2)), 1.0)}
OTHER_STYLES = [("tab:pink", "--", 1.1), ("tab:cyan", "-.", 1.1), ("tab:gray", ":", 1.4)]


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
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(12, 8.2), sharex=True,
                                 gridspec_kw={"height_ratios": [2.2, 1]})
    extra = iter(OTHER_STYLES)
    for name in names:
        v = cols[name]
        finite = v[np.isfinite(v)]
        if finite.size == 0 or finite.max() <= 0:
            continue
        colour, style, width_pt = STYLES.get(name) or next(extra, ("0.5", ":", 1.0))
        ax.plot(cols["line"], v / finite.max(), color=colour, ls=style, lw=width_pt,
                label="%s (min/max %.2f)" % (name, finite.min() / finite.max()))
    defocus = cols["defocus_mm"]
    title = os.path.basename(os.path.normpath(folder))
    span = np.nanmax(np.abs(defocus))
    if span > 1e-6:
        title += ": defocus 0 to %.1f mm over the scan" % span
    else:
        title += ": in focus everywhere"
    ax.set_title("Passive focusing, " + title)
    ax.set_ylabel("focus value / its maximum")
    ax.set_xlim(0, lines)
    ax.set_ylim(0, 1.05)
    ax.grid(alpha=0.3)
    dx = ax.twinx()
    dx.plot(cols["line"], defocus, color="0.35", lw=2.4, alpha=0.45,
            label="defocus under the window (mm), right axis")
    dx.set_ylabel("defocus under the window (mm)", color="0.3")
    dx.set_ylim(0, max(1.0, 1.05 * float(np.nanmax(np.abs(defocus)))))
    handles = ax.get_legend_handles_labels()[0] + dx.get_legend_handles_labels()[0]
    ax.legend(handles, [h.get_label() for h in handles], loc="upper left",
              bbox_to_anchor=(1.07, 1.0), fontsize=8, borderaxespad=0)
    # The image: lines along x, pixels across (the thesis rotates its images so).
    bx.imshow(shown.T, cmap="gray", aspect="auto", origin="lower", extent=(0, lines, 0, width),
              vmin=0, vmax=1, interpolation="antialiased")
    bx.add_patch(plt.Rectangle((0, x0), lines, x1 - x0, fill=False, ec="#ffdd00", lw=1.4))
    bx.text(lines * 0.01, (x0 + x1) / 2, "focus window: pixels %d-%d, the only part the "
            "measures use" % (x0, x1 - 1), color="#ffdd00", fontsize=8, va="center",
            bbox={"fc": "black", "ec": "none", "alpha": 0.6, "pad": 1.5})
    bx.set_ylabel("pixel across the line")
    bx.set_xlabel("line (scan position; the camera height stays fixed)")
    bx.set_title("normalised focus image (outside the window toned down)", fontsize=9)
    fig.tight_layout()
    out = os.path.join(folder, "passive.png")
    save_figure(fig, out, dpi=110)
    print("plot_passive: wrote " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
