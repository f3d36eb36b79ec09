#!/usr/bin/env python3
"""Opens a simulated cube with an independent ENVI reader (Debian's python3-spectral) and checks
its shape against lines.csv and the requested camera, and that its values vary.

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
out = os.path.join(work, "spectral-run")
shutil.rmtree(out, ignore_errors=True)  # the last run's: linefocus refuses an existing --out
shutil.rmtree(out + ".partial", ignore_errors=True)
cmd = [binary, "scan", os.path.join(source, "scenes", "lego.yaml"), "--set", "camera.pixels=200",
       "--set", "camera.bands=24", "--out", out]
subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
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
print("ok")
