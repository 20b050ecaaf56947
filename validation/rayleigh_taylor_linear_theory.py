#!/usr/bin/env python3
"""Linear growth rate s of the Rayleigh-Taylor instability of two viscous incompressible fluids,
heavy (rho_h) above light (rho_l), equal kinematic viscosity nu, gravity g downward, surface
tension sigma (default 0), interface y = eta(x, t) ~ exp(i k x + s t). The defaults are the
validation case: domain [0, 1] x [0, 2], interface at y = 1, no-slip walls at y = 0 and 2,
periodic in x with period 1 (k = 2 pi), rho_h = 1.8, rho_l = 1, nu = 1/420, g = 1.
Units: those of the parameters (here lengths in the box width, times in sqrt(width/g)).

Equations, y measured from the interface (upper layer 0 < y < h_up, lower -h_low < y < 0),
stream function psi = phi(y) exp(i k x + s t), u = phi', v = -i k phi:
    s (D^2 - k^2) phi = nu (D^2 - k^2)^2 phi          in each layer,
    phi = D phi = 0                                    at the walls y = h_up, -h_low,
and at y = 0, with [f] = f(upper) - f(lower), mu = rho nu:
    [phi] = 0, [D phi] = 0                             (normal and tangential velocity),
    [mu (D^2 phi + k^2 phi)] = 0                       (tangential stress),
    [rho s D phi - mu D^3 phi + 3 mu k^2 D phi] = (sigma k^2 - (rho_h - rho_l) g) i k eta,
    s eta = v = -i k phi(0)                            (kinematic condition).
The normal-stress line is i k times the balance [-p + 2 mu dv/dy] = (sigma k^2 - [rho] g) eta,
the perturbation pressure taken from the x-momentum equation and the hydrostatic pressure
evaluated on the displaced interface.

Methods:
  (a) infinite depths: the scalar dispersion relation of Chandrasekhar (1961, ch. X, for
      equal kinematic viscosities), q = sqrt(k^2 + s/nu), a_i = rho_i/(rho_h + rho_l),
      A = (rho_h - rho_l)/(rho_h + rho_l),
        (g k A/s^2 - 1)(q - k) - 4 k a_h a_l - (4 k^2 nu/s) A^2 (q - k)
            + (4 k^3 nu^2/s^2) A^2 (q - k)^2 = 0      (with surface tension: g k A -> g k A
                                                        - sigma k^3/(rho_h + rho_l)),
      checked against the 4 x 4 determinant of the conditions above with the decaying
      solutions exp(-k|y|), exp(-q|y|); for the defaults s = 1.1446.
  (b) finite depths: phi = c1 exp(-k y) + c2 exp(k(y - h_up)) + c3 exp(-q y) + c4 exp(q(y - h_up))
      in the upper layer and the mirror image in the lower one (every term at most 1 in its
      layer), the 4 wall and 4 interface conditions (the normal-stress line multiplied by s)
      give an 8 x 8 real determinant in s whose largest positive root is found with brentq.
  (c) cross-check of (b): Chebyshev collocation of each layer (n_cheb + 1 points), the
      boundary and interface conditions replacing the first two and last two rows of each
      layer, the unknown eta appended; the generalised eigenproblem A x = s B x is solved
      densely and the eigenvalue of largest real part kept.
  Approximation for comparison only (Duff, Harlow & Hirt 1962): s = sqrt(A g k + nu^2 k^4) - nu k^2.

Release from rest: an interface displaced by eta0 cos(k x) with the fluid at rest does not grow
as a pure exponential: in linear theory eta(t) = eta0 sum_j c_j exp(s_j t) over all modes (for
inviscid fluids eta0 cosh(s t)), which approaches C eta0 exp(s t) only after the decaying modes
have died out (C = 1/2 without viscosity). A fit of exp(s t) to a measured amplitude must use
that late range; amplitude() gives eta(t)/eta0 for this release, from the Chebyshev
system of (c) with the constraint rows eliminated and the exact matrix exponential.

Usage: rayleigh_taylor_linear_theory.py [--rho-heavy 1.8] [--rho-light 1] [--nu 0.00238095]
       [--g 1] [--k 6.28319] [--h-up 1] [--h-low 1] [--sigma 0] [--table FILE [--t-end 4]]
--table writes the release-from-rest curve eta(t)/eta0 (every 0.005 to --t-end) as CSV, with
the parameters and s in '#' lines above the header: the reference `sphase validate
rayleigh_taylor_growth` reads (validation/reference/rayleigh_taylor_linear_theory.csv).
"""
import argparse
import sys

