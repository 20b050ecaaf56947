#pragma once
// Multiphase pressure force of Hu & Adams (2006), paper eq. (15) read with the volume V = 1/σ:
//   a_a = −(1/m_a) Σ_b (p_a V_a² + p_b V_b²) ∇_a W_ab.
// Antisymmetric in a,b (m_a a_a = −m_b a_b), so total momentum is conserved to round-off.
// Units: p [Pa], V [m^D], m [kg], ∇W [1/m^(D+1)] → a [m/s²].
#include "sphase/core/types.hpp"

namespace sphase {

struct PressureHuAdams2006 {
  /// m_a a_a contribution of the pair (divide the sum by m_a).
  template <int D>
  static Vec<D> pair_force(Real p_a, Real vol_a, Real p_b, Real vol_b, const Vec<D>& grad_w) {
    return -(p_a * vol_a * vol_a + p_b * vol_b * vol_b) * grad_w;
  }
};

}  // namespace sphase
