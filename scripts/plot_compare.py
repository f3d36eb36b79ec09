#!/usr/bin/python3
"""Plots the output folder of `linefocus compare`.

usage: scripts/plot_compare.py COMPARE_DIR

Writes into the folder:
  excerpts_<scene>.png  side-by-side band images of one scene, as the thesis's figures 30, 32
                        and 34: normal speed, high speed and no focusing (with the thesis-compat
                        controller, else thesis), plus the oracle at normal speed when it was run;
                        each with a bar red where the track is out of focus and a strip of its
                        defocus and sharpness, and below them the same close-ups in every panel
                        at full resolution (nearest neighbour), where the track is most out of
                        focus in one of them; one grey scale for all panels so their sharpness
                        compares;
  compare_bars.png      the compare table as bars: in-DOF fraction on the track (with the spread
                        over seeds), RMS track defocus and the sharpness ratio per controller.

Needs only Debian's python3-matplotlib and python3-numpy; imports run_data.py and
excerpt_figure.py from this folder.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_start import start  # noqa: E402

if __name__ == "__main__":
    start(__doc__)
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import run_data  # noqa: E402
from excerpt_figure import excerpt_figure, panel  # noqa: E402
from figure_file import save_figure  # noqa: E402

COLOURS = {"none": "tab:gray", "thesis": "tab:blue", "thesis-compat": "tab:orange",
           "planned": "tab:red", "pause-and-adjust": "tab:purple",
           "oracle-lookahead": "tab:olive", "oracle": "tab:green"}


def read_table(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ordered(values):
    out = []
    for v in values:
        if v not in out:
            out.append(v)
    return out


def run_folder(folder, scene, controller, speed, seed=1):
    path = os.path.join(folder, "runs", "%s-%s-%s-%d" % (scene, controller, speed, seed))
    return path if os.path.exists(os.path.join(path, "lines.csv")) else None


def plot_excerpts(folder, scene, controllers):
    focusing = next((c for c in ("thesis-compat", "thesis") if c in controllers), None)
    panels = []
    if focusing:
        panels += [(focusing, "normal", "%s, normal speed" % focusing),
                   (focusing, "high", "%s, high speed" % focusing)]
    panels.append(("none", "normal", "none (no focusing), normal"))
    if "oracle" in controllers:
        panels.append(("oracle", "normal", "oracle (physical limit), normal"))
    shown = []
    for controller, speed, label in panels:
        path = run_folder(folder, scene, controller, speed)
        if not path:
            continue
        image, what = run_data.band_image(path)
        if image is None:
            continue
        lines = run_data.read_lines_csv(os.path.join(path, "lines.csv"))
        config = run_data.yaml_scalars(os.path.join(path, "config.yaml"))
        p = panel(label, path, image, what, lines, config)
        p["figures"] = run_data.Figures(path, lines)
        shown.append(p)
    if not shown:
        return None
    out = os.path.join(folder, "excerpts_%s.png" % scene)
    excerpt_figure(shown, "%s: the same scene under each controller (scan downwards)" %
                            scene, out, closeups=3, reference_in_focus=False)
    return out


def plot_bars(folder, rows):
    scenes = ordered(r["scene"] for r in rows)
    speeds = ordered(r["speed"] for r in rows)
    controllers = ordered(r["controller"] for r in rows)
    groups = [(s, v) for s in scenes for v in speeds]
    by_key = {(r["scene"], r["speed"], r["controller"]): r for r in rows}

    def values(metric, scale=1.0):
        out = {}
        for c in controllers:
            mean, sd = [], []
            for g in groups:
                r = by_key.get((g[0], g[1], c))
                ok = r is not None and r[metric + "_mean"] != ""
                mean.append(scale * float(r[metric + "_mean"]) if ok else np.nan)
                sd.append(scale * float(r[metric + "_sd"]) if ok else 0.0)
            out[c] = (np.array(mean), np.array(sd))
        return out

    panels = [("in_dof_track", 100.0, "track lines in DOF (%)", False),
              ("rms_defocus_mm", 1.0, "RMS track defocus (mm)", True),
              ("sharpness_ratio", 1.0, "sharpness vs all-in-focus", False)]
    fig, axes = plt.subplots(len(panels), 1, figsize=(max(8, 1.6 * len(groups) + 3), 10),
                             sharex=True)
    width = 0.8 / len(controllers)
    centres = np.arange(len(groups))
    for ax, (metric, scale, label, log) in zip(axes, panels):
        vals = values(metric, scale)
        for k, c in enumerate(controllers):
            mean, sd = vals[c]
            ax.bar(centres + (k - (len(controllers) - 1) / 2) * width, mean, width, yerr=sd,
                   capsize=2, color=COLOURS.get(c, None), label=c)
        ax.set_ylabel(label)
        if log:
            ax.set_yscale("log")
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylim(0, 105)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncol=len(controllers),
               fontsize=9, title="controller", title_fontsize=9, bbox_to_anchor=(0.5, 0.965))
    axes[-1].set_xticks(centres)
    axes[-1].set_xticklabels(["%s\n%s speed" % g for g in groups])
    axes[-1].set_xlabel("scene and scan speed")
    fig.suptitle("linefocus compare: focus quality per controller (error bars: spread over seeds)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    out = os.path.join(folder, "compare_bars.png")
    save_figure(fig, out, dpi=110)
    plt.close(fig)
    return out


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    folder = argv[1]
    table = os.path.join(folder, "compare.csv")
    if not os.path.exists(table):
        print("plot_compare.py: %s: no compare.csv (not a compare folder?)" % folder,
              file=sys.stderr)
        return 2
    rows = read_table(table)
    written = [plot_bars(folder, rows)]
    controllers = ordered(r["controller"] for r in rows)
    for scene in ordered(r["scene"] for r in rows):
        out = plot_excerpts(folder, scene, controllers)
        if out:
            written.append(out)
    print("plot_compare.py: wrote " + ", ".join(os.path.basename(w) for w in written) +
          " in " + folder)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
