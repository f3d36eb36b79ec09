"""The excerpt figures of scripts/plot_run.py (excerpt.png) and scripts/plot_compare.py
(excerpts_<scene>.png): per run an overview of the band image with a bar red where the track is
out of focus and strips of its defocus and sharpness, and close-ups of edges at full resolution
(nearest neighbour, CLOSEUP_ZOOM screen pixels per image pixel) where the track is most out of
focus. A blur of 0.3 mm is 6 pixels, which a whole-scan picture scaled to a screen averages away:
only the close-ups show it."""
import math
import textwrap

import matplotlib.pyplot as plt
import numpy as np

from figure_file import save_figure
from run_data import kept_mask, number, out_of_dof_spans, png_text, subset

CLOSEUP_PX = 96     # a close-up's width in image pixels (5.3 mm at 0.055 mm)
CLOSEUP_ZOOM = 3    # screen pixels per image pixel across the line in a close-up
EXCERPT_DPI = 100
OUT_COLOUR = "#d62728"
IN_COLOUR = "#2ca02c"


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


def window_candidates(panels, lo, hi):
    """Every square window (a quarter of its length apart) scored for each panel by how far out of
    focus the panel's track is there (capped at 4 DOF: past that every edge is a smear), the share
    of the window's lines out of focus, and the contrast the sharpest panel shows over those lines
    (its 3rd-97th percentile range, which blur does not shrink as it does gradients). Windows hold
    the track's column, where the defocus is known."""
    pixels = panels[0]["image"].shape[1]
    w = min(CLOSEUP_PX, pixels)
    length_mm = w * panels[0]["gsd"]
    track = pixels // 2
    columns = sorted({min(max(track - w + w // 8 + k * (w // 8), 0), pixels - w)
                      for k in range(7)})
    x_all = np.concatenate([p["lines"]["x_mm"] for p in panels])
    x_min, x_max = float(np.min(x_all)), float(np.max(x_all))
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
            if share < 0.25:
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
    return candidates, length_mm, w


def choose_windows(panels, count, lo, hi, reference_in_focus):
    """Close-up windows [(x0, x1, c0, c1)] shared by all panels (window_candidates). The panels
    take turns, the one with the highest score first, each choosing its best window apart from
    those chosen; with reference_in_focus the last window is the best one in focus."""
    candidates, length_mm, w = window_candidates(panels, lo, hi)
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
                mine = [c for c in candidates if c["scores"][i][0] > 0 and free(c, apart)]
                if mine and len(chosen) < wanted:
                    c = max(mine, key=lambda c: c["scores"][i][0])
                    chosen.append(dict(c, c0=c["scores"][i][1]))
                    progress = True
    # Nothing out of focus (or not enough): the edges with the most contrast.
    for c in sorted(candidates, key=lambda c: -c["whole"][0]):
        if len(chosen) < wanted and free(c, length_mm):
            chosen.append(dict(c, c0=c["whole"][1]))
    if reference_in_focus:
        sharp = [c for c in candidates if c["best"] <= panels[0]["dof"] / 2 and
                 c["whole"][0] >= 0.25 and free(c, length_mm)]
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


def layout(panels, windows):
    """Sizes in inches: a close-up is CLOSEUP_ZOOM screen pixels per image pixel wide at
    EXCERPT_DPI; an overview keeps the scan's proportions where it can."""
    single = len(panels) == 1
    crop_mm = centre_half(panels[0]["image"])[0].shape[1] * panels[0]["gsd"]
    length_mm = max(float(np.ptp(p["lines"]["x_mm"])) for p in panels)
    close_in = min(CLOSEUP_PX, panels[0]["image"].shape[1]) * CLOSEUP_ZOOM / EXCERPT_DPI
    L = {"single": single, "close_in": close_in, "cell_h": 0.32 + close_in + 0.38,
         "bar_w": 0.24, "strip_w": 0.62, "gap": 0.07, "col_gap": 0.6, "left": 0.8,
         "sharpness": any(np.any(p["lines"].get("sharpness_in_focus", np.zeros(1)) > 0)
                          for p in panels)}
    strips_w = L["bar_w"] + L["strip_w"] + 2 * L["gap"]
    if L["sharpness"]:
        strips_w += L["strip_w"] + L["gap"]
    if single:
        L["over_h"] = max(len(windows) * L["cell_h"] - 0.55, 6.0)
        over_w = min(max(L["over_h"] * crop_mm / max(length_mm, 1e-6), 2.6), 6.0)
    else:
        over_w = max(close_in + 0.2 - strips_w, 2.2)
        L["over_h"] = min(max(over_w * length_mm / crop_mm, 3.5), 7.0)
    L["col_w"] = strips_w + over_w
    L["fig_w"] = L["left"] + 0.4 + len(panels) * L["col_w"] + (len(panels) - 1) * L["col_gap"]
    if single:
        L["fig_w"] += 0.7 + close_in
    return L


def legend_text(panels, windows, L):
    return ("Top%s: the centre half of the line, downscaled, boxes A-%s the close-ups; beside it "
            "a bar red where the track is out of focus, the track's |defocus| (dashed: the DOF, "
            "\u00b1%.1f mm)%s. Close-ups: full resolution, %d screen pixels per image pixel "
            "across (nearest neighbour, nothing averaged), taller blocks where lines lie further "
            "apart. One grey scale for all (1-99 %%): %s." %
            (" left" if L["single"] else "", "ABCDEF"[max(len(windows) - 1, 0)],
             panels[0]["dof"],
             " and the line's sharpness over the same line rendered in focus (1 = as sharp; "
             "blue: 9-line median)" if L["sharpness"] else "", CLOSEUP_ZOOM, panels[0]["what"]))


def draw_panel(fig, axes, i, p, windows, L, lo, hi):
    """One panel's column: the bar, the strips and the overview at the top, its close-ups below
    (or, for a single panel, beside)."""
    x_in, top, over_h = L["left"] + i * (L["col_w"] + L["col_gap"]), L["top"], L["over_h"]
    bar = axes(x_in, top, L["bar_w"], over_h)
    draw_focus_bar(bar, p)
    bar.set_ylabel("scan position x (mm), scan downwards" if i == 0 else "", fontsize=8)
    bar.tick_params(labelsize=7, labelleft=(i == 0))
    cx = x_in + L["bar_w"] + L["gap"]
    draw_defocus_strip(axes(cx, top, L["strip_w"], over_h), p)
    cx += L["strip_w"] + L["gap"]
    if L["sharpness"]:
        draw_sharpness_strip(axes(cx, top, L["strip_w"], over_h), p)
        cx += L["strip_w"] + L["gap"]
    draw_overview(axes(cx, top, x_in + L["col_w"] - cx, over_h), p, lo, hi, windows)
    figures = p.get("figures")
    head = p["label"] + ("  \u2014  " + figures.in_focus_text() if figures else "")
    fig.text((x_in + L["col_w"] / 2) / L["fig_w"], 1 - L["head_top"] / L["fig_h"], head,
             ha="center", va="top", fontsize=9, fontweight="bold")
    close_in = L["close_in"]
    for k, window in enumerate(windows):
        if L["single"]:
            cx0, cy = x_in + L["col_w"] + 0.7, top + k * L["cell_h"] + 0.32
        else:
            cx0 = x_in + (L["col_w"] - close_in) / 2
            cy = top + over_h + 0.6 + k * L["cell_h"] + 0.32
        cax = axes(cx0, cy, close_in, close_in)
        draw_closeup(cax, p, window, lo, hi, "ABCDEF"[k])
        if i == 0:
            cax.set_ylabel("x (mm)", fontsize=8, labelpad=1)


def excerpt_figure(panels, title, out, closeups, reference_in_focus):
    """Overviews side by side (one column per panel) with their strips, and close-ups: below each
    overview, or beside it when there is one panel. Laid out in inches (layout), so that a
    close-up shows CLOSEUP_ZOOM screen pixels per image pixel across the line (more along it
    where the lines lie further apart than a pixel)."""
    lo, hi = joint_stretch(panels)
    windows = choose_windows(panels, closeups, lo, hi, reference_in_focus)
    L = layout(panels, windows)
    legend = legend_text(panels, windows, L)
    legend_lines = textwrap.wrap(legend, width=max(int((L["fig_w"] - 1.0) * 15), 40))
    L["head_top"] = 0.5 + 0.14 * len(legend_lines) + 0.15
    L["top"] = L["head_top"] + 0.45
    rows_h = len(windows) * L["cell_h"]
    below = L["over_h"] + 0.6 + (0.0 if L["single"] else rows_h)
    L["fig_h"] = L["top"] + max(below, rows_h if L["single"] else 0.0) + 0.3
    fig_w, fig_h = L["fig_w"], L["fig_h"]
    fig = plt.figure(figsize=(fig_w, fig_h))

    def axes(x_in, y_top_in, w_in, h_in):
        return fig.add_axes([x_in / fig_w, 1 - (y_top_in + h_in) / fig_h, w_in / fig_w,
                             h_in / fig_h])

    fig.text(0.5, 1 - 0.15 / fig_h, title, ha="center", va="top", fontsize=11)
    fig.text(0.5 / fig_w, 1 - 0.5 / fig_h, "\n".join(legend_lines), fontsize=7.5, color="0.25",
             va="top", linespacing=1.25)
    for i, p in enumerate(panels):
        draw_panel(fig, axes, i, p, windows, L, lo, hi)
    save_figure(fig, out, dpi=EXCERPT_DPI, metadata=png_text(title, legend))
    plt.close(fig)
    return title
