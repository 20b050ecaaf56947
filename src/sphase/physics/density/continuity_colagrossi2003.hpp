#pragma once
// Continuity equation in the form of Colagrossi & Landrini (2003), paper eq. (11):
//   dρ_a/dt = ρ_a Σ_b u_ab · ∇_a W_ab V_b,   u_ab = u_a − u_b.
// For a wall particle u_b is the prescribed wall velocity. Units: u [m/s], ∇W [1/m^(D+1)], V [m^D].
#include "sphase/core/types.hpp"

namespace sphase {

struct ContinuityColagrossi2003 {
  /// Σ_b contribution without the leading ρ_a (multiplied in once per particle).
  template <int D>
  static Real pair(const Vec<D>& u_ab, const Vec<D>& grad_w, Real vol_b) {
    return dot(u_ab, grad_w) * vol_b;
  }
};

}  // namespace sphase
