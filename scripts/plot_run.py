#!/usr/bin/python3
"""Plots one linefocus run folder (from `linefocus scan` or `linefocus compare`).

usage: scripts/plot_run.py RUN_FOLDER

Writes into the folder:
  track.png    the thesis's figure 29 style: the laser distance (as the surface height it implies
               at the spot) and the stage (focal plane) position against the scan position, with
               the true surface on the track and the depth-of-field band around the focal plane;
  defocus.png  the track pixel's defocus (surface - focal plane) along the scan with the DOF band,
               and the RMS defocus over the whole camera line;
  excerpt.png  a band image of the scan (the cube's band nearest 550 nm, or focus_band.png when
               the run rendered no cube), the centre half of the camera line, scan downwards.

Needs only Debian's python3-matplotlib and python3-numpy (a Python without them gets a one-line
message saying which is missing).
"""
import math
import os
import re
import sys

from script_start import start

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from figure_file import save_figure

BAND_NM = 550.0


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


def run_title(folder, config):
    controller = "oracle" if "oracle.driver" in config else config.get("controller_policy", "?")
    scene = os.path.splitext(os.path.basename(config.get("scene", "?")))[0]
    return "%s, %s, %s speed (seed %s)" % (scene, controller, config.get("speed", "?"),
                                          config.get("sim.seed", "?"))


def plot_track(folder, lines, config, prerun, out):
    dof = number(config, "camera.dof_mm", 2.5)
    tilt = math.radians(number(config, "rig.laser.tilt_deg", 15.0))
    offset = number(config, "rig.laser.offset_mm", 13.65)
    x, focal, surface = lines["x_mm"], lines["z_focal_mm"], lines["surface_mm"]
    fig, ax = plt.subplots(figsize=(11, 5.5))
    ax.fill_between(x, focal - dof, focal + dof, color="tab:blue", alpha=0.18, lw=0,
                    label="depth of field (focal plane \u00b1 %.1f mm)" % dof)
    ax.plot(x, surface, color="black", lw=1.2, label="true surface on the laser track")
    ax.plot(x, focal, color="tab:blue", lw=1.5, label="stage position (focal plane height)")
    if "laser_mm" in lines and np.isfinite(lines["laser_mm"]).any():
        # The reading d along the tilted beam puts the surface (d - d_ref) cos(tilt) below the
        # focal plane, at the spot: offset ahead, pulled back by the height difference * tan(tilt).
        d_ref = number(prerun, "reference_distance_mm", float(np.nanmedian(lines["laser_mm"])))
        drop = (lines["laser_mm"] - d_ref) * math.cos(tilt)
        h = focal - drop
        ax.plot(x + offset - drop * math.tan(tilt), h, ".", ms=2.0, color="tab:orange",
                label="laser distance, as surface height at its spot (d_ref %.2f mm)" % d_ref)
    ax.set_xlabel("scan position x of the camera line (mm)")
    ax.set_ylabel("height above the table (mm)")
    ax.set_xlim(x.min(), x.max())
    inside = 100.0 * np.mean(lines["in_dof"])
    ax.set_title("Track: %s \u2014 %.1f %% of lines in focus on the track" %
                 (run_title(folder, config), inside))
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    save_figure(fig, out, dpi=120)
    plt.close(fig)


def out_of_dof_spans(x, in_dof):
    """(start, end) scan positions of runs of out-of-DOF lines."""
    spans, start = [], None
    for i, ok in enumerate(in_dof):
        if not ok and start is None:
            start = x[i]
        if ok and start is not None:
            spans.append((start, x[i]))
            start = None
    if start is not None:
        spans.append((start, x[-1]))
    return spans


