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
import re
import sys
import textwrap

from script_start import start

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402
import numpy as np  # noqa: E402
from figure_file import save_figure  # noqa: E402

BAND_NM = 550.0
CLOSEUP_PX = 96     # a close-up's width in image pixels (5.3 mm at 0.055 mm)
CLOSEUP_ZOOM = 3    # screen pixels per image pixel across the line in a close-up
EXCERPT_DPI = 100
OUT_COLOUR = "#d62728"
IN_COLOUR = "#2ca02c"


# ---------------------------------------------------------------------------------------------
# Reading a run folder

def read_lines_csv(path):
    """lines.csv as a dict of float arrays (empty fields are NaN)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    cols = {}
    for i, name in enumerate(header):
        cols[name] = np.array([float(r[i]) if i < len(r) and r[i] not in ("", "null") else math.nan
                               for r in rows])
    return cols


def read_csv_columns(path):
    """Any small CSV of numbers (refocus.csv) as a dict of float arrays; {} when missing."""
    if not os.path.exists(path):
        return {}
    return read_lines_csv(path)


def yaml_scalars(path):
    """Flat 'section.key' -> text for the simple nested YAML linefocus writes (no YAML package)."""
    out = {}
    if not os.path.exists(path):
        return out
    stack = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            m = re.match(r"^( *)([A-Za-z0-9_]+):\s*(.*?)\s*$", line)
            if not m:
                continue
            depth = len(m.group(1)) // 2
            stack = stack[:depth] + [m.group(2)]
            if m.group(3) != "":
                out[".".join(stack)] = m.group(3).strip("'\"")
    return out


def number(d, key, default):
    try:
        return float(d[key])
    except (KeyError, ValueError):
        return default


def kept_mask(lines):
    """The lines the cube and metrics.yaml count: not the paused ones (pause-and-adjust lines over
    ground already scanned, while X stood, backed up or ran up again)."""
    if "paused" in lines:
        return lines["paused"] < 0.5
    return np.ones(len(lines["x_mm"]), dtype=bool)


def subset(lines, mask):
    return {k: v[mask] for k, v in lines.items()}


def controller_name(config):
    """The controller as the user named it: the oracles run the `none` policy under a driver, which
    config.yaml records as oracle.driver (oracle or oracle-lookahead)."""
    return config.get("oracle.driver") or config.get("controller_policy", "?")


def run_title(folder, config):
    scene = os.path.splitext(os.path.basename(config.get("scene", "?")))[0]
    return "%s, %s, %s speed (seed %s)" % (scene, controller_name(config), config.get("speed", "?"),
                                          config.get("sim.seed", "?"))


class Figures:
    """The run's headline figures: metrics.yaml's, formatted as `linefocus scan` prints them. A
    folder without metrics.yaml (an older run) gets them from lines.csv's counted lines."""

    def __init__(self, folder, lines):
        m = yaml_scalars(os.path.join(folder, "metrics.yaml"))
        kept = subset(lines, kept_mask(lines))
        self.source = "metrics.yaml"
        if not m:
            self.source = "lines.csv"
            d = kept["surface_mm"] - kept["z_focal_mm"]
            m = {"in_dof_track": np.mean(kept["in_dof"]), "rms_defocus_mm": math.sqrt(np.mean(d ** 2)),
                 "max_defocus_mm": np.max(np.abs(d)), "lines": len(d),
                 "paused_lines": len(lines["x_mm"]) - len(d), "pause_time_s": 0}
            if "in_dof_line" in kept:
                m["in_dof_line"] = np.mean(kept["in_dof_line"])
            if "rms_defocus_line_mm" in kept:
                m["rms_defocus_line_mm"] = math.sqrt(np.mean(kept["rms_defocus_line_mm"] ** 2))
        self.raw = m
        self.in_dof_track = number(m, "in_dof_track", math.nan)
        self.in_dof_line = number(m, "in_dof_line", math.nan)
        self.rms = number(m, "rms_defocus_mm", math.nan)
        self.max = number(m, "max_defocus_mm", math.nan)
        self.rms_line = number(m, "rms_defocus_line_mm", math.nan)
        self.lines = int(number(m, "lines", len(kept["x_mm"])))
        self.paused_lines = int(number(m, "paused_lines", 0))
        self.pause_time_s = number(m, "pause_time_s", 0.0)
        self.sharpness_ratio = number(m, "sharpness_ratio", 0.0)

    def in_focus_text(self):
        return "%.1f %% of the track in focus" % (100.0 * self.in_dof_track)

    def defocus_text(self):
        return "RMS %.3f mm, max %.3f mm on the track" % (self.rms, self.max)

    def pause_text(self):
        if self.paused_lines <= 0 and self.pause_time_s <= 0:
            return ""
        return ("X stopped %.1f s; its %d paused lines are not counted" %
                (self.pause_time_s, self.paused_lines))


