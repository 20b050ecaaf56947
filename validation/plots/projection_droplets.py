#!/usr/bin/env python3
"""The square droplet (2-D) or the cube-to-sphere droplet (3-D) under several incompressibility
treatments side by side: the pressure through the drop's centre at each run's last output
(fluid_*.vtp) against the Laplace jump, and the drop's volume (Σ V of its particles, column
volume_drop of diagnostics.csv) and pressure jump against time.
Usage: projection_droplets.py DIM OUT_PREFIX LABEL=DIR [LABEL=DIR ...]
The drop is phase 0 of a box of side 1 with σ = 1 and side a = 0.3 (2-D) or 0.6 (3-D), as in
cases/square_droplet.toml and cases/cube_to_sphere.toml: R = a/√π (2-D, jump σ/R) or
a (3/(4π))^(1/3) (3-D, jump 2σ/R). The particles within 0.75 dx (2-D) or dx (3-D, in both other
coordinates) of the line through the drop's centroid along x are plotted (the centroid of a
drop on the lattice lies half-way between two rows: 0.75 dx takes both). For each run it prints
the jump measured from the particles of the last output (mean inside r < R − 2h minus mean outside
r > R + 2h, h from parameters.toml), the drop volume's change from t = 0, and the largest speed.
Writes OUT_PREFIX_profile.png and OUT_PREFIX_volume.png.
"""
import glob
import re
import sys
from pathlib import Path

from _common import DPI, drop_jump, fail, np, plt

if len(sys.argv) < 4 or sys.argv[1] not in ("2", "3"):
    fail("usage: projection_droplets.py DIM OUT_PREFIX LABEL=DIR [LABEL=DIR ...]")
dim = int(sys.argv[1])
out = sys.argv[2]
runs = []
for arg in sys.argv[3:]:
    if "=" not in arg:
        fail(f"'{arg}' is not LABEL=DIR")
    label, d = arg.split("=", 1)
    runs.append((label, Path(d)))
sigma = 1.0
a = 0.3 if dim == 2 else 0.6
R = a / np.sqrt(np.pi) if dim == 2 else a * (3 / (4 * np.pi)) ** (1 / 3)
dp_ref = sigma / R if dim == 2 else 2 * sigma / R


def number(text, key):
    m = re.search(rf"^\s*{key}\s*=\s*([0-9.eE+-]+)", text, re.M)
    return float(m.group(1)) if m else fail(f"no {key} in parameters.toml")


fig_p, ax_p = plt.subplots(figsize=(7.5, 4.5))
fig_v, ax_v = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
p_out_first = None
for k, (label, d) in enumerate(runs):
    params = (d / "parameters.toml").read_text() if (d / "parameters.toml").is_file() else fail(f"no {d}/parameters.toml")
    n = int(number(params, "resolution"))
    dx = 1.0 / n
    h = number(params, "smoothing_length_ratio") * dx
    files = sorted(glob.glob(str(d / "fluid_*.vtp")))
    if not files:
        fail(f"no fluid_*.vtp in {d}")
    x, p, c, p_in, p_out = drop_jump(files[-1], R, h, dim)
    s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
    vol = s["volume_drop"] / s["volume_drop"][0] - 1
    print(f"{label}: {files[-1]} (t = {s['time'][-1]:.4g}): jump {p_in - p_out:.5g} against {dp_ref:.5g} "
          f"({100 * ((p_in - p_out) / dp_ref - 1):+.2f} %), drop volume {100 * vol[-1]:+.3f} %, "
          f"max |u| {s['max_speed'][-1]:.3g}")
    # Each run's profile with its outside mean at 0, so that the levels of the schemes compare.
    sel = np.all(np.abs(x[:, 1:] - c[1:]) < (0.75 * dx if dim == 2 else dx), axis=1)
    xs, ps = x[sel, 0] - c[0], p[sel] - p_out
    o = np.argsort(xs)
    ax_p.plot(xs[o], ps[o], ".-", ms=3, lw=0.6, label=f"{label} ({100 * ((p_in - p_out) / dp_ref - 1):+.1f} %)")
    ax_v[0].plot(s["time"], s["pressure_jump"], lw=0.8, label=label)
    ax_v[1].plot(s["time"], 100 * vol, lw=0.8, label=label)
ax_p.plot([-0.5, -R, -R, R, R, 0.5], [0, 0, dp_ref, dp_ref, 0, 0], "k--", label="Laplace jump")
ax_p.set_xlabel("x − x_c")
ax_p.set_ylabel("p − (mean outside)")
ax_p.legend(fontsize=7)
what = f"square droplet {n}×{n}" if dim == 2 else f"cube-to-sphere {n}³"
ax_p.set_title(f"{what}: pressure through the centre at the last output")
fig_p.tight_layout()
fig_p.savefig(out + "_profile.png", dpi=DPI)
ax_v[0].axhline(dp_ref, color="k", ls="--", lw=0.8, label="Laplace jump")
ax_v[0].set_ylabel("pressure jump (diagnostics.csv)")
ax_v[0].legend(fontsize=7)
ax_v[1].set_ylabel("drop volume change [%]")
ax_v[1].set_xlabel("t")
ax_v[0].set_title(what)
fig_v.tight_layout()
fig_v.savefig(out + "_volume.png", dpi=DPI)
