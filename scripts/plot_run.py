#!/usr/bin/python3
"""Plots one linefocus run folder (from `linefocus scan` or `linefocus compare`).

usage: scripts/plot_run.py RUN_FOLDER

Writes into the folder:
  track.png    the thesis's figure 29 style, against the scan position: the true surface on the
               track, the stage (focal plane) position with the depth-of-field band around it,
               the laser distance shown as the surface height at its spot, a tick for every
               refocus command and, for a pause-and-adjust run, the stretches where X stood or
               backed up (their lines are left out of every figure, as in metrics.yaml);
  defocus.png  the track pixel's defocus (surface - focal plane) with the DOF band, and the
               share of the whole camera line within the DOF with its RMS defocus;
  excerpt.png  the band image nearest 550 nm (the cube's band, or focus_band.png when the run
               rendered no cube): an overview of the centre half of the line with a strip of
               the track's defocus and of the line's sharpness beside it and a bar that is red
               where the track is out of focus, and close-ups of edges at full resolution
               (every image pixel a block of screen pixels, nothing averaged away), where the
               track is most out of focus and, for comparison, where it is in focus.

The titles give the figures of the run's metrics.yaml, word for word. Each PNG also carries its
titles as PNG text ("Title", "Description"), for tests and for tools that list them.

Needs only Debian's python3-matplotlib and python3-numpy (a Python without them gets a one-line
message saying which is missing).
"""
import math
import os
import sys

from script_start import start

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402
from excerpt_figure import excerpt_figure, panel  # noqa: E402
from figure_file import save_figure  # noqa: E402
from run_data import (Figures, band_image, controller_name, kept_mask, number,  # noqa: E402
                      out_of_dof_spans, png_text, read_csv_columns, read_lines_csv, run_title,
                      runs_of, subset, yaml_scalars)

# ---------------------------------------------------------------------------------------------
# track.png

def paused_stretches(lines):
    """(x_min, x_max, first line, last line) of each run of paused lines."""
    if "paused" not in lines:
        return []
    x = lines["x_mm"]
    return [(float(np.min(x[a:b + 1])), float(np.max(x[a:b + 1])), a, b)
            for a, b in runs_of(lines["paused"] > 0.5)]


def laser_at_spot(lines, config, prerun):
    """(x of the spot, surface height the reading implies) for every valid laser reading."""
    if "laser_mm" not in lines or not np.isfinite(lines["laser_mm"]).any():
        return None
    tilt = math.radians(number(config, "rig.laser.tilt_deg", 15.0))
    offset = number(config, "rig.laser.offset_mm", 13.65)
    # The reading d along the tilted beam puts the surface (d - d_ref) cos(tilt) below the focal
    # plane, at the spot: offset ahead, pulled back by the height difference * tan(tilt).
    d_ref = number(prerun, "reference_distance_mm", float(np.nanmedian(lines["laser_mm"])))
    drop = (lines["laser_mm"] - d_ref) * math.cos(tilt)
    return lines["x_mm"] + offset - drop * math.tan(tilt), lines["z_focal_mm"] - drop, offset