import numpy as np
import scipy.linalg as sl
from scipy.optimize import brentq


def deep_growth_rate(rho_heavy, rho_light, nu, g, k, sigma=0.0):
    """Chandrasekhar's scalar dispersion relation for infinitely deep layers; 0 if stable."""
    rs = rho_heavy + rho_light
    a_h, a_l = rho_heavy / rs, rho_light / rs
    A = (rho_heavy - rho_light) / rs
    gka = g * k * A - sigma * k**3 / rs
    if gka <= 0:
        return 0.0

    def f(s):
        qk = np.sqrt(k * k + s / nu) - k
        return ((gka / s**2 - 1) * qk - 4 * k * a_h * a_l - 4 * k * k * nu / s * A * A * qk
                + 4 * k**3 * nu * nu / s**2 * A * A * qk * qk)

    return brentq(f, 1e-9 * np.sqrt(gka), 1.0001 * np.sqrt(gka), xtol=1e-14, rtol=1e-14)


def _interface_rows(s, rho_heavy, rho_light, nu, g, k, sigma, up, low):
    """The 4 interface conditions; up/low: (4, m) arrays of phi, D phi, D^2 phi, D^3 phi at
    y = 0 of the m basis functions of each layer. Normal-stress row multiplied by s."""
    mu_h, mu_l = rho_heavy * nu, rho_light * nu
    drho_g = (rho_heavy - rho_light) * g

    def normal(p, rho, mu):
        return s * (rho * s * p[1] - mu * p[3] + 3 * mu * k * k * p[1])

    rows = np.zeros((4, up.shape[1] + low.shape[1]))
    rows[0] = np.r_[up[0], -low[0]]
    rows[1] = np.r_[up[1], -low[1]]
    rows[2] = np.r_[mu_h * (up[2] + k * k * up[0]), -mu_l * (low[2] + k * k * low[0])]
    rows[3] = np.r_[normal(up, rho_heavy, mu_h) - (sigma * k * k - drho_g) * k * k * up[0],
                    -normal(low, rho_light, mu_l)]
    return rows


def _exp_basis(rates, shifts, y):
    """Values and three derivatives at y of exp(rate (y - shift))."""
    rates, shifts = np.asarray(rates, float), np.asarray(shifts, float)
    e = np.exp(rates * (y - shifts))
    return np.array([e * rates**j for j in range(4)])


def deep_determinant(s, rho_heavy, rho_light, nu, g, k, sigma=0.0):
    q = np.sqrt(k * k + s / nu)
    up = _exp_basis([-k, -q], [0, 0], 0.0)
    low = _exp_basis([k, q], [0, 0], 0.0)
    return np.linalg.det(_interface_rows(s, rho_heavy, rho_light, nu, g, k, sigma, up, low))


def finite_determinant(s, rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma=0.0):
    q = np.sqrt(k * k + s / nu)
    ru, su = [-k, k, -q, q], [0, h_up, 0, h_up]
    rl, sl_ = [k, -k, q, -q], [0, -h_low, 0, -h_low]
    m = np.zeros((8, 8))
    wu, wl = _exp_basis(ru, su, h_up), _exp_basis(rl, sl_, -h_low)
    m[0, :4], m[1, :4] = wu[0], wu[1]
    m[2, 4:], m[3, 4:] = wl[0], wl[1]
    m[4:] = _interface_rows(s, rho_heavy, rho_light, nu, g, k, sigma,
                            _exp_basis(ru, su, 0.0), _exp_basis(rl, sl_, 0.0))
    return np.linalg.det(m)


