#!/usr/bin/env python3
"""Viscous linear theory of the oscillation of a 2-D (cylindrical) drop: radius R, inner fluid
(rho_i, mu_i), unbounded outer fluid (rho_o, mu_o), surface tension sigma, no gravity, the
interface r = R + eps cos(n theta) exp(lambda t), lambda = -beta + i omega: the amplitude
oscillates with the angular frequency omega and decays as exp(-beta t). Defaults: R = 0.2,
sigma = 1, rho_i = rho_o = 1, mu_i = mu_o = 0.005, n = 2. Units: those of the parameters.

Equations: linearised Navier-Stokes about rest, stream function psi = f(r) sin(n theta)
exp(lambda t), u_r = (1/r) d psi/d theta, u_theta = -d psi/dr; (lap - q^2) lap psi = 0 with
q^2 = lambda/nu (complex, Re q > 0), so
    inside   f = a (r/R)^n + b I_n(q_i r)/I_n(q_i R),
    outside  f = c (R/r)^n + d K_n(q_o r)/K_n(q_o R).
The pressure belongs to the potential part alone: p = -rho lambda Phi with Phi = a (r/R)^n
cos(n theta) inside and -c (R/r)^n cos(n theta) outside. Conditions at r = R:
    f_i = f_o, f_i' = f_o'                                       (u_r and u_theta continuous),
    mu_i (f'' - f'/R + n^2 f/R^2)_i = mu_o (...)_o                 (tangential stress),
    p_i - p_o - 2 mu_i d u_r/dr|_i + 2 mu_o d u_r/dr|_o = sigma (n^2 - 1) zeta/R^2
                                         (normal stress against the curvature perturbation,
                                          kappa = 1/R + (n^2 - 1) zeta/R^2 for r = R + zeta),
    lambda zeta = u_r(R)                                           (kinematic condition).
The 4 x 4 complex determinant (the normal-stress row multiplied by lambda) vanishes at the
normal mode; the root is found with the secant method from -beta_irr + i omega_0 and,
as a check, by continuation in the viscosity from a hundredth of it. Drop in vacuum: the
outer fluid omitted (rho_o = mu_o = 0), a 2 x 2 determinant.

Checks printed:
  inviscid frequency: omega_0^2 = n (n^2 - 1) sigma / ((rho_i + rho_o) R^3)
      (defaults: omega_0 = sqrt(375) = 19.365, period 0.32446);
  irrotational damping (the dissipation of the potential flow inside and outside over twice
      its energy): beta_irr = 2 n ((n - 1) mu_i + (n + 1) mu_o) / ((rho_i + rho_o) R^2),
      in vacuum 2 n (n - 1) nu_i / R^2;
  boundary-layer damping: the potential flow's jump of u_theta (twice the amplitude of u_r),
      healed by oscillatory Stokes layers in both fluids, adds
      beta_bl = n sqrt(2 omega_0) m / ((rho_i + rho_o) R),
      m = sqrt(rho_i mu_i) sqrt(rho_o mu_o) / (sqrt(rho_i mu_i) + sqrt(rho_o mu_o)),
      of order nu^(1/2), the leading term for two fluids; the same layers lower the frequency
      by beta_bl at that order (omega ~ omega_0 - beta_bl); the O(nu) part of the exact beta
      is not beta_irr for two fluids;
  the limit nu -> 0 of the exact root (-> i omega_0).
With --checks also: the drop in vacuum and the limits of one viscosity -> 0 against
beta_irr, and the planar limit n -> infinity at fixed k = n/R against the exact dispersion
relation of capillary waves on the interface of two deep fluids of equal kinematic viscosity
(Chandrasekhar 1961, ch. X, with g = 0), to which the drop's root converges as 1/n.

Usage: oscillating_drop_linear_theory.py [--R 0.2] [--sigma 1] [--rho-i 1] [--rho-o 1]
       [--mu-i 0.005] [--mu-o 0.005] [--n 2] [--checks]
"""
import argparse

import numpy as np
from scipy.optimize import newton
from scipy.special import ive, kve


