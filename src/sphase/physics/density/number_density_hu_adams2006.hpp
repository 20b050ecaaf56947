#pragma once
// Density by number-density summation, Hu & Adams (2006), paper eq. (14):
//   σ_a = Σ_b W_ab (self term included),  ρ_a = m_a σ_a,  V_a = 1/σ_a.
// Neighbours of either phase and wall particles (on the fluid lattice) count alike, so a phase's
// density does not feel the other phase's mass. Units: W [1/m^D], m [kg], ρ [kg/m³].
#include "sphase/core/types.hpp"

namespace sphase {

struct NumberDensityHuAdams2006 {
  /// Accumulates the number density; the caller adds the self term W(0).
  static Real pair(Real w_ab) { return w_ab; }
  static Real density(Real mass, Real number_density) { return mass * number_density; }
  static Real volume(Real number_density) { return 1 / number_density; }
};

}  // namespace sphase