def _largest_root(f, s_max, n_scan=400):
    """Largest root of f in (0, s_max], bracketed on a geometric scan."""
    grid = s_max * np.geomspace(1e-6, 1.0, n_scan)
    vals = np.array([f(s) for s in grid])
    changes = np.nonzero(np.sign(vals[1:]) != np.sign(vals[:-1]))[0]
    if len(changes) == 0:
        return 0.0
    i = changes[-1]
    return brentq(f, grid[i], grid[i + 1], xtol=1e-14, rtol=1e-14)


def growth_rate(rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma=0.0):
    """Growth rate s of the mode k with no-slip walls h_up above and h_low below the
    interface (8 x 8 determinant); 0 if the mode is stable."""
    # inviscid growth rate with the same walls: an upper bound
    s2 = ((rho_heavy - rho_light) * g * k - sigma * k**3) / (
        rho_heavy / np.tanh(k * h_up) + rho_light / np.tanh(k * h_low))
    if s2 <= 0:
        return 0.0
    return _largest_root(lambda s: finite_determinant(s, rho_heavy, rho_light, nu, g, k,
                                                      h_up, h_low, sigma),
                         1.05 * np.sqrt(s2))


def _cheb(n):
    """Chebyshev points x_j = cos(pi j/n) and the differentiation matrix (Trefethen 2000)."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.r_[2.0, np.ones(n - 1), 2.0] * (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1 / c) / (dx + np.eye(n + 1))
    return x, d - np.diag(d.sum(axis=1))


def chebyshev_system(rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma=0.0, n_cheb=None):
    """Matrices A, B of A x = s B x, x = (phi_upper, phi_lower, i k eta), and the indices of
    the rows of B that vanish (the conditions without s)."""
    if n_cheb is None:
        # enough points for the viscous layers of thickness 1/q, few enough for the rounding
        # errors of the fourth derivative in thin layers
        s_inv = np.sqrt(abs(rho_heavy - rho_light) * g * k / (rho_heavy + rho_light))
        q = np.sqrt(k * k + s_inv / nu)
        n_cheb = int(np.clip(10 * np.sqrt(q * max(h_up, h_low)), 24, 80))
    n = n_cheb
    _, d = _cheb(n)
    m = n + 1
    eye = np.eye(m)
    mu_h, mu_l = rho_heavy * nu, rho_light * nu
    # upper layer y = h_up (1 + x)/2: node 0 at the wall, node n at the interface
    # lower layer y = -h_low (1 - x)/2: node 0 at the interface, node n at the wall
    du, dl = d * 2 / h_up, d * 2 / h_low
    size = 2 * m + 1
    A, B = np.zeros((size, size)), np.zeros((size, size))
    for off, dd in ((0, du), (m, dl)):
        lap = dd @ dd - k * k * eye
        A[off:off + m, off:off + m] = nu * lap @ lap
        B[off:off + m, off:off + m] = lap
    pu = [eye, du, du @ du, du @ du @ du]
    pl = [eye, dl, dl @ dl, dl @ dl @ dl]
    iu, il = n, 0          # interface nodes
    U, L, E = slice(0, m), slice(m, 2 * m), 2 * m

    def setrow(r, a_up=None, a_low=None, b_up=None, b_low=None):
        A[r], B[r] = 0, 0
        if a_up is not None:
            A[r, U] = a_up
        if a_low is not None:
            A[r, L] = a_low
        if b_up is not None:
            B[r, U] = b_up
        if b_low is not None:
            B[r, L] = b_low

    constraint = [0, 1, m + n - 1, m + n, n - 1, n, m]
    setrow(0, a_up=pu[0][0])                                   # phi = 0, upper wall
    setrow(1, a_up=pu[1][0])                                   # D phi = 0, upper wall
    setrow(m + n - 1, a_low=pl[0][n])                          # phi = 0, lower wall
    setrow(m + n, a_low=pl[1][n])                              # D phi = 0, lower wall
    setrow(n - 1, a_up=pu[0][iu], a_low=-pl[0][il])            # [phi] = 0
    setrow(n, a_up=pu[1][iu], a_low=-pl[1][il])                # [D phi] = 0
    setrow(m, a_up=mu_h * (pu[2][iu] + k * k * pu[0][iu]),     # [mu (D^2 + k^2) phi] = 0
           a_low=-mu_l * (pl[2][il] + k * k * pl[0][il]))
    # normal stress: s [rho D phi] = [mu D^3 phi - 3 mu k^2 D phi] + (sigma k^2 - [rho] g) i k eta
    setrow(m + 1, a_up=mu_h * (pu[3][iu] - 3 * k * k * pu[1][iu]),
           a_low=-mu_l * (pl[3][il] - 3 * k * k * pl[1][il]),
           b_up=rho_heavy * pu[1][iu], b_low=-rho_light * pl[1][il])
    A[m + 1, E] = sigma * k * k - (rho_heavy - rho_light) * g
    # kinematic: s (i k eta) = k^2 phi(0)
    A[E, U] = k * k * pu[0][iu]
    B[E, E] = 1.0
    return A, B, constraint


def chebyshev_growth_rate(rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma=0.0, n_cheb=None):
    A, B, _ = chebyshev_system(rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma, n_cheb)
    ev = sl.eig(A, B, right=False)
    ev = ev[np.isfinite(ev) & (np.abs(ev) < 1e8)]
    return ev[np.argmax(ev.real)]


def amplitude(t, rho_heavy=1.8, rho_light=1.0, nu=1 / 420, g=1.0, k=2 * np.pi, h_up=1.0,
              h_low=1.0, sigma=0.0, n_cheb=None):
    """eta(t)/eta0 in linear theory for an interface released from rest with the displacement
    eta0 cos(k x): the sum over all modes, approaching C exp(s t) only late (see the module
    docstring). t: array of times >= 0, assumed equally spaced from t[0]."""
    A, B, constraint = chebyshev_system(rho_heavy, rho_light, nu, g, k, h_up, h_low, sigma, n_cheb)
    rest = np.setdiff1d(np.arange(A.shape[0]), constraint)
    Z = sl.null_space(A[constraint])            # states satisfying the conditions without s
    M = np.linalg.solve(B[rest] @ Z, A[rest] @ Z)
    x0 = np.zeros(A.shape[0])
    x0[-1] = 1.0                                 # fluid at rest, i k eta = 1
    y = np.linalg.lstsq(Z, x0, rcond=None)[0]
    t = np.asarray(t, float)
    out = np.empty(len(t))
    y = sl.expm(M * t[0]) @ y
    step = sl.expm(M * (t[1] - t[0])) if len(t) > 1 else None
    for i in range(len(t)):
        out[i] = (Z @ y)[-1]
        if step is not None:
            y = step @ y
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rho-heavy", type=float, default=1.8)
    p.add_argument("--rho-light", type=float, default=1.0)
    p.add_argument("--nu", type=float, default=1 / 420)
    p.add_argument("--g", type=float, default=1.0)
    p.add_argument("--k", type=float, default=2 * np.pi)
    p.add_argument("--h-up", type=float, default=1.0)
    p.add_argument("--h-low", type=float, default=1.0)
    p.add_argument("--sigma", type=float, default=0.0)
    p.add_argument("--table", help="write the release-from-rest curve to this CSV file")
    p.add_argument("--t-end", type=float, default=4.0, help="last time of --table")
    a = p.parse_args()
    par = (a.rho_heavy, a.rho_light, a.nu, a.g, a.k)
    At = (a.rho_heavy - a.rho_light) / (a.rho_heavy + a.rho_light)

    gka = At * a.g * a.k - a.sigma * a.k**3 / (a.rho_heavy + a.rho_light)
    s_deep = deep_growth_rate(*par, sigma=a.sigma)
    s_det = _largest_root(lambda s: deep_determinant(s, *par, sigma=a.sigma),
                          1.05 * np.sqrt(gka)) if gka > 0 else 0.0
    s_fin = growth_rate(*par, a.h_up, a.h_low, a.sigma)
    s_cheb = chebyshev_growth_rate(*par, a.h_up, a.h_low, a.sigma)
    h_deep = 40 / a.k
    s_walled_deep = growth_rate(*par, h_deep, h_deep, a.sigma)
    nk2 = a.nu * a.k**2
    s_dhh = np.sqrt(max(gka + nk2**2, 0)) - nk2      # with surface tension A g k -> gka
    s_inv = np.sqrt(max(gka, 0))

    def show(s):
        return f"{s:.6f}" if s > 0 else "none positive (stable)"

    print(f"Atwood number A = {At:.6f}, k = {a.k:.6f}, nu = {a.nu:.6g}, sigma = {a.sigma:g}")
    print(f"deep layers, Chandrasekhar's relation:           s = {show(s_deep)}")
    print(f"deep layers, 4x4 determinant (check):            s = {show(s_det)}")
    print(f"walls at h_up = h_low = 40/k = {h_deep:.4g}, 8x8 determinant: s = {show(s_walled_deep)}"
          " (the deep limit)")
    print(f"walls at h_up = {a.h_up:g}, h_low = {a.h_low:g}, 8x8 determinant:    s = {show(s_fin)}")
    agree = (f"; relative difference {abs(s_cheb.real - s_fin) / s_fin:.1e}" if s_fin > 0
             else "; least damped mode")
    print(f"walls at h_up = {a.h_up:g}, h_low = {a.h_low:g}, Chebyshev eigenvalue: s = {s_cheb.real:.6f}"
          f" (imaginary part {abs(s_cheb.imag):.1e}{agree})")
    print(f"approximation sqrt(A g k + nu^2 k^4) - nu k^2:   s = {show(s_dhh)}")
    print(f"inviscid, deep layers:                           s = {show(s_inv)}")
    if s_fin > 0:
        t = np.linspace(0.0, 6.0 / s_fin, 601)
        amp = amplitude(t, *par, a.h_up, a.h_low, a.sigma)
        ratio = amp / np.exp(s_fin * t)
        print("release from rest (walled case), linear theory: eta/eta0 at s t = 1, 2, 4, 6: "
              + ", ".join(f"{amp[i]:.4f}" for i in (100, 200, 400, 600)))
        print(f"  eta/(eta0 exp(s t)) at s t = 2, 4, 6: {ratio[200]:.4f}, {ratio[400]:.4f}, {ratio[600]:.4f}"
              " (a fit of exp(s t) belongs to the range where this is constant)")
    if a.table:
        if s_fin <= 0:
            sys.exit("rayleigh_taylor_linear_theory.py: --table needs a growing mode")
        t = np.arange(0.0, a.t_end + 1e-9, 0.005)
        amp = amplitude(t, *par, a.h_up, a.h_low, a.sigma)
        with open(a.table, "w") as f:
            f.write("# Rayleigh-Taylor linear theory, interface released from rest: eta(t)/eta0\n")
            f.write("# written by validation/rayleigh_taylor_linear_theory.py --table\n")
            for name, v in (("rho_heavy", a.rho_heavy), ("rho_light", a.rho_light), ("nu", a.nu), ("g", a.g),
                            ("k", a.k), ("h_up", a.h_up), ("h_low", a.h_low), ("sigma", a.sigma), ("s", s_fin)):
                f.write(f"# {name} = {v:.12g}\n")
            f.write("t,amplitude_ratio\n")
            for ti, ai in zip(t, amp):
                f.write(f"{ti:.4f},{ai:.10g}\n")
        print(f"wrote {a.table} ({len(t)} rows)")


if __name__ == "__main__":
    main()