def inviscid_omega(R, sigma, rho_i, rho_o, n):
    return np.sqrt(n * (n * n - 1) * sigma / ((rho_i + rho_o) * R**3))


def irrotational_beta(R, rho_i, rho_o, mu_i, mu_o, n):
    return 2 * n * ((n - 1) * mu_i + (n + 1) * mu_o) / ((rho_i + rho_o) * R * R)


def boundary_layer_beta(R, sigma, rho_i, rho_o, mu_i, mu_o, n):
    mi, mo = np.sqrt(rho_i * mu_i), np.sqrt(rho_o * mu_o)
    if mi + mo == 0:
        return 0.0
    w0 = inviscid_omega(R, sigma, rho_i, rho_o, n)
    return n * np.sqrt(2 * w0) * mi * mo / (mi + mo) / ((rho_i + rho_o) * R)


def _bessel_columns(q, R, n, kind):
    """f, f', f'' at r = R of I_n(q r)/I_n(q R) (kind 'i') or K_n(q r)/K_n(q R) (kind 'k')."""
    z = q * R
    if kind == "i":
        d1 = ive(n - 1, z) / ive(n, z) - n / z          # I_n'(z)/I_n(z)
    else:
        d1 = -kve(n - 1, z) / kve(n, z) - n / z         # K_n'(z)/K_n(z)
    d2 = 1 + n * n / (z * z) - d1 / z                   # from the modified Bessel equation
    return np.array([1.0, q * d1, q * q * d2])


def determinant(lam, R, sigma, rho_i, rho_o, mu_i, mu_o, n):
    lam = complex(lam)
    fi_a = np.array([1.0, n / R, n * (n - 1) / R**2])          # (r/R)^n
    fi_b = _bessel_columns(np.sqrt(lam * rho_i / mu_i), R, n, "i")
    vacuum = rho_o == 0 and mu_o == 0
    cols_i = [fi_a, fi_b]
    cols_o = [] if vacuum else [np.array([1.0, -n / R, n * (n + 1) / R**2]),   # (R/r)^n
                                _bessel_columns(np.sqrt(lam * rho_o / mu_o), R, n, "k")]

    def tangential(f, mu):
        return mu * (f[2] - f[1] / R + n * n * f[0] / R**2)

    def viscous_normal(f, mu):            # -2 mu d u_r/dr / cos(n theta)
        return -2 * mu * n * (f[1] / R - f[0] / R**2)

    kin = sigma * (n * n - 1) * n / R**3  # sigma (n^2 - 1)/R^2 times zeta = n f(R)/(R lambda)
    rows = []
    if not vacuum:
        rows.append([f[0] for f in cols_i] + [-f[0] for f in cols_o])
        rows.append([f[1] for f in cols_i] + [-f[1] for f in cols_o])
    rows.append([tangential(f, mu_i) for f in cols_i] + [-tangential(f, mu_o) for f in cols_o])
    normal = [lam * (-rho_i * lam + viscous_normal(fi_a, mu_i)) - kin,
              lam * viscous_normal(fi_b, mu_i) - kin]
    if not vacuum:
        normal += [lam * (-rho_o * lam - viscous_normal(cols_o[0], mu_o)),
                   lam * (-viscous_normal(cols_o[1], mu_o))]
    rows.append(normal)
    return np.linalg.det(np.array(rows, dtype=complex))


def _root(lam0, R, sigma, rho_i, rho_o, mu_i, mu_o, n):
    scale = abs(lam0)
    f = lambda x: determinant(x * scale, R, sigma, rho_i, rho_o, mu_i, mu_o, n)
    x = newton(f, lam0 / scale, x1=lam0 / scale * (1 + 1e-3), tol=1e-13, maxiter=200)
    return x * scale


def exact_lambda(R, sigma, rho_i, rho_o, mu_i, mu_o, n):
    """The root lambda = -beta + i omega of the determinant near the inviscid mode."""
    w0 = inviscid_omega(R, sigma, rho_i, rho_o, n)
    b0 = irrotational_beta(R, rho_i, rho_o, mu_i, mu_o, n) + boundary_layer_beta(
        R, sigma, rho_i, rho_o, mu_i, mu_o, n)
    return _root(complex(-b0, w0), R, sigma, rho_i, rho_o, mu_i, mu_o, n)


