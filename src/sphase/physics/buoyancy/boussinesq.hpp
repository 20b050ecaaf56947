#pragma once
// Boussinesq buoyancy (paper eqs. 37-40; METHOD.md): the density is ρ0 everywhere except in
// the body force, which becomes
//   a_body = g (1 − β (T − T_ref))                      (with the weight),
//   a_body = −β (T − T_ref) g                           (weight left out: the uniform part ρ0 g
//                                                        is balanced by a hydrostatic pressure
//                                                        that does not drive the flow, and p is
//                                                        the deviation from it),
// so warmer fluid (T > T_ref, β > 0) rises. In the non-dimensional form (eq. 38) the buoyancy is
// Ra Pr T* along the vertical: g β ΔT = Ra Pr with a = L = ΔT = 1.
// Units: g [m/s²], β [1/K], T [K] → a [m/s²].
#include "sphase/core/types.hpp"

namespace sphase {

struct BoussinesqBuoyancy {
  /// Factor on g of a particle at temperature T: (1 − β (T − T_ref)), or −β (T − T_ref) without
  /// the weight (weight = 1 or 0).
  SPHASE_INLINE static Real factor(Real weight, Real beta, Real T, Real T_ref) { return weight - beta * (T - T_ref); }
};

}  // namespace sphase
