#!/usr/bin/env python3
"""The paper's air bubble in water (Fig. 3): the colour-0.5 contour at t = 0, 1, 2, ... and the
bubble's centroid height, rise velocity and circularity against time.
Usage: rising_bubble_paper.py DIR [BUBBLE_PHASE]; reads DIR/diagnostics.csv, DIR/fluid.pvd and
the DIR/interface_NNNNNN.csv contours written with each output; writes DIR/rising_bubble_paper.png.
"""
import re
import sys
from pathlib import Path

from _common import DPI, fail, np, plt

if len(sys.argv) not in (2, 3):
    fail("usage: rising_bubble_paper.py DIR [BUBBLE_PHASE]")
d = Path(sys.argv[1])
gas = sys.argv[2] if len(sys.argv) == 3 else "gas"
try:
    s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
    pvd = (d / "fluid.pvd").read_text()
    params = (d / "parameters.toml").read_text()
except OSError as e:
    fail(str(e))
frames = [(float(t), int(i)) for t, i in re.findall(r'timestep="([^"]+)"[^>]*file="fluid_(\d+)\.vtp"', pvd)]
if not frames:
    fail("no outputs listed in fluid.pvd")


def domain(key):
    m = re.search(key + r"\s*=\s*\[([^\]]+)\]", params)
    return [float(v) for v in m.group(1).split(",")] if m else None


lo, hi = domain("min"), domain("max")
targets = [t for t in range(0, int(frames[-1][0] + 1e-9) + 1)]
fig = plt.figure(figsize=(5 + 2.2 * len(targets), 6.0))
gs = fig.add_gridspec(2, len(targets) + 2)
for k, t in enumerate(targets):
    ft, idx = min(frames, key=lambda f: abs(f[0] - t))
    ax = fig.add_subplot(gs[:, k])
    f = d / ("interface_%06d.csv" % idx)
    if f.exists():
        seg = np.loadtxt(f, delimiter=",", skiprows=1, ndmin=2)
        if seg.size:
            ax.plot(np.vstack([seg[:, 0], seg[:, 2]]), np.vstack([seg[:, 1], seg[:, 3]]), "b-", lw=1)
    if lo and hi:  # the lower 7/10 of the paper's 6 x 10 box: where the bubble is until t = 4
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], lo[1] + min(hi[1] - lo[1], 1.2 * (hi[0] - lo[0])))
    ax.set_aspect("equal")
    ax.set_title("t = %.3g" % ft)
    ax.tick_params(labelsize=7)
for row, (col, label) in enumerate((("centroid_y_" + gas, "centroid y"), ("velocity_y_" + gas, "rise velocity"))):
    ax = fig.add_subplot(gs[row, len(targets):])
    ax.plot(s["time"], s[col], "-")
    if row == 1:
        ax2 = ax.twinx()
        ax2.plot(s["time"], s["circularity"], "r--", lw=1)
        ax2.set_ylabel("circularity", color="r")
    ax.set_xlabel("t")
    ax.set_ylabel(label)
fig.suptitle("%s: colour-0.5 contour of the bubble" % d.name)
fig.tight_layout()
fig.savefig(d / "rising_bubble_paper.png", dpi=DPI)