def continued_lambda(R, sigma, rho_i, rho_o, mu_i, mu_o, n, steps=24):
    """The same root followed from viscosities 100 times smaller (a check that the secant
    start found the mode that tends to the inviscid one)."""
    w0 = inviscid_omega(R, sigma, rho_i, rho_o, n)
    lam = None
    for f in np.geomspace(1e-2, 1.0, steps):
        guess = complex(-(irrotational_beta(R, rho_i, rho_o, f * mu_i, f * mu_o, n)
                          + boundary_layer_beta(R, sigma, rho_i, rho_o, f * mu_i, f * mu_o, n)),
                        w0) if lam is None else lam
        lam = _root(guess, R, sigma, rho_i, rho_o, f * mu_i, f * mu_o, n)
    return lam


def mode(R, sigma, rho_i, rho_o, mu_i, mu_o, n):
    """(omega, beta) of the exact viscous normal mode: zeta ~ cos(omega t) exp(-beta t)."""
    lam = exact_lambda(R, sigma, rho_i, rho_o, mu_i, mu_o, n)
    return abs(lam.imag), -lam.real


def planar_lambda(k, sigma, rho_1, rho_2, nu):
    """Complex root s of Chandrasekhar's relation for capillary waves (g = 0) on the plane
    interface of two deep fluids of equal kinematic viscosity nu."""
    rs = rho_1 + rho_2
    a1, a2, A = rho_1 / rs, rho_2 / rs, (rho_1 - rho_2) / rs

    def f(s):
        qk = np.sqrt(k * k + s / nu) - k
        return ((-sigma * k**3 / rs / s**2 - 1) * qk - 4 * k * a1 * a2
                - 4 * k * k * nu / s * A * A * qk + 4 * k**3 * nu * nu / s**2 * A * A * qk * qk)

    w0 = np.sqrt(sigma * k**3 / rs)
    return newton(f, complex(-0.01 * w0, w0), x1=complex(-0.01 * w0, 1.001 * w0), tol=1e-13,
                  maxiter=200)