def plot_track(folder, lines, config, prerun, out):
    figures = Figures(folder, lines)
    dof = number(config, "camera.dof_mm", 2.5)
    kept = subset(lines, kept_mask(lines))
    x, focal, surface = kept["x_mm"], kept["z_focal_mm"], kept["surface_mm"]
    fig, ax = plt.subplots(figsize=(13, 6.2))
    ax.fill_between(x, focal - dof, focal + dof, color="tab:blue", alpha=0.18, lw=0,
                    label="depth of field (focal plane \u00b1 %.1f mm)" % dof)
    ax.plot(x, surface, color="black", lw=1.2, label="true surface on the laser track")
    ax.plot(x, focal, color="tab:blue", lw=1.6, label="stage position (focal plane height)")
    laser = laser_at_spot(lines, config, prerun)
    if laser is not None:
        ax.plot(laser[0], laser[1], ".", ms=2.0, color="tab:orange",
                label="laser distance, shown as the surface height at its spot\n"
                      "(%.2f mm ahead of the camera line, nearer on high ground)" % laser[2])
    stretches = paused_stretches(lines)
    bottom = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    for k, (a, b, first, last) in enumerate(stretches):
        # At least 0.8 mm wide: X backs up a fraction of a millimetre, which would be a hairline.
        mid, half = (a + b) / 2, max((b - a) / 2, 0.4)
        ax.axvspan(mid - half, mid + half, color="tab:purple", alpha=0.3, lw=0,
                   label=("X stood or backed up while Z refocused (lines left out)" if k == 0
                          else None))
        ax.plot(lines["x_mm"][first:last + 1], lines["z_focal_mm"][first:last + 1], ":",
                color="tab:purple", lw=1.6,
                label="stage position while X stood or ran up again" if k == 0 else None)
        stood = lines["t_s"][last] - lines["t_s"][first] if "t_s" in lines else math.nan
        if np.isfinite(stood):
            ax.text(mid + half + 0.3, 0.03, "X stood\n%.1f s" % stood, transform=bottom,
                    fontsize=7.5, color="tab:purple", va="bottom")
    refocus = read_csv_columns(os.path.join(folder, "refocus.csv"))
    ticks = refocus.get("x_mm", np.array([]))
    if ticks.size:
        # A tick at the top edge for every command, pointing the way it moved the camera.
        top = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
        up = refocus["adjust_mm"] >= 0
        for sel, marker in ((up, "^"), (~up, "v")):
            if sel.any():
                ax.plot(ticks[sel], np.full(sel.sum(), 0.975), marker, transform=top, ms=7,
                        color="tab:red", clip_on=False, ls="none")
        ax.vlines(ticks, 0.0, 1.0, transform=top, color="tab:red", lw=0.6, alpha=0.45,
                  label="refocus command sent (%d: \u25b2 up, \u25bc down)" % ticks.size)
    ax.set_xlabel("scan position x of the camera line (mm)")
    ax.set_ylabel("height above the table (mm)")
    ax.set_xlim(float(np.min(x)), float(np.max(x)))
    title = "Track: %s \u2014 %s" % (run_title(folder, config), figures.in_focus_text())
    subtitle = figures.pause_text()
    ax.set_title(title + ("\n" + subtitle if subtitle else ""), fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0)
    fig.text(0.01, 0.01,
             "Orange: each laser reading turned into the height of the surface it hit, drawn "
             "where its spot was; it runs ahead of the camera, which is why the stage can move "
             "before a step arrives.", fontsize=8, color="0.3")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    save_figure(fig, out, dpi=110, metadata=png_text(title, subtitle))
    plt.close(fig)
    return title


# ---------------------------------------------------------------------------------------------
# defocus.png

