#pragma once
// Tait equation of state per phase, paper eq. (31), with one reference pressure shared by all
// phases so that they are in balance at rest (Hu & Adams 2006):
//   p = p0 [(ρ/ρ0)^γ − 1] + p_bg,   c = √(γ p0 / ρ0).
// Units: ρ0 [kg/m³], p0, p_bg [Pa], γ [-].
#include <algorithm>
#include <cmath>

#include "sphase/core/types.hpp"

namespace sphase {

struct TaitEos {
  Real rho0;        // reference density of the phase [kg/m³]
  Real gamma;       // polytropic exponent: 7 for liquids, 1.4 for a compressible gas [-]
  Real p0;          // reference pressure p0 = ρ0 c² / γ, shared by all phases [Pa]
  Real p_background;  // background pressure added to every phase [Pa]

  SPHASE_INLINE Real pressure(Real rho) const {
    const Real x = rho / rho0;
    if (gamma == 7) {  // the liquid exponent: by multiplication, pow() is the slow path
      const Real x2 = x * x;
      return p0 * (x * x2 * x2 * x2 - 1) + p_background;
    }
    return p0 * (std::pow(x, gamma) - 1) + p_background;
  }
  /// Inverse of pressure(): the density at which the phase has pressure p (0 below the
  /// pressure of zero density, p_bg − p0).
  Real density(Real p) const { return rho0 * std::pow(std::max((p - p_background) / p0 + 1, Real(0)), 1 / gamma); }
  /// Sound speed at the reference density [m/s].
  Real sound_speed() const { return std::sqrt(gamma * p0 / rho0); }
};

}  // namespace sphase
