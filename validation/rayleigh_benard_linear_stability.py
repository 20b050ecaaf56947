#!/usr/bin/env python3
"""Linear stability of the Rayleigh-Benard layer between rigid isothermal plates: the growth
rate sigma (units of a/L^2) of the roll mode of wavenumber k, for comparison with the growth
rates `sphase validate rayleigh_benard_onset` prints (its layer: length 2, k = pi, Pr = 0.71).

Boussinesq equations about the conduction profile T0 = 1 - y, lengths in L, times in L^2/a,
normal modes w(y), theta(y) exp(i k x + sigma t):
    sigma (D^2 - k^2) w = Pr (D^2 - k^2)^2 w - Ra Pr k^2 theta,
    sigma theta         = w + (D^2 - k^2) theta,
    w = Dw = theta = 0 at y = 0 and 1.
Second-order finite differences on N intervals (the clamped fourth derivative by the ghost
point w_-1 = w_1); the generalised eigenproblem is solved densely with scipy. With N = 300
the neutral Rayleigh number at k = 3.117 is 1707.8 (Chandrasekhar 1961: 1707.76).

Usage: rayleigh_benard_linear_stability.py [Ra ...]   (default 1500 1900)
"""
import sys

import numpy as np
import scipy.linalg as sl
from scipy.optimize import brentq


def growth_rate(ra, k=np.pi, pr=0.71, n_intervals=300):
    h = 1.0 / n_intervals
    n = n_intervals - 1
    one = np.ones(n)
    d2 = (np.diag(-2 * one) + np.diag(one[:-1], 1) + np.diag(one[:-1], -1)) / h**2
    d4 = (np.diag(6 * one) + np.diag(-4 * one[:-1], 1) + np.diag(-4 * one[:-1], -1)
          + np.diag(one[:-2], 2) + np.diag(one[:-2], -2))
    d4[0, 0] = d4[-1, -1] = 7  # w = Dw = 0: w_0 = 0, w_-1 = w_1
    d4 /= h**4
    eye = np.eye(n)
    lap = d2 - k * k * eye
    lap2 = d4 - 2 * k * k * d2 + k**4 * eye
    a = np.block([[pr * lap2, -ra * pr * k * k * eye], [eye, lap]])
    b = np.block([[lap, 0 * eye], [0 * eye, eye]])
    ev = sl.eig(a, b, right=False)
    ev = ev[np.isfinite(ev)]
    return ev[np.argmax(ev.real)]


def main():
    ras = [float(x) for x in sys.argv[1:]] or [1500.0, 1900.0]
    for ra in ras:
        s = growth_rate(ra)
        print(f"Ra = {ra:g}: sigma = {s.real:.4f} a/L^2 (imaginary part {s.imag:.2g})")
    f = lambda ra: growth_rate(ra).real
    print(f"neutral Ra at k = pi: {brentq(f, 1600, 1800):.2f}")
    print(f"neutral Ra at k = 3.117: {brentq(lambda ra: growth_rate(ra, k=3.117).real, 1600, 1800):.2f}")
    if len(ras) == 2:
        s0, s1 = f(ras[0]), f(ras[1])
        print(f"linear interpolation of these two rates to sigma = 0: {ras[0] - s0 * (ras[1] - ras[0]) / (s1 - s0):.1f}")


if __name__ == "__main__":
    main()