def png_text(title, description=""):
    """PNG text chunks matplotlib writes with the image."""
    meta = {"Title": title, "Software": "linefocus scripts/plot_run.py"}
    if description:
        meta["Description"] = description
    return meta


# ---------------------------------------------------------------------------------------------
# track.png

def runs_of(mask):
    """(first, last) index pairs of the runs of True in mask."""
    out, start = [], None
    for i, v in enumerate(mask):
        if v and start is None:
            start = i
        if not v and start is not None:
            out.append((start, i - 1))
            start = None
    if start is not None:
        out.append((start, len(mask) - 1))
    return out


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

def out_of_dof_spans(x, in_dof):
    """(start, end) scan positions of runs of out-of-DOF lines."""
    return [(x[a], x[min(b + 1, len(x) - 1)]) for a, b in runs_of(~np.asarray(in_dof, bool))]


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
# Band images

def read_envi_band(folder, wavelength_nm):
    """(image lines x pixels, band wavelength) from cube.hdr/cube.raw (BIL uint16), or None."""
    hdr = os.path.join(folder, "cube.hdr")
    raw = os.path.join(folder, "cube.raw")
    if not (os.path.exists(hdr) and os.path.exists(raw)):
        return None
    text = open(hdr).read()

    def field(name):
        m = re.search(r"^\s*%s\s*=\s*(\{[^}]*\}|[^\n]*)" % name, text, re.M | re.I)
        return m.group(1).strip() if m else None

    samples, lines, bands = (int(field(k)) for k in ("samples", "lines", "bands"))
    if (field("interleave") or "").lower() != "bil" or field("data type") != "12":
        return None
    wl = [float(w) for w in field("wavelength").strip("{}").split(",")]
    band = int(np.argmin([abs(w - wavelength_nm) for w in wl]))
    order = ">" if field("byte order") == "1" else "<"
    cube = np.memmap(raw, dtype=order + "u2", mode="r", shape=(lines, bands, samples))
    return np.array(cube[:, band, :], dtype=np.float32), wl[band]


def band_image(folder):
    """(image, description) of the run's band image, or (None, reason)."""
    cube = read_envi_band(folder, BAND_NM)
    if cube is not None:
        return cube[0], "cube band %.0f nm (DN)" % cube[1]
    png = os.path.join(folder, "focus_band.png")
    if os.path.exists(png):
        # matplotlib reads a 16-bit PNG as 0..1; focus_band.png is stretched for the eye.
        return (plt.imread(png).astype(np.float32),
                "focus band %.0f nm (focus_band.png, stretched)" % BAND_NM)
    return None, "no cube and no focus_band.png in the run: a --no-cube scan renders no image"


def aligned(image, lines):
    """The image's rows and the lines they show: the cube (and focus_band.png) leave the paused
    lines out; an image that holds them too has them dropped here."""
    kept = kept_mask(lines)
    if image.shape[0] == len(kept) and not kept.all():
        image = image[kept]
    sub = subset(lines, kept)
    n = min(image.shape[0], len(sub["x_mm"]))
    return image[:n], {k: v[:n] for k, v in sub.items()}


