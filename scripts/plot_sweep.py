#!/usr/bin/python3
"""Draws a linefocus sweep: the chosen metric over one varied key (lines) or two (heat maps), one
panel per scene and speed, with the default settings marked.

usage: scripts/plot_sweep.py SWEEP_DIR [--metric METRIC] [--out FILE.png]

SWEEP_DIR is the output folder of `linefocus sweep` (its sweep.csv). With one varied key each
panel is the metric's mean over the seeds against the key's values, with the spread as error
bars; with two it is a heat map over both. The default settings are marked with a red star.

  --metric METRIC  any metric of sweep.csv (the <metric>_mean columns), e.g. in_dof_track,
                   rms_defocus_mm, max_jitter_px                       (default in_dof_track)
  --out FILE.png   where to write the figure                  (default SWEEP_DIR/sweep.png)

Needs only Debian's python3-matplotlib and python3-numpy (a Python without them gets a one-line
message saying which is missing)."""
import argparse
import csv
import os
import sys

from script_start import start

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_file import save_figure  # noqa: E402

FIXED = {"scene", "speed", "is_default", "seeds", "failed"}


def all_on_grid(row, keys, rows):
    """True when every varied value of row also occurs among the other rows (a grid point)."""
    return all(any(r[k] == row[k] for r in rows if r is not row) for k in keys)


def main():
    ap = argparse.ArgumentParser(description=__doc__, add_help=False,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--metric", default="in_dof_track")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    path = os.path.join(a.sweep_dir, "sweep.csv")
    try:
        rows = list(csv.DictReader(open(path)))
    except OSError as e:
        sys.exit(f"plot_sweep: {path}: {e.strerror}")
    if not rows:
        sys.exit(f"plot_sweep: {path}: no rows")
    col = a.metric + "_mean"
    if col not in rows[0]:
        sys.exit(f"plot_sweep: {path}: no metric '{a.metric}'")
    keys = [k for k in rows[0] if k not in FIXED and not k.endswith("_mean") and not k.endswith("_sd")]
    if len(keys) not in (1, 2):
        sys.exit(f"plot_sweep: can draw one or two varied keys, the sweep has {len(keys)}")
    panels = sorted({(r["scene"], r["speed"]) for r in rows}, key=lambda p: (p[0], p[1] != "normal"))
    ncol = min(len(panels), 2 if len(panels) <= 4 else 3)
    nrow = (len(panels) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.2 * ncol, 4.0 * nrow), squeeze=False)
    for ax, (scene, speed) in zip(axes.flat, panels):
        sub = [r for r in rows if r["scene"] == scene and r["speed"] == speed]
        default = [r for r in sub if r["is_default"] == "1"]
        # The default point is drawn with the grid when it lies on it, and marked either way.
        on_grid = {tuple(r[k] for k in keys) for r in sub if r["is_default"] == "0"}
        grid = [r for r in sub if r["is_default"] == "0" or len(on_grid) == 0
                or all_on_grid(r, keys, sub)]
        if len(keys) == 1:
            k = keys[0]
            pts = sorted((float(r[k]), float(r[col]), float(r[a.metric + "_sd"] or 0)) for r in grid if r[col])
            x, y, sd = (np.array(v) for v in zip(*pts))
            ax.errorbar(x, y, yerr=sd, marker="o", capsize=3, label=a.metric)
            for r in default:
                ax.plot(float(r[k]), float(r[col]), "r*", markersize=14, label="default")
            ax.set_xlabel(k)
            ax.set_ylabel(a.metric)
            ax.legend()
        else:
            kx, ky = keys[1], keys[0]
            xs = sorted({float(r[kx]) for r in grid})
            ys = sorted({float(r[ky]) for r in grid})
            z = np.full((len(ys), len(xs)), np.nan)
            for r in grid:
                if r[col]:
                    z[ys.index(float(r[ky])), xs.index(float(r[kx]))] = float(r[col])
            im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis",
                           extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
            ax.set_xticks(range(len(xs)), [f"{v:g}" for v in xs])
            ax.set_yticks(range(len(ys)), [f"{v:g}" for v in ys])
            ax.set_xlabel(kx)
            ax.set_ylabel(ky)
            fig.colorbar(im, ax=ax, label=a.metric)
            for r in default:
                dx, dy = float(r[kx]), float(r[ky])
                if dx in xs and dy in ys:
                    ax.plot(xs.index(dx), ys.index(dy), "r*", markersize=14, label="default")
                    ax.legend(loc="upper right")
        ax.set_title(f"{scene}, {speed} speed")
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle(f"sweep: {a.metric}")
    fig.tight_layout()
    out = a.out or os.path.join(a.sweep_dir, "sweep.png")
    save_figure(fig, out, dpi=90)
    print(out)


if __name__ == "__main__":
    main()
