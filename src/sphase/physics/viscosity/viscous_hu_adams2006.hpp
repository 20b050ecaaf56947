#pragma once
// Multiphase viscous force of Hu & Adams (2006), paper eq. (16) read with V = 1/σ:
//   a_a = (1/m_a) Σ_b [2 μ_a μ_b/(μ_a + μ_b)] (V_a² + V_b²) (r_ab·∇_a W_ab)/(r_ab² + η²) u_ab,
// η = 0.01 h. r_ab·∇_a W_ab = r dW/dr < 0, so the force opposes the relative velocity.
// Units: μ [Pa s], V [m^D], r [m], u [m/s], m [kg] → a [m/s²].
#include "sphase/core/types.hpp"

namespace sphase {

struct ViscousHuAdams2006 {
  /// Inter-particle viscosity: harmonic mean 2 μ_a μ_b/(μ_a + μ_b) [Pa s].
  static Real pair_viscosity(Real mu_a, Real mu_b) {
    const Real s = mu_a + mu_b;
    return s > 0 ? 2 * mu_a * mu_b / s : 0;
  }
  /// m_a a_a contribution of the pair; r_dwdr = r_ab · ∇_a W_ab, eta2 = (0.01 h)².
  template <int D>
  static Vec<D> pair_force(Real mu_ab, Real vol_a, Real vol_b, Real r_dot_gradw, Real r2, Real eta2,
                           const Vec<D>& u_ab) {
    return (mu_ab * (vol_a * vol_a + vol_b * vol_b) * r_dot_gradw / (r2 + eta2)) * u_ab;
  }
};

}  // namespace sphase