def plot_defocus(folder, lines, config, out):
    figures = Figures(folder, lines)
    dof = number(config, "camera.dof_mm", 2.5)
    kept = subset(lines, kept_mask(lines))
    x = kept["x_mm"]
    signed = kept["surface_mm"] - kept["z_focal_mm"]
    spans = out_of_dof_spans(x, kept["in_dof"] > 0.5)
    whole_line = "in_dof_line" in kept and "rms_defocus_line_mm" in kept
    fig, axes = plt.subplots(2 if whole_line else 1, 1, figsize=(13, 7.4 if whole_line else 4.8),
                             sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [2, 1.15] if whole_line else [1]})
    ax = axes[0][0]
    ax.axhspan(-dof, dof, color="tab:green", alpha=0.15, lw=0,
               label="depth of field (\u00b1 %.1f mm)" % dof)
    for k, (a, b) in enumerate(spans):
        ax.axvspan(a, b, color="tab:red", alpha=0.12, lw=0,
                   label="track out of focus" if k == 0 else None)
    ax.plot(x, signed, color="black", lw=1.2, label="track pixel: surface \u2212 focal plane")
    ax.axhline(0, color="gray", lw=0.6)
    ax.set_ylabel("track defocus (mm)")
    title = "Defocus: %s \u2014 %s" % (run_title(folder, config), figures.defocus_text())
    subtitle = figures.pause_text()
    ax.set_title(title + ("\n" + subtitle if subtitle else ""), fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0)
    if whole_line:
        # The whole camera line is not flat on curved objects: its own panel.
        bx = axes[1][0]
        width_mm = number(config, "camera.pixels", 1600) * number(config, "camera.gsd_mm", 0.055)
        bx.plot(x, 100.0 * kept["in_dof_line"], color="tab:green", lw=1.2,
                label="pixels of the line within the DOF (%)")
        bx.set_ylabel("whole line in DOF (%)")
        bx.set_ylim(-5, 105)
        bx.grid(alpha=0.3)
        tx = bx.twinx()
        tx.plot(x, kept["rms_defocus_line_mm"], color="tab:purple", lw=1.0, ls="--",
                label="RMS |defocus| over the line (mm)")
        tx.set_ylabel("line RMS defocus (mm)")
        handles = bx.get_legend_handles_labels()[0] + tx.get_legend_handles_labels()[0]
        bx.legend(handles, [h.get_label() for h in handles], loc="upper left",
                  bbox_to_anchor=(1.07, 1.0), fontsize=8, borderaxespad=0)
        bx.set_title("Whole camera line (%.0f mm across): %.1f %% of its pixels in focus. Most of "
                     "the line is table, so a controller that follows the object on the track\n"
                     "takes the table beside it out of focus, and `none`, which stays on the "
                     "table, can score higher here than on the track." %
                     (width_mm, 100.0 * figures.in_dof_line), fontsize=8.5, loc="left")
    axes[-1][0].set_xlabel("scan position x of the camera line (mm)")
    axes[-1][0].set_xlim(float(np.min(x)), float(np.max(x)))
    fig.tight_layout()
    save_figure(fig, out, dpi=110, metadata=png_text(title, subtitle))
    plt.close(fig)
    return title


# ---------------------------------------------------------------------------------------------
# excerpt.png

def plot_excerpt(folder, lines, config, out):
    image, what = band_image(folder)
    if image is None:
        print("plot_run.py: %s: no excerpt.png (%s)" % (folder, what), file=sys.stderr)
        return False
    p = panel(controller_name(config), folder, image, what, lines, config)
    p["figures"] = Figures(folder, lines)
    excerpt_figure([p], "Excerpt: %s" % run_title(folder, config), out, closeups=3,
                   reference_in_focus=True)
    return True


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    folder = argv[1]
    csv = os.path.join(folder, "lines.csv")
    if not os.path.exists(csv):
        print("plot_run.py: %s: no lines.csv (not a run folder?)" % folder, file=sys.stderr)
        return 2
    lines = read_lines_csv(csv)
    if len(lines["x_mm"]) == 0 or not kept_mask(lines).any():
        print("plot_run.py: %s: lines.csv has no lines" % folder, file=sys.stderr)
        return 1
    config = yaml_scalars(os.path.join(folder, "config.yaml"))
    prerun = yaml_scalars(os.path.join(folder, "prerun.yaml"))
    plot_track(folder, lines, config, prerun, os.path.join(folder, "track.png"))
    plot_defocus(folder, lines, config, os.path.join(folder, "defocus.png"))
    ok = plot_excerpt(folder, lines, config, os.path.join(folder, "excerpt.png"))
    print("plot_run.py: wrote track.png, defocus.png%s in %s" %
          (", excerpt.png" if ok else "", folder))
    # A run without an image (scan --no-cube) has no excerpt to draw: said above, not a failure.
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

