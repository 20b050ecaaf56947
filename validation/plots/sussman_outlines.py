#!/usr/bin/env python3
"""The paper's air bubble (Fig. 3, cases/rising_bubble_paper.toml) against the outlines of
Sussman, Smereka & Osher (1994) at t = 2.8, 4.0, 4.8 and 6.0, Re = 1000, Bo = 200.

The reference outlines (validation/reference/sussman1994_re1000_bo200_tNN.txt) are the digitised
right halves that Szewc's cuSPH keeps beside its plotting script, which draws them in the
paper's units (R = 1, a box 6 wide, the bubble's axis at x = 3) as
    x' = 7 x - 0.45,   y' = 7 y + dy,   dy = 0.4, 0.3, 0.25, 0.15 at t = 2.8, 4.0, 4.8, 6.0.
The shift dy changes from time to time: the script aligns each outline vertically by its own
amount, which no single start position gives. Both are reported here:
  * "as drawn": the transform above, as in the paper's Fig. 3;
  * "aligned": the vertical shift that minimises the mean distance, which measures the shape alone.
For each time: the mean and largest distance from the reference points to our colour-0.5 contour
(interface_NNNNNN.csv of the output nearest that time), in particle spacings; the bubble's top
(the highest contour point) and bottom (the lowest contour point of the right half, x >= 3) and
its width (the contour's extent in x), against the reference's (its half width doubled).
Targets (the bubbles issue): mean distance below 2 spacings up to t = 4.0, the top within 2 %
at every time, as drawn. Exit status 1 when one is missed.

Usage: sussman_outlines.py [--plot FILE] LABEL=DIR [LABEL=DIR ...]
"""
import re
import sys
from pathlib import Path

from _common import DPI, REFERENCE_DIR, fail, np, plt

TIMES = [(2.8, "28", 0.4), (4.0, "40", 0.3), (4.8, "48", 0.25), (6.0, "60", 0.15)]
AXIS_X = 3.0


def reference(tag, dy):
    a = np.loadtxt(REFERENCE_DIR / f"sussman1994_re1000_bo200_t{tag}.txt", comments="#")
    return np.column_stack([7 * a[:, 0] - 0.45, 7 * a[:, 1] + dy])


def run_outputs(d):
    try:
        pvd = (d / "fluid.pvd").read_text()
        params = (d / "parameters.toml").read_text()
    except OSError as e:
        fail(str(e))
    frames = [(float(t), int(i)) for t, i in re.findall(r'timestep="([^"]+)"[^>]*file="fluid_(\d+)\.vtp"', pvd)]
    lo = re.search(r"min\s*=\s*\[([^\]]+)\]", params)
    hi = re.search(r"max\s*=\s*\[([^\]]+)\]", params)
    res = re.search(r"resolution\s*=\s*(\d+)", params)
    if not (frames and lo and hi and res):
        fail(f"{d}: no outputs, domain or resolution")
    width = float(hi.group(1).split(",")[0]) - float(lo.group(1).split(",")[0])
    return frames, width / int(res.group(1))


def segments(d, frames, t):
    ft, idx = min(frames, key=lambda f: abs(f[0] - t))
    if abs(ft - t) > 0.03:
        fail(f"{d}: no output near t = {t} (nearest {ft})")
    seg = np.loadtxt(d / ("interface_%06d.csv" % idx), delimiter=",", skiprows=1, ndmin=2)
    if not seg.size:
        fail(f"{d}: empty contour at t = {ft}")
    return seg


def distances(points, seg):
    """Distance from each point to the nearest segment."""
    a, b = seg[:, 0:2], seg[:, 2:4]
    ab = b - a
    L2 = np.maximum((ab * ab).sum(axis=1), 1e-300)
    out = np.empty(len(points))
    for k, p in enumerate(points):
        s = np.clip(((p - a) * ab).sum(axis=1) / L2, 0, 1)
        q = a + s[:, None] * ab
        out[k] = np.sqrt(((q - p) ** 2).sum(axis=1)).min()
    return out


