#!/usr/bin/env python3
"""Growth constant beta of a vapour bubble in a uniformly superheated liquid (Scriven 1959),
R = 2 beta sqrt(alpha_l t), in 2-D (a cylindrical bubble) and 3-D.

The liquid flows out at u = eps R^(D-1) Rdot / r^(D-1) (eps = 1 - rho_v/rho_l). With
eta = r / (2 sqrt(alpha_l t)) the liquid's T_t + u T_r = alpha_l (T_rr + (D-1) T_r / r) becomes, in 2-D,
    T'' + T' [(1 - 2 eps beta^2)/eta + 2 eta] = 0,  T' = C eta^(2 eps beta^2 - 1) exp(-eta^2),
and with T(beta) = T_sat, T(inf) = T_sat + dT and rho_v L Rdot = k_l dT/dr at r = R (the vapour at
rest and at T_sat):
    Ja = rho_l c_l dT / (rho_v L) = 2 beta^2 int_1^inf exp(-beta^2 (y^2 - 1 - 2 eps ln y)) dy / y.
The 3-D form (Scriven's, with L + (c_l - c_v) dT) is checked against REFERENCES.md's beta = 3.326.
Prints beta for the issue's 2-D case: water at 1 atm, 1.25 K superheat."""
import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq


def beta_2d(ja, eps):
    f = lambda b: 2 * b * b * quad(lambda y: np.exp(-b * b * (y * y - 1 - 2 * eps * np.log(y))) / y, 1, np.inf)[0] - ja
    return brentq(f, 0.05, 20)


def beta_3d(ja, eps):
    f = lambda b: 2 * b * b * quad(lambda x: np.exp(-b * b * ((1 - x) ** -2 - 2 * eps * x - 1)), 0, 1)[0] - ja
    return brentq(f, 0.1, 20)


rl, rv, cl, cv, L, kl = 958.4, 0.597, 4216.0, 2030.0, 2.26e6, 0.68
dT = 1.25
ja = rl * cl * dT / (rv * L)
print("2-D, water at 1 atm, dT = %.3g K: Ja = %.6f, beta = %.6f, alpha_l = %.6g m^2/s" % (dT, ja, beta_2d(ja, 1 - rv / rl), kl / (rl * cl)))
rl3, rv3, cl3, cv3, L3 = 958.0, 0.59, 4216.0, 2034.0, 2.257e6
ja3 = rl3 * cl3 * 0.989 / (rv3 * (L3 + (cl3 - cv3) * 0.989))
b3 = beta_3d(ja3, 1 - rv3 / rl3)
print("3-D check (REFERENCES.md: 3.326): Ja = %.5f, beta = %.4f" % (ja3, b3))
assert abs(b3 - 3.326) < 5e-4
