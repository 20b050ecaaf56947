#!/usr/bin/env python3
"""Hysing et al. (2009) test case 1 at several particle spacings: the three time series and the
final shapes against the MooNMD reference in one figure, and a table of the benchmark quantities
with their errors and the observed order of convergence between successive spacings,
p = log(|e_coarse| / |e_fine|) / log(dx_coarse / dx_fine).
Usage: hysing_case1_convergence.py OUT.png DIR1 DIR2 ... (each DIR a `sphase validate
hysing_case1` output, coarse to fine; the spacing and the smoothing length's ratio h/dx are read
from DIR/parameters.toml).
"""
import re
import sys

from _common import DPI, fail, np
from _hysing import figure, load_reference
from pathlib import Path

if len(sys.argv) < 3:
    fail("usage: hysing_case1_convergence.py OUT.png DIR1 [DIR2 ...]")
out = Path(sys.argv[1])
dirs = [Path(a) for a in sys.argv[2:]]
ref, _ = load_reference()


def resolution(d):
    """(particles across x, h/dx) of a run."""
    text = (d / "parameters.toml").read_text()
    m = re.search(r"^\s*resolution\s*=\s*([0-9]+)", text, re.M)
    r = re.search(r"^\s*smoothing_length_ratio\s*=\s*([0-9.eE+-]+)", text, re.M)
    if not m or not r:
        fail(f"no particles.resolution or particles.smoothing_length_ratio in {d / 'parameters.toml'}")
    return int(m.group(1)), float(r.group(1))


def quantities(t, c, y, v):
    """min circularity and its time (after t = 0.05), max rise velocity and its time, centroid y at the end."""
    sel = t >= 0.05
    ic = np.argmin(np.where(sel, c, np.inf))
    iv = np.argmax(v)
    return {"min circularity": c[ic], "t(min circularity)": t[ic], "max rise velocity": v[iv],
            "t(max rise velocity)": t[iv], "centroid y at t = 3": y[-1]}


def moving_average(t, v, width=0.1):
    return np.array([v[np.abs(t - tk) <= width / 2 + 1e-9].mean() for tk in t])


ref_q = quantities(ref[:, 0], ref[:, 2], ref[:, 3], ref[:, 4])
runs = []
for d in dirs:
    try:
        s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
    except OSError as e:
        fail(str(e))
    n, ratio = resolution(d)
    q = quantities(s["time"], s["circularity"], s["centroid_y_gas"], s["velocity_y_gas"])
    va = moving_average(s["time"], s["velocity_y_gas"])
    q["max rise velocity, 0.1-average"] = va.max()
    runs.append((n, d, s, q, ratio))
ref_q["max rise velocity, 0.1-average"] = ref_q["max rise velocity"]

print("| quantity | reference | " + " | ".join(f"1/{n} (h = {r:.3g} dx)" for n, _, _, _, r in runs) + " | observed order |")
print("|---|---|" + "---|" * len(runs) + "---|")
for key, rv in ref_q.items():
    errs = [(q[key] - rv) / rv for _, _, _, q, _ in runs]
    cells = [f"{q[key]:.4f} ({100 * e:+.1f} %)" for (_, _, _, q, _), e in zip(runs, errs)]
    orders = []
    for (n0, *_), (n1, *_), e0, e1 in zip(runs, runs[1:], errs, errs[1:]):
        orders.append(f"{np.log(abs(e0) / abs(e1)) / np.log(n1 / n0):.2f}" if e0 != 0 and e1 != 0 else "-")
    print(f"| {key} | {rv:.4f} | " + " | ".join(cells) + " | " + ", ".join(orders) + " |")

fig = figure([(f"sphase, dx = 1/{n}, h = {r:.3g} dx", d, s) for n, d, s, _, r in runs], "gas",
             "Hysing test case 1: convergence with the particle spacing")
fig.savefig(out, dpi=DPI)
print(f"written {out}")
