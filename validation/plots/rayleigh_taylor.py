#!/usr/bin/env -S /usr/bin/python3
"""Rayleigh-Taylor instability: particles, our colour-0.5 contour and the
Grenier et al. (2009) interface at t = 1, 3, 5.

usage: rayleigh_taylor.py DIR  -> DIR/rayleigh_taylor.png
  DIR/particles_t{1,3,5}.csv  x,y,phase   (required; 0 = light lower, 1 = heavy upper)
  DIR/contour_t{1,3,5}.csv    x0,y0,x1,y1 (optional; contour segments)
  DIR/metrics.csv             time,mean_distance_dx,max_distance_dx (optional)
  validation/reference/grenier2009_rt_interface_t{1,3,5}.csv  x,y (no header)
"""
import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

from _common import REFERENCE_DIR, data_dir, plt, read_table, save, warn

NAME = "rayleigh_taylor"
TIMES = (1, 3, 5)
PHASE_COLOURS = {0: "#8fbfe0", 1: "#f6b26b"}  # light tones: lines stay visible


def load_reference(t):
    """Grenier interface at time t as (x, y) or None.

    The stored data cover the whole width x in [0, 1], so nothing is mirrored.
    (The case's perturbation 1 - 0.15 sin(2 pi x) is not mirror-symmetric about
    x = 0.5, so a half-width reference could not simply be mirrored.)
    """
    path = REFERENCE_DIR / f"grenier2009_rt_interface_t{t}.csv"
    if not path.is_file():
        warn(f"reference {path} not found")
        return None
    xy = np.genfromtxt(path, delimiter=",", usecols=(0, 1))
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if xy[:, 0].max() <= 0.5 + 1e-6:
        warn(f"{path.name} covers only x <= 0.5; plotted as is")
    return xy[:, 0], xy[:, 1]


def main():
    d = data_dir(NAME)
    parts = {t: read_table(d / f"particles_t{t}.csv", ("x", "y", "phase")) for t in TIMES}
    metrics = read_table(d / "metrics.csv", ("time", "mean_distance_dx", "max_distance_dx"),
                         optional=True)

    fig, axes = plt.subplots(1, len(TIMES), figsize=(11, 7.5), sharey=True)
    any_contour = any_ref = False
    for ax, t in zip(axes, TIMES):
        p = parts[t]
        # marker area ~ 30% of the panel area (~140 x 280 pt) per particle
        size = float(np.clip(0.3 * 140 * 280 / max(len(p["x"]), 1), 0.05, 6.0))
        for ph, col in PHASE_COLOURS.items():
            m = np.rint(p["phase"]) == ph
            ax.scatter(p["x"][m], p["y"][m], s=size, c=col, linewidths=0, rasterized=True)
        c = read_table(d / f"contour_t{t}.csv", ("x0", "y0", "x1", "y1"), optional=True)
        if c is not None and len(c["x0"]):
            segs = np.stack([np.column_stack([c["x0"], c["y0"]]),
                             np.column_stack([c["x1"], c["y1"]])], axis=1)
            ax.add_collection(LineCollection(segs, colors="red", linewidths=1.2, zorder=3))
            any_contour = True
        ref = load_reference(t)
        if ref is not None:
            ax.plot(ref[0], ref[1], "k.", ms=2.5, zorder=4)
            any_ref = True
        title = f"t = {t}"
        if metrics is not None and len(metrics["time"]):
            i = int(np.argmin(np.abs(metrics["time"] - t)))
            if abs(metrics["time"][i] - t) < 0.05:
                title += (f"\nmean dist {metrics['mean_distance_dx'][i]:.2f} dx, "
                          f"max {metrics['max_distance_dx'][i]:.2f} dx")
        ax.set_title(title, fontsize=10)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 2)
        ax.set_aspect("equal")
        ax.set_xticks([0, 0.25, 0.5, 0.75, 1.0], ["0", "", "0.5", "", "1"])
        ax.set_xlabel("x")
    axes[0].set_ylabel("y")

    handles = [Line2D([], [], ls="", marker="o", ms=4, color=PHASE_COLOURS[0],
                      label="light fluid (phase 0)"),
               Line2D([], [], ls="", marker="o", ms=4, color=PHASE_COLOURS[1],
                      label="heavy fluid (phase 1)")]
    if any_contour:
        handles.append(Line2D([], [], color="red", label="sphase colour = 0.5 contour"))
    if any_ref:
        handles.append(Line2D([], [], ls="", marker=".", color="k",
                              label="Grenier et al. 2009 (level set)"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    fig.suptitle("Rayleigh-Taylor instability (density ratio 1.8, Re = 420)")
    fig.subplots_adjust(bottom=0.1, wspace=0.08)
    save(fig, d, NAME)


if __name__ == "__main__":
    main()