def main():
    args = sys.argv[1:]
    plot = None
    if len(args) >= 2 and args[0] == "--plot":
        plot, args = Path(args[1]), args[2:]
    runs = []
    for a in args:
        if "=" not in a:
            fail("usage: sussman_outlines.py [--plot FILE] LABEL=DIR ...")
        label, d = a.split("=", 1)
        runs.append((label, Path(d)))
    if not runs:
        fail("usage: sussman_outlines.py [--plot FILE] LABEL=DIR ...")
    missed = []
    if plot:
        fig, axes = plt.subplots(1, len(TIMES), figsize=(3.2 * len(TIMES), 4.6))
    print("| run | t | mean / max distance, as drawn [dx] | aligned: shift, mean / max [dx] | top (ref) | bottom (ref) | width (ref) |")
    print("|---|---|---|---|---|---|---|")
    for i, (label, d) in enumerate(runs):
        frames, dx = run_outputs(d)
        for k, (t, tag, dy) in enumerate(TIMES):
            ref = reference(tag, dy)
            seg = segments(d, frames, t)
            dist = distances(ref, seg)
            shifts = np.arange(-1.5, 1.5001, 0.01)
            means = [distances(ref + [0, s], seg).mean() for s in shifts]
            best = shifts[int(np.argmin(means))]
            dist_al = distances(ref + [0, best], seg)
            ys = np.concatenate([seg[:, 1], seg[:, 3]])
            xs = np.concatenate([seg[:, 0], seg[:, 2]])
            top, top_ref = ys.max(), ref[:, 1].max()
            right = xs >= AXIS_X - 1e-9
            bottom, bottom_ref = ys[right].min(), ref[:, 1].min()
            width, width_ref = xs.max() - xs.min(), 2 * (ref[:, 0].max() - AXIS_X)
            print(f"| {label} | {t:.1f} | {dist.mean() / dx:.2f} / {dist.max() / dx:.2f} | {best:+.2f}, "
                  f"{dist_al.mean() / dx:.2f} / {dist_al.max() / dx:.2f} | {top:.3f} ({top_ref:.3f}, {100 * (top / top_ref - 1):+.1f} %) | "
                  f"{bottom:.3f} ({bottom_ref:.3f}) | {width:.3f} ({width_ref:.3f}) |")
            if t <= 4.0 + 1e-9 and dist.mean() / dx >= 2:
                missed.append(f"{label} t = {t}: mean distance {dist.mean() / dx:.2f} dx (target < 2)")
            if abs(top / top_ref - 1) > 0.02:
                missed.append(f"{label} t = {t}: top {top:.3f} against {top_ref:.3f} ({100 * (top / top_ref - 1):+.1f} %, target 2 %)")
            if plot:
                ax = axes[k]
                ax.plot(np.vstack([seg[:, 0], seg[:, 2]]), np.vstack([seg[:, 1], seg[:, 3]]), "-", color=f"C{i}", lw=0.9)
                ax.plot([], [], "-", color=f"C{i}", label=label)
                if i == 0:
                    ax.plot(ref[:, 0], ref[:, 1], "kd", ms=3, label="Sussman et al. 1994 (as drawn)")
                ax.set_title(f"t = {t:.1f}")
                ax.set_aspect("equal")
                ax.set_xlim(1.0, 5.0)
                ax.set_ylim(1.5, 6.5)
    if plot:
        axes[0].legend(fontsize=7, loc="lower left")
        fig.suptitle("The paper's air bubble (Re = 1000, Bo = 200): colour-0.5 contour against Sussman et al. (1994)")
        fig.tight_layout()
        fig.savefig(plot, dpi=DPI)
        print(f"plot written to {plot}")
    for m in missed:
        print("MISSED", m)
    sys.exit(1 if missed else 0)


if __name__ == "__main__":
    main()
