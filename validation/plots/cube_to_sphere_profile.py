#!/usr/bin/env python3
"""Cube-to-sphere droplet: the pressure jump against time (from diagnostics.csv) and the pressure
through the drop's centre at the last output (fluid_*.vtp) against the Laplace jump 2σ/R, with
the jump measured from the particles (mean inside r < R − 2h minus mean outside r > R + 2h).
Usage: cube_to_sphere_profile.py DIR OUT_PREFIX [SIGMA A H_OVER_DX]  (defaults 1, 0.6, 2; the
drop is phase 0). Writes OUT_PREFIX.png (jump vs t) and OUT_PREFIX_profile.png.
"""
import glob
import re
import sys
from pathlib import Path

from _common import DPI, drop_jump, fail, np, plt

if len(sys.argv) not in (3, 6):
    fail("usage: cube_to_sphere_profile.py DIR OUT_PREFIX [SIGMA A H_OVER_DX]")
d = Path(sys.argv[1])
out = sys.argv[2]
sigma, a, h_over_dx = (float(v) for v in sys.argv[3:6]) if len(sys.argv) == 6 else (1.0, 0.6, 2.0)
R = a * (3 / (4 * np.pi)) ** (1 / 3)
dp_ref = 2 * sigma / R
s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
files = sorted(glob.glob(str(d / "fluid_*.vtp")))
if not files:
    fail(f"no fluid_*.vtp in {d}")
m = re.search(r"^\s*resolution\s*=\s*([0-9]+)", (d / "parameters.toml").read_text(), re.M)
n = int(m.group(1)) if m else fail("no particles.resolution in parameters.toml")
dx, h = 1.0 / n, h_over_dx / n
x, p, c, p_in, p_out = drop_jump(files[-1], R, h)
t_last = s["time"][-1]
print(f"{files[-1]} (t = {t_last:.4g}): inside {p_in:.5g}, outside {p_out:.5g}, jump {p_in - p_out:.5g} "
      f"against 2 sigma/R = {dp_ref:.5g} ({100 * ((p_in - p_out) / dp_ref - 1):+.2f} %)")
sel = (np.abs(x[:, 1] - c[1]) < dx) & (np.abs(x[:, 2] - c[2]) < dx)
xs, ps = x[sel, 0] - c[0], p[sel]
o = np.argsort(xs)
fig, ax = plt.subplots(figsize=(7, 4.2))
ax.plot(xs[o], ps[o], ".", ms=3, label=f"sphase, particles within dx of the line through the centre (t = {t_last:.3g})")
ax.plot([-0.5, -R, -R, R, R, 0.5], [p_out, p_out, p_out + dp_ref, p_out + dp_ref, p_out, p_out], "k--",
        label="Laplace jump 2σ/R above the outside mean")
ax.set_xlabel("x − x_c")
ax.set_ylabel("p")
ax.legend(fontsize=8)
ax.set_title(f"cube-to-sphere {n}³: pressure through the centre")
fig.tight_layout()
fig.savefig(out + "_profile.png", dpi=DPI)
fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
ax[0].plot(s["time"], s["pressure_jump"], label="sphase (diagnostics.csv)")
ax[0].axhline(dp_ref, color="k", ls="--", label="2σ/R")
ax[0].set_ylabel("pressure jump")
ax[0].legend()
ax[1].plot(s["time"], s["max_speed"])
ax[1].set_ylabel("max |u|")
ax[1].set_xlabel("t")
ax[0].set_title(f"cube-to-sphere {n}³")
fig.tight_layout()
fig.savefig(out + ".png", dpi=DPI)
