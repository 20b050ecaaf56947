#!/usr/bin/env python3
"""Hysing et al. (2009) test case 2 (density ratio 1000): circularity, centroid height and rise
velocity of the bubble against the MooNMD reference, and the bubble's colour-0.5 contour at
t = 1, 2, 3. The rise velocity is the centroid's centred difference over the tank's acoustic
period 2 L/c (as `sphase validate hysing_case2` checks it, the reference's centroid through the
same window, dashed), and over 0.1 (thin); the gas particles' mean velocity, which also carries
the bubble's breathing, is drawn thin and grey.

Usage: hysing_case2.py DIR [BUBBLE_PHASE]            -> DIR/hysing_case2.png
       hysing_case2.py --out FILE LABEL=DIR ...       (several runs in one figure; phase "gas")
"""
import sys
from pathlib import Path

from _common import DPI, REFERENCE_DIR, fail, np, plt


def rise_velocity(t, yc, half=0.05):
    m = (t - half >= t[0] - 1e-12) & (t + half <= t[-1] + 1e-12)
    return t[m], (np.interp(t[m] + half, t, yc) - np.interp(t[m] - half, t, yc)) / (2 * half)


def acoustic_period(d):
    """2 L / c of the run in d (its parameters.toml): the tank's lowest acoustic mode."""
    import tomllib
    try:
        p = tomllib.loads((d / "parameters.toml").read_text())
        g = p["body_force"]["gravity"]
        axis = max(range(len(g)), key=lambda k: abs(g[k]))
        return 2 * (p["domain"]["max"][axis] - p["domain"]["min"][axis]) / p["eos"]["sound_speed"]
    except (OSError, KeyError, ValueError):
        return None


def contour_at(d, time):
    """Segments of the interface_*.csv written nearest to `time` (from fluid.pvd's times)."""
    import re
    pvd = d / "fluid.pvd"
    if not pvd.is_file():
        return None
    steps = [(float(a), b) for a, b in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read_text())]
    if not steps:
        return None
    tt, f = min(steps, key=lambda p: abs(p[0] - time))
    if abs(tt - time) > 0.03:
        return None
    c = d / f.replace("fluid_", "interface_").replace(".vtp", ".csv")
    if not c.is_file():
        return None
    return np.atleast_2d(np.genfromtxt(c, delimiter=",", skip_header=1))


def main():
    args = sys.argv[1:]
    if len(args) >= 3 and args[0] == "--out":
        out = Path(args[1])
        runs = []
        for a in args[2:]:
            if "=" not in a:
                fail(f"expected LABEL=DIR, got {a}")
            label, d = a.split("=", 1)
            runs.append((label, Path(d)))
        gas = "gas"
    elif len(args) in (1, 2):
        d = Path(args[0])
        runs = [("sphase", d)]
        gas = args[1] if len(args) == 2 else "gas"
        out = d / "hysing_case2.png"
    else:
        fail("usage: hysing_case2.py DIR [BUBBLE_PHASE] | --out FILE LABEL=DIR ...")
    try:
        ref = np.loadtxt(REFERENCE_DIR / "hysing2009_case2_moonmd_l4.txt")
    except OSError as e:
        fail(str(e))
    fig, ax = plt.subplots(1, 4, figsize=(19, 4.4), gridspec_kw={"width_ratios": [1, 1, 1, 0.8]})
    ax[0].plot(ref[:, 0], ref[:, 2], "k-", lw=1.3, label="Hysing et al. 2009 (MooNMD)")
    ax[1].plot(ref[:, 0], ref[:, 3], "k-", lw=1.3, label="Hysing et al. 2009 (MooNMD)")
    ax[2].plot(ref[:, 0], ref[:, 4], "k-", lw=1.3, label="Hysing et al. 2009 (MooNMD)")
    for i, (label, d) in enumerate(runs):
        try:
            s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
        except OSError as e:
            fail(str(e))
        t, yc = s["time"], s["centroid_y_" + gas]
        ax[0].plot(t, s["circularity"], "-", color=f"C{i}", lw=0.9, label=label)
        ax[1].plot(t, yc, "-", color=f"C{i}", lw=0.9, label=label)
        if len(runs) == 1:
            ax[2].plot(t, s["velocity_y_" + gas], "-", color="0.75", lw=0.5, label="gas particles' mean velocity")
        tv, vc = rise_velocity(t, yc)
        ax[2].plot(tv, vc, "-", color=f"C{i}", lw=0.5, label=label + ": d y_c/dt over 0.1")
        period = acoustic_period(d)
        if period:
            tv, vc = rise_velocity(t, yc, period / 2)
            ax[2].plot(tv, vc, "-", color=f"C{i}", lw=1.4, label=label + f": over 2 L/c = {period:.3g}")
            if i == 0:
                tr, vr = rise_velocity(ref[:, 0], ref[:, 3], period / 2)
                ax[2].plot(tr, vr, "k--", lw=1.0, label=f"reference over {period:.3g}")
        for j, time in enumerate((1.0, 2.0, 3.0)):
            c = contour_at(d, time)
            if c is None:
                continue
            for k, row in enumerate(c):
                ax[3].plot([row[0], row[2]], [row[1], row[3]], "-", color=f"C{i}", lw=0.9,
                           label=(label if (j == 0 and k == 0) else None))
    for a, yl in zip(ax[:3], ("circularity", "centroid y", "rise velocity")):
        a.set_xlabel("t")
        a.set_ylabel(yl)
        a.legend(fontsize=8)
    ax[2].set_ylim(0, 0.4)
    ax[3].set_aspect("equal")
    ax[3].set_xlim(0, 1)
    ax[3].set_ylim(0.3, 1.5)
    ax[3].set_title("colour-0.5 contour at t = 1, 2, 3")
    ax[3].legend(fontsize=8)
    fig.suptitle("Hysing test case 2 (density ratio 1000)")
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)


if __name__ == "__main__":
    main()
