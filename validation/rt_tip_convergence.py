#!/usr/bin/python3
"""Rayleigh-Taylor tip convergence between two resolutions (REFERENCES: "tip positions converge
between the two resolutions"). Reads the metrics.csv of a coarse and a fine `sphase validate
rayleigh_taylor` run and prints, per snapshot and tip (heavy spike, light bubble):
  - the change of the tip height between the resolutions, within 2 coarse spacings;
  - the fine run's distance to the Grenier et al. (2009) tip no larger than the coarse run's plus
    one fine spacing (the fine run is not further from the reference).
Same line format as `sphase validate`; exit status 1 if a line fails.
usage: rt_tip_convergence.py COARSE_DIR DX_COARSE FINE_DIR DX_FINE
"""
import csv
import sys


def read(path):
    with open(path) as f:
        return {int(float(r["time"])): r for r in csv.DictReader(f)}


def main():
    coarse, dxc, fine, dxf = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
    c, f = read(coarse + "/metrics.csv"), read(fine + "/metrics.csv")
    ok = True
    for t in sorted(set(c) & set(f)):
        for tip in ("spike", "bubble"):
            yc, yf = float(c[t][tip + "_tip_y"]), float(f[t][tip + "_tip_y"])
            ref = float(c[t]["reference_" + tip + "_tip_y"])
            change = abs(yf - yc)
            line = (f"rayleigh_taylor_convergence {tip}_tip_change_t{t} measured={change:.6g} reference=0 "
                    f"error={change:.4g} tolerance={2 * dxc:.4g} (absolute, 2 coarse spacings)")
            good = change <= 2 * dxc
            print(line, "PASS" if good else "FAIL")
            ok &= good
            ec, ef = abs(yc - ref), abs(yf - ref)
            good = ef <= ec + dxf
            print(f"rayleigh_taylor_convergence {tip}_tip_fine_error_t{t} measured={ef:.6g} reference={ec:.6g} "
                  f"error={ef - ec:.4g} tolerance={dxf:.4g} (fine error minus coarse error, at most one fine spacing)",
                  "PASS" if good else "FAIL")
            ok &= good
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