def checks():
    R, sigma = 0.2, 1.0
    print("checks: drop in vacuum, beta/(2 n (n - 1) nu/R^2) as nu -> 0 (n = 2):")
    for mu in (5e-3, 5e-4, 5e-5, 5e-6):
        w, b = mode(R, sigma, 1.0, 0.0, mu, 0.0, 2)
        print(f"  nu = {mu:g}: {b / irrotational_beta(R, 1.0, 0.0, mu, 0.0, 2):.4f}")
    print("checks: one fluid nearly inviscid (rho_o = 0.5), beta/beta_irr, n = 2:")
    for mi, mo in ((1e-4, 1e-13), (1e-5, 1e-15), (1e-13, 1e-4), (1e-15, 1e-5)):
        w, b = mode(R, sigma, 1.0, 0.5, mi, mo, 2)
        print(f"  mu_i = {mi:g}, mu_o = {mo:g}: {b / irrotational_beta(R, 1.0, 0.5, mi, mo, 2):.4f}")
    k, r1, r2, nu = 10.0, 1.0, 0.5, 0.005
    sp = planar_lambda(k, sigma, r1, r2, nu)
    print(f"checks: planar limit, k = {k:g}, rho = {r1:g}/{r2:g}, nu = {nu:g}: plane interface "
          f"lambda = {sp.real:.6f} {sp.imag:+.6f} i; drop with n = k R:")
    for n in (25, 50, 100, 200, 400):
        lam = exact_lambda(n / k, sigma, r1, r2, r1 * nu, r2 * nu, n)
        print(f"  n = {n}: lambda = {lam.real:.6f} {lam.imag:+.6f} i, |difference| = {abs(lam - sp):.2e}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--R", type=float, default=0.2)
    p.add_argument("--sigma", type=float, default=1.0)
    p.add_argument("--rho-i", type=float, default=1.0)
    p.add_argument("--rho-o", type=float, default=1.0)
    p.add_argument("--mu-i", type=float, default=0.005)
    p.add_argument("--mu-o", type=float, default=0.005)
    p.add_argument("--n", type=int, default=2)
    p.add_argument("--checks", action="store_true", help="also run the limit checks")
    p.add_argument("--reference", help="write the parameters, omega and beta to this file ('# key = value' lines), "
                                       "the reference `sphase validate oscillating_drop` reads")
    a = p.parse_args()
    if a.mu_i <= 0 or (a.mu_o <= 0 and a.rho_o > 0):
        p.error("the viscosities must be positive (rho_o = mu_o = 0: drop in vacuum)")
    par = (a.R, a.sigma, a.rho_i, a.rho_o, a.mu_i, a.mu_o, a.n)

    w0 = inviscid_omega(a.R, a.sigma, a.rho_i, a.rho_o, a.n)
    omega, beta = mode(*par)
    lam_c = continued_lambda(*par)
    b_irr = irrotational_beta(a.R, a.rho_i, a.rho_o, a.mu_i, a.mu_o, a.n)
    b_bl = boundary_layer_beta(*par)
    print(f"inviscid: omega_0 = {w0:.5f} 1/s, period 2 pi/omega_0 = {2 * np.pi / w0:.5f} s")
    print(f"exact viscous mode: omega = {omega:.5f} 1/s, period 2 pi/omega = {2 * np.pi / omega:.5f} s")
    print(f"exact viscous mode: decay rate beta = {beta:.5f} 1/s (amplitude ~ exp(-beta t))")
    print(f"  the same root by continuation in the viscosity: lambda = {lam_c.real:.6f} "
          f"{lam_c.imag:+.6f} i (difference {abs(lam_c - complex(-beta, omega)):.1e})")
    print(f"weak damping, irrotational dissipation only: beta_irr = {b_irr:.5f} 1/s")
    print(f"weak damping, irrotational + interfacial Stokes layers: beta_irr + beta_bl = "
          f"{b_irr + b_bl:.5f} 1/s (beta_bl = {b_bl:.5f})")
    print(f"weak damping, Stokes-layer shift of the frequency: omega_0 - beta_bl = {w0 - b_bl:.5f} 1/s")
    for f in (1e-2, 1e-4, 1e-6):
        w, b = mode(a.R, a.sigma, a.rho_i, a.rho_o, f * a.mu_i, f * a.mu_o, a.n)
        print(f"viscosities x {f:g}: omega/omega_0 = {w / w0:.6f}, beta = {b:.4g}, "
              f"beta/(beta_irr + beta_bl) = "
              f"{b / (f * b_irr + np.sqrt(f) * b_bl):.4f}")
    if a.rho_o > 0:
        wv, bv = mode(a.R, a.sigma, a.rho_i, 0.0, a.mu_i, 0.0, a.n)
        w0v = inviscid_omega(a.R, a.sigma, a.rho_i, 0.0, a.n)
        print(f"same drop in vacuum (outer fluid removed): omega = {wv:.5f} (omega_0 = {w0v:.5f}), "
              f"beta = {bv:.5f}, 2 n (n - 1) nu_i/R^2 = "
              f"{irrotational_beta(a.R, a.rho_i, 0.0, a.mu_i, 0.0, a.n):.5f}")
    if a.reference:
        with open(a.reference, "w") as f:
            f.write("# 2-D drop oscillation, exact viscous normal mode (unbounded outer fluid)\n")
            f.write("# written by validation/oscillating_drop_linear_theory.py --reference\n")
            for name, v in (("R", a.R), ("sigma", a.sigma), ("rho_i", a.rho_i), ("rho_o", a.rho_o), ("mu_i", a.mu_i),
                            ("mu_o", a.mu_o), ("n", a.n), ("omega", omega), ("beta", beta), ("omega_inviscid", w0)):
                f.write(f"# {name} = {v:.12g}\n")
        print(f"wrote {a.reference}")
    if a.checks:
        checks()


if __name__ == "__main__":
    main()
