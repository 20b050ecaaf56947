#!/usr/bin/env -S /usr/bin/python3
"""Differentially heated cavity: local Nusselt number along the cold wall with the de Vahl Davis
(1983) extrema, and the temperature and velocity fields.

usage: heated_cavity.py DIR  -> DIR/heated_cavity.png
  DIR/nusselt_cold_wall.csv  y,nu_cold,nu_hot_mirrored[,nu_cold_by_wall_particle]
  DIR/fields.csv             x,y,u,v,T (particles)
  DIR/cavity_meta.csv        key,value with title (optional)
"""
from _common import data_dir, plt, read_meta, read_table, save

NAME = "heated_cavity"


def main():
    d = data_dir(NAME)
    nu = read_table(d / "nusselt_cold_wall.csv", ("y", "nu_cold", "nu_hot_mirrored"))
    fl = read_table(d / "fields.csv", ("x", "y", "u", "v", "T"))
    meta = read_meta(d / "cavity_meta.csv")
    fig, ax = plt.subplots(1, 4, figsize=(18, 4.4))
    a = ax[0]
    a.plot(nu["nu_cold"], nu["y"], "o-", ms=3, label="sphase, cold wall")
    a.plot(nu["nu_hot_mirrored"], nu["y"], "x", ms=3, color="C2", label="sphase, hot wall at 1 - y")
    if "nu_cold_by_wall_particle" in nu:
        a.plot(nu["nu_cold_by_wall_particle"], nu["y"], ":", lw=1, color="C3",
               label="cold wall, heat binned at each wall particle")
    a.plot([7.717], [1 - 0.081], "s", color="k", ms=7, label="de Vahl Davis Nu max (7.717)")
    a.plot([0.729], [0.0], "D", color="k", ms=6, label="de Vahl Davis Nu min (0.729)")
    a.set_xlabel("local Nu")
    a.set_ylabel("y")
    a.set_title("Nusselt number along the cold wall")
    a.legend(fontsize=7)
    for a, key, label in ((ax[1], "T", "T*"), (ax[2], "u", "u* (a/L)"), (ax[3], "v", "v* (a/L)")):
        sc = a.scatter(fl["x"], fl["y"], c=fl[key], s=6, cmap="coolwarm" if key == "T" else "viridis")
        fig.colorbar(sc, ax=a, label=label)
        a.set_aspect("equal")
        a.set_title(label)
    fig.suptitle(meta.get("title", "heated cavity"))
    save(fig, d, NAME)


if __name__ == "__main__":
    main()
