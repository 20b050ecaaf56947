#pragma once
// A material's enthalpy law, the one place where the specific enthalpy H and the temperature T
// of a particle are related (paper eq. 50 without phase change): H(T) = ∫₀ᵀ c dΘ = c T with a
// constant specific heat c, and its inverse T(H) = H/c. The conduction term integrates H
// (eq. 49); every temperature the code uses comes from H through temperature(). Phase change
// (melting, boiling) extends this law with the latent heat L (1 − f_s(T)).
// Units: H [J/kg], T [K], c [J/(kg K)].
#include "sphase/core/types.hpp"

namespace sphase {

struct EnthalpyLawSensible {
  Real c;      // specific heat [J/(kg K)]
  Real inv_c;  // 1/c [kg K/J]

  static EnthalpyLawSensible of(Real heat_capacity) { return {heat_capacity, 1 / heat_capacity}; }
  SPHASE_INLINE Real temperature(Real enthalpy) const { return enthalpy * inv_c; }
  SPHASE_INLINE Real enthalpy(Real temperature) const { return c * temperature; }
};

}  // namespace sphase
