#!/usr/bin/python3
"""The titles of scripts/plot_run.py's figures give the figures of the run's metrics.yaml: on a
pause-and-adjust run, whose paused lines (X standing or backing up) metrics.yaml leaves out, and
which the titles once counted (63.5 % where metrics.yaml said 99.4 %). And an oracle-lookahead
run is named so, not "oracle".

usage: check_plot_titles.py LINEFOCUS_BINARY SOURCE_DIR WORK_DIR
Reads the titles from the PNGs' text chunks (plot_run.py writes them there as "Title").
Exit 77 (skipped) when matplotlib or numpy is missing.
"""
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
except ImportError:
    print("check_plot_titles.py: no matplotlib/numpy, skipped")
    sys.exit(77)


def png_text(path):
    """keyword -> text of a PNG's tEXt, zTXt and iTXt chunks."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    out, at = {}, 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"tEXt":
            key, _, text = body.partition(b"\0")
            out[key.decode("latin-1")] = text.decode("latin-1")
        elif kind == b"zTXt":
            key, _, rest = body.partition(b"\0")
            out[key.decode("latin-1")] = zlib.decompress(rest[1:]).decode("latin-1")
        elif kind == b"iTXt":
            key, _, rest = body.partition(b"\0")
            compressed, rest = rest[0], rest[2:]
            _, _, rest = rest.partition(b"\0")  # language tag
            _, _, text = rest.partition(b"\0")  # translated keyword
            out[key.decode("latin-1")] = (zlib.decompress(text) if compressed else text).decode()
        elif kind == b"IEND":
            break
    return out


def metrics(folder):
    out = {}
    with open(os.path.join(folder, "metrics.yaml")) as f:
        for line in f:
            key, _, value = line.partition(":")
            out[key.strip()] = float(value)
    return out


def all_lines_figures(folder):
    """In-DOF share and RMS over every line of lines.csv, paused ones included: what the titles
    said before they read metrics.yaml."""
    with open(os.path.join(folder, "lines.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [r.strip().split(",") for r in f if r.strip()]
    col = {name: i for i, name in enumerate(header)}
    in_dof = [float(r[col["in_dof"]]) for r in rows]
    d = [float(r[col["surface_mm"]]) - float(r[col["z_focal_mm"]]) for r in rows]
    return 100.0 * sum(in_dof) / len(in_dof), math.sqrt(sum(v * v for v in d) / len(d))


def scan(binary, source, work, name, controller):
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)
    shutil.rmtree(out + ".partial", ignore_errors=True)
    env = dict(os.environ, LINEFOCUS_PYTHON=sys.executable)
    r = subprocess.run([binary, "scan", os.path.join(source, "scenes", "lego.yaml"),
                        "--controller", controller, "--no-cube", "--out", out, "--plots"],
                       capture_output=True, text=True, env=env)
    if r.returncode != 0:
        print("FAILED: scan %s\n%s\n%s" % (controller, r.stdout, r.stderr))
        sys.exit(1)
    return out


def fail(text):
    print("FAILED: " + text)
    sys.exit(1)


def main(binary, source, work):
    os.makedirs(work, exist_ok=True)
    run = scan(binary, source, work, "pause", "pause-and-adjust")
    m = metrics(run)
    if m["paused_lines"] <= 0:
        fail("the pause-and-adjust run paused no line: nothing tells the two figures apart")
    in_focus = "%.1f %% of the track in focus" % (100.0 * m["in_dof_track"])
    defocus = "RMS %.3f mm, max %.3f mm on the track" % (m["rms_defocus_mm"], m["max_defocus_mm"])
    old_in, old_rms = all_lines_figures(run)
    if "%.1f" % old_in == "%.1f" % (100.0 * m["in_dof_track"]):
        fail("counting the paused lines gives the same %.1f %%: the run does not test the titles"
             % old_in)
    track = png_text(os.path.join(run, "track.png")).get("Title", "")
    defocus_title = png_text(os.path.join(run, "defocus.png")).get("Title", "")
    print("metrics.yaml: in_dof_track %s, rms_defocus_mm %s, max_defocus_mm %s, %d paused lines"
          % (m["in_dof_track"], m["rms_defocus_mm"], m["max_defocus_mm"], m["paused_lines"]))
    print("all lines:    %.1f %%, RMS %.3f mm" % (old_in, old_rms))
    print("track.png:    " + track)
    print("defocus.png:  " + defocus_title)
    if in_focus not in track:
        fail("track.png's title does not say '%s'" % in_focus)
    if defocus not in defocus_title:
        fail("defocus.png's title does not say '%s'" % defocus)
    if "pause-and-adjust" not in track:
        fail("track.png's title does not name the controller")

    look = scan(binary, source, work, "lookahead", "oracle-lookahead")
    for name in ("track.png", "defocus.png"):
        title = png_text(os.path.join(look, name)).get("Title", "")
        print("%s of oracle-lookahead: %s" % (name, title))
        if "oracle-lookahead" not in title:
            fail("%s of an oracle-lookahead run is not titled with its name" % name)
    print("check_plot_titles.py: the titles give metrics.yaml's figures and the controller's name")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__.strip())
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
