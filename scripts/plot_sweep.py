#!/usr/bin/python3
"""Draws a linefocus sweep: the chosen metric over one varied key (a curve) or two (a heat map),
one panel per scene and speed, with the default settings and the best setting marked.

usage: scripts/plot_sweep.py SWEEP_DIR [--metric METRIC] [--out FILE.png]

SWEEP_DIR is the output folder of `linefocus sweep` (its sweep.csv). With one varied key each
panel is the metric's mean over the seeds against the key's values, the spread over the seeds as
error bars, the default settings a red star on the curve and the best value a green ring. With
two keys each panel is a heat map over both, every cell labelled with its value, on one colour
scale shared by all panels (so that equal colours mean equal values), the default cell ringed in
red and the best one boxed in green. Axes are labelled in words with units, the config key
beneath; fractions (the in-DOF shares) are shown in %.

  --metric METRIC  any metric of sweep.csv (the <metric>_mean columns), e.g. in_dof_track,
                   in_dof_line, rms_defocus_mm, max_defocus_mm, longest_out_of_focus_mm,
                   artifact_lines, max_jitter_px, sharpness_ratio      (default in_dof_track)
  --out FILE.png   where to write the figure                  (default SWEEP_DIR/sweep.png)
  -h, --help       this help

Needs only Debian's python3-matplotlib and python3-numpy (a Python without them gets a one-line
message saying which is missing).
"""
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
from matplotlib.lines import Line2D  # noqa: E402
from figure_file import save_figure  # noqa: E402

FIXED = {"scene", "speed", "is_default", "seeds", "failed"}

# name -> (words, unit, scale to the unit, which way is better: +1 higher, -1 lower, 0 neither)
METRICS = {
    "in_dof_track": ("track lines in focus", "%", 100.0, +1),
    "in_dof_line": ("pixels of the line in focus", "%", 100.0, +1),
    "rms_defocus_mm": ("RMS track defocus", "mm", 1.0, -1),
    "max_defocus_mm": ("largest track defocus", "mm", 1.0, -1),
    "rms_defocus_line_mm": ("RMS defocus over the line", "mm", 1.0, -1),
    "max_defocus_line_mm": ("largest defocus over the line", "mm", 1.0, -1),
    "longest_out_of_focus_mm": ("longest stretch out of focus", "mm", 1.0, -1),
    "longest_out_of_focus_start_mm": ("start of the longest stretch out of focus", "mm", 1.0, 0),
    "artifact_lines": ("jitter lines (line of sight off > 0.5 px)", "lines", 1.0, -1),
    "max_jitter_px": ("largest jitter", "px", 1.0, -1),
    "rms_distortion_px": ("RMS image distortion", "px", 1.0, -1),
    "max_distortion_px": ("largest image distortion", "px", 1.0, -1),
    "sharpness_ratio": ("sharpness over the all-in-focus image", "", 1.0, +1),
    "adjustments": ("Z adjustments", "", 1.0, 0),
    "max_z_speed_mm_s": ("fastest Z move", "mm/s", 1.0, 0),
    "lines": ("camera lines", "", 1.0, 0),
    "paused_lines": ("paused lines", "", 1.0, 0),
    "pause_time_s": ("time X stood", "s", 1.0, 0),
}

# Unit suffixes of config keys, longest first.
UNITS = [("_counts_per_mm", "counts/mm"), ("_counts_per_s", "counts/s"), ("_mm_s2", "mm/s\u00b2"),
         ("_mm_s", "mm/s"), ("_counts", "counts"), ("_mm", "mm"), ("_px", "px"), ("_deg", "deg"),
         ("_hz", "Hz"), ("_nm", "nm"), ("_dn", "DN"), ("_s", "s")]
GROUPS = {"controller": "", "controller.vibration": "believed vibration: ", "rig.laser": "laser: ",
          "rig.x": "X stage: ", "rig.z": "Z stage: ", "rig.vibration": "vibration: ",
          "camera": "camera: ", "calibration": "believed: ", "sim": "simulation: "}


def metric_info(name):
    return METRICS.get(name, (name.replace("_", " "), "", 1.0, 0))


def metric_label(name):
    words, unit, _, _ = metric_info(name)
    return "%s (%s)" % (words, unit) if unit else words