def plot_defocus(folder, lines, config, out):
    dof = number(config, "camera.dof_mm", 2.5)
    x = lines["x_mm"]
    signed = lines["surface_mm"] - lines["z_focal_mm"]
    spans = out_of_dof_spans(x, lines["in_dof"] > 0.5)
    whole_line = "in_dof_line" in lines and "rms_defocus_line_mm" in lines
    fig, axes = plt.subplots(2 if whole_line else 1, 1, figsize=(11, 6.5 if whole_line else 4.5),
                             sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [2, 1] if whole_line else [1]})
    ax = axes[0][0]
    ax.axhspan(-dof, dof, color="tab:green", alpha=0.15, lw=0,
               label="depth of field (\u00b1 %.1f mm)" % dof)
    for k, (a, b) in enumerate(spans):
        ax.axvspan(a, b, color="tab:red", alpha=0.12, lw=0,
                   label="track out of focus" if k == 0 else None)
    ax.plot(x, signed, color="black", lw=1.2, label="track pixel: surface \u2212 focal plane")
    ax.axhline(0, color="gray", lw=0.6)
    ax.set_ylabel("track defocus (mm)")
    rms = math.sqrt(np.mean(signed ** 2))
    ax.set_title("Defocus: %s \u2014 RMS %.3f mm, max %.2f mm on the track" %
                 (run_title(folder, config), rms, np.max(np.abs(signed))))
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    if whole_line:
        # The whole camera line (88 mm across) is not flat on curved objects: its own panel.
        bx = axes[1][0]
        bx.plot(x, 100.0 * lines["in_dof_line"], color="tab:green", lw=1.2,
                label="pixels of the line within the DOF (%)")
        bx.set_ylabel("whole line in DOF (%)")
        bx.set_ylim(-5, 105)
        bx.grid(alpha=0.3)
        tx = bx.twinx()
        tx.plot(x, lines["rms_defocus_line_mm"], color="tab:purple", lw=1.0, ls="--",
                label="RMS |defocus| over the line (mm)")
        tx.set_ylabel("line RMS defocus (mm)")
        handles = bx.get_legend_handles_labels()[0] + tx.get_legend_handles_labels()[0]
        bx.legend(handles, [h.get_label() for h in handles], loc="best", fontsize=8)
    axes[-1][0].set_xlabel("scan position x of the camera line (mm)")
    axes[-1][0].set_xlim(x.min(), x.max())
    fig.tight_layout()
    save_figure(fig, out, dpi=120)
    plt.close(fig)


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
        return cube[0], "cube band %.0f nm" % cube[1]
    png = os.path.join(folder, "focus_band.png")
    if os.path.exists(png):
        # matplotlib scales a 16-bit PNG to 0..1: back to DN.
        return (plt.imread(png).astype(np.float32) * 65535.0,
                "focus band %.0f nm (no cube rendered)" % BAND_NM)
    return None, "no cube and no focus_band.png in the run: a --no-cube scan renders no image"


def centre_half(image):
    pixels = image.shape[1]
    return image[:, pixels // 4: pixels - pixels // 4], pixels // 4


def show_excerpt(ax, image, lines, gsd_mm, vmin, vmax):
    """Draws the centre half of the line, scan downwards, axes in mm; marks out-of-DOF lines."""
    crop, first = centre_half(image)
    half_mm = crop.shape[1] * gsd_mm / 2
    if "paused" in lines:  # lines over ground already scanned are not in the cube
        kept = lines["paused"] < 0.5
        lines = {k: v[kept] for k, v in lines.items()}
    x = lines["x_mm"][: crop.shape[0]]
    im = ax.imshow(crop, cmap="gray", vmin=vmin, vmax=vmax, aspect="equal",
                   extent=(-half_mm, half_mm, x[-1], x[0]), interpolation="antialiased")
    for a, b in out_of_dof_spans(x, lines["in_dof"][: crop.shape[0]] > 0.5):
        ax.plot([-half_mm, -half_mm], [a, b], color="red", lw=5, solid_capstyle="butt")
    ax.set_xlabel("across track y (mm)")
    ax.set_ylabel("scan position x (mm), scan downwards")
    return im


def plot_excerpt(folder, lines, config, out):
    image, what = band_image(folder)
    if image is None:
        print("plot_run.py: %s: no excerpt.png (%s)" % (folder, what), file=sys.stderr)
        return False
    gsd = number(config, "camera.gsd_mm", 0.055)
    lo, hi = np.percentile(centre_half(image)[0], [1, 99])
    fig, ax = plt.subplots(figsize=(6.5, 9), constrained_layout=True)
    im = show_excerpt(ax, image, lines, gsd, lo, hi)
    ax.set_title("Excerpt: %s\n%s; red bar: track out of focus" % (run_title(folder, config), what),
                 fontsize=9)
    fig.colorbar(im, ax=ax, fraction=0.05, shrink=0.6, label="signal (DN, 1-99 % stretch)")
    save_figure(fig, out, dpi=120)
    plt.close(fig)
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
    if len(lines["x_mm"]) == 0:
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
