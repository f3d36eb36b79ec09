#!/usr/bin/env python3
"""Opens a simulated cube with an independent ENVI reader (Debian's python3-spectral) and checks
its shape against lines.csv and the requested camera, that its values vary, and the header's
metadata as spectral reads it: one fwhm per band, `default bands` (1-based, as the ENVI format
numbers bands) naming the quicklook's bands nearest 640/550/460 nm, the pixel size in metres,
and the run (scene, controller, speed, seed, version). A second run of the same scene, config
and seed writes the same header byte for byte: it carries no date. focus_band.png holds the
cube's lines, stretched.

usage: check_envi_spectral.py LINEFOCUS_BINARY SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) when the spectral module is not installed."""
import os
import shutil
import subprocess
import sys

try:
    import numpy as np
    import spectral
except ImportError as e:  # pragma: no cover
    print(f"skipped: {e} (install python3-spectral)")
    sys.exit(77)

binary, source, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)


def scan(name):
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)  # the last run's: linefocus refuses an existing --out
    shutil.rmtree(out + ".partial", ignore_errors=True)
    cmd = [binary, "scan", os.path.join(source, "scenes", "lego.yaml"), "--set",
           "camera.pixels=200", "--set", "camera.bands=24", "--seed", "3", "--out", out]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return out


out = scan("spectral-run")
img = spectral.open_image(os.path.join(out, "cube.hdr"))
with open(os.path.join(out, "lines.csv")) as f:
    csv_lines = sum(1 for _ in f) - 1
print(f"spectral.open_image: lines={img.nrows} samples={img.ncols} bands={img.nbands} "
      f"interleave={img.interleave}; lines.csv rows={csv_lines}")
assert img.ncols == 200, img.ncols
assert img.nbands == 24, img.nbands
assert img.nrows == csv_lines, (img.nrows, csv_lines)
cube = img.load()
assert cube.dtype == np.uint16 or np.issubdtype(cube.dtype, np.floating)
wl = [float(w) for w in img.metadata["wavelength"]]
assert len(wl) == 24 and abs(wl[0] - 400) < 1e-6 and abs(wl[-1] - 1000) < 1e-6, wl
spread = float(np.std(cube))
print(f"value range {cube.min()}..{cube.max()}, std {spread:.1f}")
assert spread > 10, "cube values are (nearly) constant"

# Header metadata, as spectral reads it.
meta = img.metadata
fwhm = [float(f) for f in meta["fwhm"]]
step = (1000.0 - 400.0) / 23
assert len(fwhm) == 24 and all(abs(f - step) < 1e-9 for f in fwhm), fwhm
assert img.bands.bandwidths is not None and len(img.bands.bandwidths) == 24
default = [int(b) for b in meta["default bands"]]
# ENVI numbers bands from 1 here (spectral's own viewer reads them as 0-based indices, one band
# off; the format's definition is what the header follows).
nearest = [min(range(24), key=lambda b: abs(wl[b] - target)) + 1 for target in (640, 550, 460)]
assert default == nearest, (default, nearest)
size = meta["pixel size"]
assert size[2].replace(" ", "").lower() == "units=meters", size
across, along = float(size[0]), float(size[1])
assert abs(across - 0.055e-3) < 1e-12, across
with open(os.path.join(out, "lines.csv")) as f:
    header = f.readline().strip().split(",")
    rows = [r.strip().split(",") for r in f if r.strip()]
x = [float(r[header.index("x_mm")]) for r in rows if r[header.index("paused")] == "0"]
spacing_m = (x[-1] - x[0]) / (len(x) - 1) * 1e-3
assert abs(along - spacing_m) < 1e-9, (along, spacing_m)
expected = {"linefocus scene": "lego", "linefocus controller": "thesis",
            "linefocus speed": "normal", "linefocus seed": "3"}
for key, value in expected.items():
    assert meta.get(key) == value, (key, meta.get(key))
assert meta.get("linefocus version"), meta.keys()
print("metadata: fwhm %.3f nm x 24, default bands %s (1-based), pixel size %.3g x %.3g m, %s"
      % (fwhm[0], default, across, along,
         ", ".join("%s=%s" % (k, meta[k]) for k in sorted(meta) if k.startswith("linefocus"))))

# Deterministic: the same scene, config and seed write the same header (no date in it).
again = scan("spectral-run-again")
with open(os.path.join(out, "cube.hdr"), "rb") as a, open(os.path.join(again, "cube.hdr"), "rb") as b:
    assert a.read() == b.read(), "two runs of one scene, config and seed wrote different headers"

# focus_band.png: the cube's lines (paused ones left out as there), stretched 1-99 %.
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("no matplotlib: focus_band.png not checked")
else:
    band = plt.imread(os.path.join(out, "focus_band.png"))
    assert band.shape == (img.nrows, 200), band.shape
    lo, hi = np.percentile(band, [1, 99])
    print("focus_band.png: %dx%d, 1-99 %% of its values %.2f..%.2f of full scale"
          % (band.shape[1], band.shape[0], lo, hi))
    assert lo < 0.05 and hi > 0.9, (lo, hi)
print("ok")