def key_label(key):
    """'controller.refocus_period_mm' -> 'refocus period (mm)' over the key itself."""
    group, _, last = key.rpartition(".")
    unit = ""
    for suffix, text in UNITS:
        if last.endswith(suffix):
            last, unit = last[: -len(suffix)], text
            break
    words = GROUPS.get(group, group + ": " if group else "") + last.replace("_", " ")
    return "%s%s\n%s" % (words, " (%s)" % unit if unit else "", key)


def value_text(v, unit):
    if not np.isfinite(v):
        return ""
    if unit == "%":
        return "%.1f" % v
    return "%.3g" % v


def best_indices(values, better):
    """Indices of the best finite values (all of the equals), or [] where no way is better or
    where every value is the same (a flat panel has no best setting)."""
    v = np.asarray(values, dtype=float)
    finite = np.isfinite(v)
    if better == 0 or not finite.any():
        return []
    top = np.nanmax(v) if better > 0 else np.nanmin(v)
    tied = [i for i in range(len(v)) if finite[i] and abs(v[i] - top) <= 1e-9 * max(1.0, abs(top))]
    return [] if len(tied) == int(finite.sum()) and len(tied) > 1 else tied


def flat_note(values, unit):
    v = np.asarray([x for x in values if np.isfinite(x)])
    if v.size > 1 and np.ptp(v) <= 1e-9 * max(1.0, float(np.max(np.abs(v)))):
        return " (every setting: %s%s)" % (value_text(float(v[0]), unit),
                                           " %" if unit == "%" else "")
    return ""


def shared_limits(values, unit):
    """One colour range for every panel; a flat one gets a range around its value, not +-10 %."""
    finite = np.asarray([v for v in values if np.isfinite(v)])
    lo, hi = float(finite.min()), float(finite.max())
    if hi - lo < 1e-9:
        pad = 1.0 if unit == "%" else max(abs(hi) * 0.01, 1e-6)
        lo, hi = lo - pad, hi + (0.0 if unit == "%" and hi >= 100.0 - 1e-9 else pad)
    return lo, hi


def panel_rows(rows, scene, speed):
    return [r for r in rows if r["scene"] == scene and r["speed"] == speed]


def draw_curve(ax, sub, key, col, sd_col, scale, unit, better):
    pts = sorted((float(r[key]), scale * float(r[col]), scale * float(r[sd_col] or 0),
                  r["is_default"] == "1") for r in sub if r[col])
    x = np.array([p[0] for p in pts])
    y = np.array([p[1] for p in pts])
    sd = np.array([p[2] for p in pts])
    ax.errorbar(x, y, yerr=sd, marker="o", ms=4, capsize=3, color="tab:blue", zorder=2)
    for xi, yi, _, is_default in pts:
        if is_default:  # a point of the curve like any other
            ax.plot(xi, yi, "*", color="red", ms=15, mec="darkred", zorder=4)
    for b in best_indices(y, better):
        ax.plot(x[b], y[b], "o", ms=14, mfc="none", mec="tab:green", mew=2.2, zorder=3)
    lo, hi = float(np.min(y - sd)), float(np.max(y + sd))
    span = max(hi - lo, 2.0 if unit == "%" else max(abs(hi) * 0.02, 1e-6))
    mid = (lo + hi) / 2
    top = mid + 0.6 * span
    if unit == "%" and hi <= 100.0 + 1e-9:
        top = min(top, 100.5)
    ax.set_ylim(top - 1.2 * span, top)
    ax.set_xlabel(key_label(key), fontsize=9)
    ax.grid(alpha=0.3)
    return flat_note(y, unit)


