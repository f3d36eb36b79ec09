#!/usr/bin/python3
"""The plotting scripts on fresh runs: `linefocus scan --plots`, `linefocus compare --plots`,
`linefocus passive --plots` and scripts/plot_sweep.py on two sweeps must leave the PNGs they
promise, each a real picture (not blank).

usage: check_plots.py LINEFOCUS_BINARY SOURCE_DIR WORK_DIR
Exit 77 (skipped) when matplotlib or numpy is missing.
"""
import os
import shutil
import subprocess
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:
    print("check_plots.py: no matplotlib/numpy, skipped")
    sys.exit(77)


def run(args, cwd):
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        print("FAILED: %s\n%s\n%s" % (" ".join(args), r.stdout, r.stderr))
        sys.exit(1)
    return r


def check_png(path, min_px=300):
    if not os.path.exists(path):
        print("FAILED: %s was not written" % path)
        sys.exit(1)
    image = plt.imread(path)
    h, w = image.shape[:2]
    # A plot has text, lines and fills: many distinct grey levels, not one colour.
    grey = image[..., :3].mean(axis=-1) if image.ndim == 3 else image
    if h < min_px or w < min_px or np.std(grey) < 0.02:
        print("FAILED: %s is %dx%d, std %.3f: not a plot" % (path, w, h, np.std(grey)))
        sys.exit(1)


def main(binary, source, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    scene = os.path.join(source, "scenes", "tilted_wood.yaml")
    run([binary, "scan", scene, "--set", "camera.pixels=400", "--set", "camera.bands=16",
         "--controller", "thesis", "--out", "run", "--plots"],
        work)
    for name in ("track.png", "defocus.png", "excerpt.png"):
        check_png(os.path.join(work, "run", name))
    # A run without a cube has no image for the excerpt: the other two plots, and exit 0.
    run([binary, "scan", scene, "--no-cube", "--controller", "thesis", "--out", "nocube", "--plots"],
        work)
    for name in ("track.png", "defocus.png"):
        check_png(os.path.join(work, "nocube", name))
    if os.path.exists(os.path.join(work, "nocube", "excerpt.png")):
        print("FAILED: a --no-cube run got an excerpt.png it has no image for")
        sys.exit(1)
    run([binary, "compare", scene, "--controllers", "none,thesis-compat,oracle", "--out", "cmp",
         "--plots"], work)
    check_png(os.path.join(work, "cmp", "compare_bars.png"))
    check_png(os.path.join(work, "cmp", "excerpts_tilted_wood.png"))
    # A sweep of one key and one of two, each drawn by plot_sweep.py.
    scripts = os.path.join(source, "scripts")
    lego = os.path.join(source, "scenes", "lego.yaml")
    run([binary, "sweep", lego, "--controller", "thesis", "--vary",
         "controller.refocus_period_mm=2,3,4", "--out", "sweep1"], work)
    run([binary, "sweep", lego, "--controller", "thesis", "--vary",
         "controller.refocus_period_mm=2,3", "--vary", "controller.deadband_mm=0.25,0.5",
         "--out", "sweep2"], work)
    for name in ("sweep1", "sweep2"):
        run([sys.executable, os.path.join(scripts, "plot_sweep.py"), name], work)
        check_png(os.path.join(work, name, "sweep.png"))
    run([binary, "passive", scene, "--out", "passive", "--plots"], work)
    check_png(os.path.join(work, "passive", "passive.png"))
    print("check_plots.py: all plots written")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
