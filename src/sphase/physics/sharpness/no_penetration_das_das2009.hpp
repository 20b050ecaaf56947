#pragma once
// No-penetration force of Das & Das (2009) between particles of different phases, paper eq. (30):
//   a_a = (ε/m_a) Σ_{c_b ≠ c_a} (P_d⁶ − P_d⁴) r_ab / r_ab²  where P_d = h/r_ab ≥ 1 (r_ab ≤ h), else 0.
// A short-range repulsion (along r_ab = r_a − r_b, away from b), the alternative to eq. (29).
// Written with P_d² = h²/r² (no square root); antisymmetric, so momentum is conserved.
// Units: ε [N m] (per unit depth in 2-D: [N]), r [m], m [kg] → a [m/s²].
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

struct NoPenetrationDasDas2009 {
  /// m_a a_a contribution of a pair of different phases at r_ab (r² = |r_ab|² > 0), h² = h·h.
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real epsilon, Real h2, const Vec<D>& r_ab, Real r2) {
    const Real pd2 = h2 / r2;
    const Real s = pd2 >= 1 ? epsilon * pd2 * pd2 * (pd2 - 1) / r2 : Real(0);
    return s * r_ab;
  }

  /// Pair-loop term over fluid pairs (walls carry no phase interface).
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::phase>;
    using sums = SumList<sum::force>;
    Real epsilon;  // [N m]
    Real h2;       // h² [m²]

    struct Particle { std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Real eps = a.phase != b.phase ? epsilon : Real(0);  // branch-free: zero for pairs of one phase
      const Vec<D> f = pair_force(eps, h2, g.r, g.r2);
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
  };
};

}  // namespace sphase