def draw_heat(ax, sub, kx, ky, col, scale, unit, better, limits, cmap):
    xs = sorted({float(r[kx]) for r in sub})
    ys = sorted({float(r[ky]) for r in sub})
    z = np.full((len(ys), len(xs)), np.nan)
    default = None
    for r in sub:
        if r[col]:
            i, j = ys.index(float(r[ky])), xs.index(float(r[kx]))
            z[i, j] = scale * float(r[col])
            if r["is_default"] == "1":
                default = (j, i)
    im = ax.imshow(z, origin="lower", aspect="auto", cmap=cmap, vmin=limits[0], vmax=limits[1],
                   extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
    norm = im.norm
    for i in range(len(ys)):
        for j in range(len(xs)):
            if np.isfinite(z[i, j]):
                shade = cmap(norm(z[i, j]))
                light = 0.299 * shade[0] + 0.587 * shade[1] + 0.114 * shade[2] > 0.55
                ax.text(j, i, value_text(z[i, j], unit), ha="center", va="center", fontsize=7.5,
                        color="black" if light else "white")
    for b in best_indices(z.ravel(), better):
        bi, bj = divmod(b, len(xs))
        ax.add_patch(plt.Rectangle((bj - 0.5, bi - 0.5), 1, 1, fill=False, ec="lime", lw=3))
    if default is not None:
        ax.add_patch(plt.Circle(default, 0.42, fill=False, ec="red", lw=2.0, ls="--"))
    ax.set_xticks(range(len(xs)), ["%g" % v for v in xs])
    ax.set_yticks(range(len(ys)), ["%g" % v for v in ys])
    ax.set_xlabel(key_label(kx), fontsize=9)
    ax.set_ylabel(key_label(ky), fontsize=9)
    return im, flat_note(z.ravel(), unit)


def main():
    ap = argparse.ArgumentParser(prog="plot_sweep.py", description=__doc__,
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
    col, sd_col = a.metric + "_mean", a.metric + "_sd"
    if col not in rows[0]:
        known = ", ".join(k[:-5] for k in rows[0] if k.endswith("_mean"))
        sys.exit(f"plot_sweep: {path}: no metric '{a.metric}' (known: {known})")
    keys = [k for k in rows[0] if k not in FIXED and not k.endswith("_mean") and not k.endswith("_sd")]
    if len(keys) not in (1, 2):
        sys.exit(f"plot_sweep: can draw one or two varied keys, the sweep has {len(keys)}")
    words, unit, scale, better = metric_info(a.metric)
    panels = sorted({(r["scene"], r["speed"]) for r in rows}, key=lambda p: (p[0], p[1] != "normal"))
    ncol = min(len(panels), 2 if len(panels) <= 4 else 3)
    nrow = (len(panels) + ncol - 1) // ncol
    heat = len(keys) == 2
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.6 * ncol + (1.2 if heat else 0), 4.4 * nrow + 1.3),
                             squeeze=False)
    cmap = plt.get_cmap("viridis" if better >= 0 else "viridis_r")
    limits = None
    if heat:
        limits = shared_limits([scale * float(r[col]) for r in rows if r[col]], unit)
    im = None
    for ax, (scene, speed) in zip(axes.flat, panels):
        sub = panel_rows(rows, scene, speed)
        if heat:
            im, note = draw_heat(ax, sub, keys[1], keys[0], col, scale, unit, better, limits, cmap)
        else:
            note = draw_curve(ax, sub, keys[0], col, sd_col, scale, unit, better)
            ax.set_ylabel(metric_label(a.metric), fontsize=9)
        ax.set_title(f"{scene}, {speed} speed{note}", fontsize=11)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    handles = [Line2D([], [], ls="none", marker="*", color="red", ms=13, mec="darkred",
                      label="default settings")]
    if heat:
        handles = [Line2D([], [], ls="none", marker="o", mfc="none", mec="red", ms=13, mew=2,
                          label="default settings (dashed ring)")]
        if better != 0:
            handles.append(Line2D([], [], ls="none", marker="s", mfc="none", mec="lime", ms=13,
                                  mew=3, label="best in the panel (%s)" %
                                  ("highest" if better > 0 else "lowest")))
    else:
        handles.insert(0, Line2D([], [], marker="o", ms=4, color="tab:blue",
                                 label="mean over the seeds, bars: their spread"))
        if better != 0:
            handles.append(Line2D([], [], ls="none", marker="o", mfc="none", mec="tab:green",
                                  ms=13, mew=2, label="best in the panel (%s)" %
                                  ("highest" if better > 0 else "lowest")))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9,
               frameon=False, bbox_to_anchor=(0.5, 0.0))
    fig.suptitle("linefocus sweep: %s" % metric_label(a.metric), fontsize=12)
    fig.tight_layout(rect=(0, 0.06, 0.9 if heat else 1.0, 0.96))
    if heat:
        cax = fig.add_axes([0.92, 0.18, 0.018, 0.66])
        fig.colorbar(im, cax=cax, label="%s, one scale for all panels" % metric_label(a.metric))
    out = a.out or os.path.join(a.sweep_dir, "sweep.png")
    save_figure(fig, out, dpi=90, metadata={"Title": "linefocus sweep: " + metric_label(a.metric)})
    print(out)


if __name__ == "__main__":
    main()
