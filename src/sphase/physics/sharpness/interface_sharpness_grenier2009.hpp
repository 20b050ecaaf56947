#pragma once
// Interface-sharpness force, paper eq. (29) (after Grenier et al. 2009), in the volume form of
// the Hu & Adams pressure term (METHOD.md): for pairs of different phases only,
//   a_a = −(ε/m_a) Σ_{c_b ≠ c_a} (|p_a| V_a² + |p_b| V_b²) ∇_a W_ab.
// With ∇_a W_ab = r_ab (dW/dr)/r and dW/dr < 0 it pushes a away from b whatever the sign of the
// pressures: a short-range repulsion that keeps the phases from micro-mixing. Antisymmetric
// (m_a a_a = −m_b a_b), so momentum is conserved. ε is empirical (the paper: "changes with
// the type of fluid and the flow"). Units: ε [-], p [Pa], V [m^D], ∇W [1/m^(D+1)] → m_a a_a [N].
#include <cmath>
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

struct InterfaceSharpnessGrenier2009 {
  /// m_a a_a contribution of a pair of different phases (divide the sum by m_a).
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real epsilon, Real p_a, Real vol_a, Real p_b, Real vol_b, const Vec<D>& grad_w) {
    return -(epsilon * (std::abs(p_a) * vol_a * vol_a + std::abs(p_b) * vol_b * vol_b)) * grad_w;
  }

  /// Pair-loop term over fluid pairs (walls carry no phase interface).
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::p, fluid_field::vol, fluid_field::phase>;
    using sums = SumList<sum::force>;
    Real epsilon;  // [-]

    struct Particle { Real p, vol; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::p>(i), f.template get<fluid_field::vol>(i), f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      // Branch-free: ε is zeroed for pairs of one phase.
      const Real eps = a.phase != b.phase ? epsilon : Real(0);
      const Vec<D> f = pair_force(eps, a.p, a.vol, b.p, b.vol, g.grad());
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
  };
};

}  // namespace sphase
