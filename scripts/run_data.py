"""Reading a linefocus run folder for the plotting scripts: lines.csv and the other CSVs,
the simple YAML files linefocus writes (config.yaml, metrics.yaml, prerun.yaml), the run's headline
figures as metrics.yaml gives them, and its band image (the cube's band nearest 550 nm, or
focus_band.png). Needs numpy and matplotlib; the scripts check for them first."""
import math
import os
import re

import matplotlib.pyplot as plt
import numpy as np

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
    meta = {"Title": title, "Software": "linefocus scripts"}
    if description:
        meta["Description"] = description
    return meta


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


def out_of_dof_spans(x, in_dof):
    """(start, end) scan positions of runs of out-of-DOF lines."""
    return [(x[a], x[min(b + 1, len(x) - 1)]) for a, b in runs_of(~np.asarray(in_dof, bool))]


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


