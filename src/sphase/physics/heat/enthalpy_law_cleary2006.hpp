#pragma once
// A material's enthalpy law, the one place where the specific enthalpy H and the temperature T
// of a particle are related: paper eq. (50) after Cleary et al. (2006),
//   H(T) = ∫₀ᵀ c dΘ + L (1 − f_s(T)) = c T + L f_l(T),
// with a constant specific heat c, latent heat L and liquid fraction f_l = 1 − f_s rising
// linearly from 0 at the solidus T_s to 1 at the liquidus T_l (the isothermal limit
// T_s = T_l = T_m: a step). The conduction term integrates H (eq. 49); T and f_l follow from H:
//   H ≤ H_s = c T_s:            T = H/c,                                   f_l = 0
//   H_s < H < H_l = c T_l + L:  T = T_s + (H − H_s)/(c + L/(T_l − T_s)),  f_l = (T − T_s)/(T_l − T_s)
//                               (isothermal: T = T_m, f_l = (H − H_s)/L)
//   H ≥ H_l:                    T = (H − L)/c,                             f_l = 1
// Without latent heat (L = 0) T = H/c. A particle that starts at T_m of an isothermal law is
// solid (f_l = 0). Units: H [J/kg], T [K], c [J/(kg K)], L [J/kg].
#include <algorithm>

#include "sphase/core/types.hpp"

namespace sphase {

struct EnthalpyLawCleary2006 {
  Real c = 1;      // specific heat [J/(kg K)]
  Real inv_c = 1;  // 1/c [kg K/J]
  Real L = 0;      // latent heat [J/kg]; 0: no phase change
  Real t_s = 0, t_l = 0;  // solidus and liquidus [K] (equal: isothermal)

  static EnthalpyLawCleary2006 sensible(Real heat_capacity) { return {heat_capacity, 1 / heat_capacity, 0, 0, 0}; }
  static EnthalpyLawCleary2006 melting(Real heat_capacity, Real latent, Real solidus, Real liquidus) {
    return {heat_capacity, 1 / heat_capacity, latent, solidus, liquidus};
  }

  SPHASE_INLINE Real temperature(Real h) const {
    if (L == 0) return h * inv_c;
    const Real h_s = c * t_s, h_l = c * t_l + L;
    if (h <= h_s) return h * inv_c;
    if (h >= h_l) return (h - L) * inv_c;
    if (t_l == t_s) return t_s;
    return t_s + (h - h_s) / (c + L / (t_l - t_s));
  }
  SPHASE_INLINE Real liquid_fraction(Real h) const {
    if (L == 0) return 1;
    const Real h_s = c * t_s, h_l = c * t_l + L;
    if (h <= h_s) return 0;
    if (h >= h_l) return 1;
    return (h - h_s) / (h_l - h_s);  // linear in H as in T across the range (and (H − H_s)/L when isothermal)
  }
  SPHASE_INLINE Real enthalpy(Real temperature) const {
    if (L == 0) return c * temperature;
    const Real f = t_l > t_s ? std::clamp((temperature - t_s) / (t_l - t_s), Real(0), Real(1)) : (temperature > t_s ? Real(1) : Real(0));
    return c * temperature + L * f;
  }
};

}  // namespace sphase