def centre_half(image):
    pixels = image.shape[1]
    return image[:, pixels // 4: pixels - pixels // 4], pixels // 4


def panel(label, folder, image, what, lines, config):
    image, lines = aligned(image, lines)
    return {"label": label, "folder": folder, "image": image, "what": what, "lines": lines,
            "gsd": number(config, "camera.gsd_mm", 0.055), "dof": number(config, "camera.dof_mm", 2.5),
            "config": config}


def joint_stretch(panels):
    crops = [centre_half(p["image"])[0] for p in panels]
    return tuple(np.percentile(np.concatenate([c.ravel() for c in crops]), [1, 99]))


# ---------------------------------------------------------------------------------------------
# Close-up windows

def window_rows(p, x0, x1):
    x = p["lines"]["x_mm"]
    return np.where((x >= x0) & (x < x1))[0]


def window_defocus(p, x0, x1):
    rows = window_rows(p, x0, x1)
    if rows.size == 0:
        return math.nan
    return float(np.mean(p["lines"]["defocus_mm"][rows]))


def choose_windows(panels, count, lo, hi, reference_in_focus):
    """Close-up windows [(x0, x1, c0, c1)] shared by all panels: square (CLOSEUP_PX across, as many
    mm along), each holding the track's column. A window scores for a panel by how far out of
    focus the panel's track is there (capped at 4 DOF: past that every edge is a smear), the
    share of the window's lines out of focus, and the contrast the sharpest panel shows over those
    lines (its 3rd-97th percentile range, which blur does not shrink as it does gradients). The
    panels take turns, the one with the highest score first, each choosing its best window apart
    from those chosen; with reference_in_focus the last window is the best one in focus."""
    pixels = panels[0]["image"].shape[1]
    gsd = panels[0]["gsd"]
    w = min(CLOSEUP_PX, pixels)
    length_mm = w * gsd
    track = pixels // 2
    columns = sorted({min(max(track - w + w // 8 + k * (w // 8), 0), pixels - w)
                      for k in range(7)})
    x_all = np.concatenate([p["lines"]["x_mm"] for p in panels])
    x_min, x_max = float(np.min(x_all)), float(np.max(x_all))
    if x_max - x_min < length_mm:
        return [(x_min, x_max + 1e-9, columns[len(columns) // 2], columns[len(columns) // 2] + w)]
    span = hi - lo if hi > lo else 1.0
    dof = panels[0]["dof"]

    def contrast(p, rows):
        best = (0.0, columns[0])
        for c0 in columns:
            p3, p97 = np.percentile(p["image"][rows][:, c0:c0 + w], [3, 97])
            best = max(best, ((p97 - p3) / span, c0))
        return best

    candidates = []
    for x0 in np.arange(x_min, x_max - length_mm + 1e-9, length_mm / 4):
        x1 = x0 + length_mm
        defocus = [window_defocus(p, x0, x1) for p in panels]
        if not np.isfinite(defocus).all():
            continue
        ref = panels[int(np.nanargmin(defocus))]
        ref_rows = window_rows(ref, x0, x1)
        if ref_rows.size < 4:
            continue
        whole = contrast(ref, ref_rows)
        scores = []
        for p in panels:
            rows = window_rows(p, x0, x1)
            out = p["lines"]["defocus_mm"][rows] > dof
            share = float(np.mean(out)) if rows.size else 0.0
            if share < 0.5:
                scores.append((0.0, whole[1]))
                continue
            # The sharpest panel's contrast over the lines this one has out of focus (and 0.3 mm
            # either side, for the edge where they begin or end).
            xo = p["lines"]["x_mm"][rows][out]
            xr = ref["lines"]["x_mm"][ref_rows]
            inside = ref_rows[(xr >= xo.min() - 0.3) & (xr <= xo.max() + 0.3)]
            c, c0 = contrast(ref, inside) if inside.size >= 8 else whole
            scores.append((min(window_defocus(p, x0, x1), 4 * dof) * c * share, c0))
        candidates.append({"x0": x0, "x1": x1, "whole": whole, "scores": scores,
                           "best": min(defocus)})
    if not candidates:
        return []
    chosen = []

    def free(c, apart):
        return all(abs(c["x0"] - o["x0"]) >= apart for o in chosen)

    wanted = count - (1 if reference_in_focus else 0)
    turns = sorted(range(len(panels)), key=lambda i: -max(c["scores"][i][0] for c in candidates))
    # Well apart first (three window lengths), then merely apart.
    for apart in (3 * length_mm, length_mm):
        progress = True
        while len(chosen) < wanted and progress:
            progress = False
            for i in turns:
                if len(chosen) >= wanted:
                    break
                mine = [c for c in candidates if c["scores"][i][0] > 0 and free(c, apart)]
                if mine:
                    c = max(mine, key=lambda c: c["scores"][i][0])
                    chosen.append(dict(c, c0=c["scores"][i][1]))
                    progress = True
    # Nothing out of focus (or not enough): the edges with the most contrast.
    for c in sorted(candidates, key=lambda c: -c["whole"][0]):
        if len(chosen) >= wanted:
            break
        if free(c, length_mm):
            chosen.append(dict(c, c0=c["whole"][1]))
    if reference_in_focus:
        sharp = [c for c in candidates if c["best"] <= dof / 2 and c["whole"][0] >= 0.25 and
                 free(c, length_mm)]
        if sharp:
            c = max(sharp, key=lambda c: c["whole"][0])
            chosen.append(dict(c, c0=c["whole"][1]))
    chosen.sort(key=lambda c: c["x0"])
    return [(c["x0"], c["x1"], c["c0"], c["c0"] + w) for c in chosen]


# ---------------------------------------------------------------------------------------------
# Drawing an excerpt

def y_of_column(p, column):
    """Across-track position (mm) of a pixel column's left edge, 0 on the track."""
    return (column - p["image"].shape[1] // 2) * p["gsd"]


def draw_overview(ax, p, lo, hi, windows):
    crop, first = centre_half(p["image"])
    x = p["lines"]["x_mm"]
    y0, y1 = y_of_column(p, first), y_of_column(p, first + crop.shape[1])
    ax.imshow(crop, cmap="gray", vmin=lo, vmax=hi, aspect="auto",
              extent=(y0, y1, x[-1], x[0]), interpolation="antialiased")
    for k, (x0, x1, c0, c1) in enumerate(windows):
        a, b = y_of_column(p, c0), y_of_column(p, c1)
        ax.add_patch(plt.Rectangle((a, x0), b - a, x1 - x0, fill=False, ec="#ffdd00", lw=1.6))
        ax.text(b + 0.8, (x0 + x1) / 2, "ABCDEF"[k], color="#ffdd00", fontsize=10,
                fontweight="bold", va="center",
                bbox={"fc": "black", "ec": "none", "alpha": 0.55, "pad": 1})
    ax.set_xlim(y0, y1)
    ax.set_ylim(x[-1], x[0])
    ax.set_xlabel("across track y (mm)")
    ax.tick_params(labelleft=False)


def draw_focus_bar(ax, p):
    """A bar down the scan, red where the track is out of focus."""
    x = p["lines"]["x_mm"]
    ax.axvspan(0, 1, color=IN_COLOUR, alpha=0.35, lw=0)
    for a, b in out_of_dof_spans(x, p["lines"]["in_dof"] > 0.5):
        ax.axhspan(a, b, color=OUT_COLOUR, lw=0)
    ax.set_xlim(0, 1)
    ax.set_ylim(x[-1], x[0])
    ax.set_xticks([])
    ax.set_xlabel("out of\nfocus", fontsize=7, color=OUT_COLOUR)


def draw_defocus_strip(ax, p):
    x = p["lines"]["x_mm"]
    d = p["lines"]["defocus_mm"]
    dof = p["dof"]
    ax.fill_betweenx(x, 0, d, where=d > dof, color=OUT_COLOUR, alpha=0.5, lw=0)
    ax.plot(d, x, color="black", lw=0.8)
    ax.axvline(dof, color=IN_COLOUR, lw=1.0, ls="--")
    ax.set_ylim(x[-1], x[0])
    ax.set_xlim(0, max(2.0 * dof, float(np.nanmax(d)) * 1.05))
    ax.set_xlabel("|defocus|\n(mm)", fontsize=7)
    ax.tick_params(labelsize=7, labelleft=False)
    ax.grid(alpha=0.3, axis="x")


def draw_sharpness_strip(ax, p):
    x = p["lines"]["x_mm"]
    ref = p["lines"].get("sharpness_in_focus")
    if ref is None or not np.any(ref > 0):
        ax.set_axis_off()
        return False
    ratio = np.where(ref > 0, p["lines"]["sharpness"] / np.where(ref > 0, ref, 1.0), np.nan)
    k = 9  # a running median over 9 lines, the raw ratio behind it
    padded = np.pad(ratio, k // 2, mode="edge")
    smooth = np.array([np.nanmedian(padded[i:i + k]) for i in range(len(ratio))])
    ax.plot(ratio, x, color="0.7", lw=0.5)
    ax.plot(smooth, x, color="tab:blue", lw=1.0)
    ax.axvline(1.0, color="0.4", lw=0.8, ls=":")
    ax.set_ylim(x[-1], x[0])
    ax.set_xlim(0, 1.2)
    ax.set_xlabel("sharp-\nness", fontsize=7)
    ax.tick_params(labelsize=7, labelleft=False)
    return True


def draw_closeup(ax, p, window, lo, hi, letter):
    x0, x1, c0, c1 = window
    rows = window_rows(p, x0, x1)
    if rows.size == 0:
        ax.set_axis_off()
        return
    crop = p["image"][rows][:, c0:c1]
    x = p["lines"]["x_mm"][rows]
    a, b = y_of_column(p, c0), y_of_column(p, c1)
    # Nearest neighbour: every image pixel a block of screen pixels, no sample averaged away.
    ax.imshow(crop, cmap="gray", vmin=lo, vmax=hi, aspect="auto", interpolation="nearest",
              resample=False, extent=(a, b, x1, x0))
    ax.set_xlim(a, b)
    ax.set_ylim(x1, x0)
    d = p["lines"]["defocus_mm"][rows]
    share = float(np.mean(d > p["dof"]))
    if share > 0:
        text = "%s  OUT of focus: %.0f %% of lines, |defocus| \u2264 %.1f mm" % (
            letter, 100 * share, float(np.max(d)))
    else:
        text = "%s  in focus: |defocus| \u2264 %.1f mm" % (letter, float(np.max(d)))
    ax.set_title(text, fontsize=8, color=OUT_COLOUR if share > 0 else IN_COLOUR,
                 fontweight="bold", pad=3)
    for side in ax.spines.values():
        side.set_color(OUT_COLOUR if share > 0 else IN_COLOUR)
        side.set_linewidth(2.5)
    ax.tick_params(labelsize=7)


def excerpt_figure(panels, title, out, closeups, reference_in_focus):
    """Overviews side by side (one column per panel) with their strips, and close-ups: below each
    overview, or beside it when there is one panel. Laid out in inches, so that a close-up shows
    CLOSEUP_ZOOM screen pixels per image pixel across the line (more along it where the lines lie
    further apart than a pixel)."""
    lo, hi = joint_stretch(panels)
    windows = choose_windows(panels, closeups, lo, hi, reference_in_focus)
    single = len(panels) == 1
    gsd = panels[0]["gsd"]
    crop_mm = centre_half(panels[0]["image"])[0].shape[1] * gsd
    length_mm = max(float(np.ptp(p["lines"]["x_mm"])) for p in panels)
    close_in = min(CLOSEUP_PX, panels[0]["image"].shape[1]) * CLOSEUP_ZOOM / EXCERPT_DPI
    cell_h = 0.32 + close_in + 0.38  # title, image, tick labels
    bar_w, strip_w, gap = 0.24, 0.62, 0.07
    has_sharpness = any(np.any(p["lines"].get("sharpness_in_focus", np.zeros(1)) > 0)
                        for p in panels)
    strips_w = bar_w + strip_w + 2 * gap + (strip_w + gap if has_sharpness else 0.0)
    if single:
        over_h = max(len(windows) * cell_h - 0.55, 6.0)
        over_w = min(max(over_h * crop_mm / max(length_mm, 1e-6), 2.6), 6.0)
    else:
        over_w = max(close_in + 0.2 - strips_w, 2.2)
        over_h = min(max(over_w * length_mm / crop_mm, 3.5), 7.0)
    col_w = strips_w + over_w
    col_gap = 0.6
    left, right, bottom = 0.8, 0.4, 0.3
    fig_w = left + right + len(panels) * col_w + (len(panels) - 1) * col_gap
    if single:
        fig_w += 0.7 + close_in
    legend = ("Top%s: the centre half of the line, downscaled, boxes A-%s the close-ups; beside it "
              "a bar red where the track is out of focus, the track's |defocus| (dashed: the DOF, "
              "\u00b1%.1f mm)%s. Close-ups: full resolution, %d screen pixels per image pixel "
              "across (nearest neighbour, nothing averaged), taller blocks where lines lie further "
              "apart. One grey scale for all (1-99 %%): %s." %
              ("" if not single else " left", "ABCDEF"[max(len(windows) - 1, 0)],
               panels[0]["dof"],
               " and the line's sharpness over the same line rendered in focus (1 = as sharp; "
               "blue: 9-line median)" if has_sharpness else "", CLOSEUP_ZOOM, panels[0]["what"]))
    legend_lines = textwrap.wrap(legend, width=max(int((fig_w - 1.0) * 15), 40))
    head_top = 0.5 + 0.14 * len(legend_lines) + 0.15
    top = head_top + 0.45
    below = (over_h + 0.6) if single else (over_h + 0.6 + len(windows) * cell_h)
    side = len(windows) * cell_h if single else 0.0
    fig_h = top + max(below, side) + bottom
    fig = plt.figure(figsize=(fig_w, fig_h))

    def axes(x_in, y_top_in, w_in, h_in):
        return fig.add_axes([x_in / fig_w, 1 - (y_top_in + h_in) / fig_h, w_in / fig_w,
                             h_in / fig_h])

    fig.text(0.5, 1 - 0.15 / fig_h, title, ha="center", va="top", fontsize=11)
    fig.text(0.5 / fig_w, 1 - 0.5 / fig_h, "\n".join(legend_lines), fontsize=7.5, color="0.25",
             va="top", linespacing=1.25)
    for i, p in enumerate(panels):
        x_in = left + i * (col_w + col_gap)
        bar = axes(x_in, top, bar_w, over_h)
        draw_focus_bar(bar, p)
        bar.set_ylabel("scan position x (mm), scan downwards" if i == 0 else "", fontsize=8)
        bar.tick_params(labelsize=7, labelleft=(i == 0))
        cx = x_in + bar_w + gap
        draw_defocus_strip(axes(cx, top, strip_w, over_h), p)
        cx += strip_w + gap
        if has_sharpness:
            draw_sharpness_strip(axes(cx, top, strip_w, over_h), p)
            cx += strip_w + gap
        draw_overview(axes(cx, top, x_in + col_w - cx, over_h), p, lo, hi, windows)
        figures = p.get("figures")
        head = p["label"] + ("  \u2014  " + figures.in_focus_text() if figures else "")
        fig.text((x_in + col_w / 2) / fig_w, 1 - head_top / fig_h, head, ha="center", va="top",
                 fontsize=9, fontweight="bold")
        for k, window in enumerate(windows):
            if single:
                cx0, cy = x_in + col_w + 0.7, top + k * cell_h + 0.32
            else:
                cx0, cy = x_in + (col_w - close_in) / 2, top + over_h + 0.6 + k * cell_h + 0.32
            cax = axes(cx0, cy, close_in, close_in)
            draw_closeup(cax, p, window, lo, hi, "ABCDEF"[k])
            if i == 0:
                cax.set_ylabel("x (mm)", fontsize=8, labelpad=1)
    save_figure(fig, out, dpi=EXCERPT_DPI, metadata=png_text(title, legend))
    plt.close(fig)
    return title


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
