#!/usr/bin/env python3
"""Square-to-circle droplet: pressure jump against the Laplace law, spurious currents, and the
final pressure against the distance from the drop's centre. Reads DIR/droplet_series.csv and
DIR/droplet_particles.csv (written by `sphase validate square_droplet`), writes DIR/square_droplet.png.
"""
from _common import DPI, data_dir, fail, np, plt

d = data_dir("square_droplet")
try:
    s = np.genfromtxt(d / "droplet_series.csv", delimiter=",", names=True)
    p = np.genfromtxt(d / "droplet_particles.csv", delimiter=",", names=True)
except OSError as e:
    fail(str(e))
ref = s["pressure_jump_reference"][0]
fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
ax[0].plot(s["time"], s["pressure_jump"] / ref, "o-", ms=3, label="sphase (interior means)")
ax[0].axhline(1, color="k", lw=1, label="Laplace law")
ax[0].axhspan(0.99, 1.01, color="0.85", label="1 %")
ax[0].set_ylim(0.8, 1.1)
ax[0].set_xlabel("t")
ax[0].set_ylabel(r"$\Delta p$ / Laplace jump")
ax[0].legend()
ax[0].set_title("pressure jump")
ax[1].semilogy(s["time"][1:], s["max_speed"][1:], "o-", ms=3)
ax[1].set_xlabel("t")
ax[1].set_ylabel(r"max $|u|$")
ax[1].set_title("spurious currents (max speed)")
drop = p["phase"] == 0
r = p["r"]
R = r[drop].max()  # the drop's outermost particle (for the step of the reference only)
out = p["pressure"][r > R + 0.1].mean()
ax[2].plot(r[drop], p["pressure"][drop], ".", ms=2, label="drop")
ax[2].plot(r[~drop], p["pressure"][~drop], ".", ms=2, label="ambient")
rr = np.linspace(0, r.max(), 400)
ax[2].plot(rr, np.where(rr < R, out + ref, out), "k-", lw=1, label=r"$p_\mathrm{out}$ + Laplace jump inside")
ax[2].set_xlabel("distance from the drop centre")
ax[2].set_ylabel("p")
ax[2].legend()
ax[2].set_title("pressure at t = %.3g" % s["time"][-1])
fig.tight_layout()
fig.savefig(d / "square_droplet.png", dpi=DPI)
