#pragma once
// Continuity equation in the form of Colagrossi & Landrini (2003), paper eq. (11):
//   dρ_a/dt = ρ_a Σ_b u_ab · ∇_a W_ab V_b,   u_ab = u_a − u_b.
// For a wall particle u_b is the prescribed wall velocity. Units: u [m/s], ∇W [1/m^(D+1)], V [m^D].
#include "sphase/core/pair_term.hpp"

namespace sphase {

struct ContinuityColagrossi2003 {
  /// Σ_b contribution without the leading ρ_a (multiplied in once per particle).
  template <int D>
  SPHASE_INLINE static Real pair(const Vec<D>& u_ab, const Vec<D>& grad_w, Real vol_b) {
    return dot(u_ab, grad_w) * vol_b;
  }

  /// Pair-loop term: Σ_b u_ab·∇_a W_ab V_b for both particles of a fluid pair (b's sum has V_a:
  /// u_ba·∇_b W_ba = u_ab·∇_a W_ab), and for wall pairs with the wall velocity.
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::v, fluid_field::vol>;
    using wall_reads = FieldList<wall_field::v_wall, wall_field::vol>;
    using sums = SumList<sum::velocity_divergence>;

    struct Particle { Vec<D> v; Real vol; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::v>(i), f.template get<fluid_field::vol>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> grad = g.grad();
      const Vec<D> uab = a.v - b.v;
      return {Sums<D, sums>(ContinuityColagrossi2003::pair(uab, grad, b.vol)),
              Sums<D, sums>(ContinuityColagrossi2003::pair(uab, grad, a.vol))};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k, const PairGeometry<D>& g) const {
      return Sums<D, sums>(ContinuityColagrossi2003::pair(Vec<D>(a.v - w.template get<wall_field::v_wall>(k)), g.grad(),
                                                             w.template get<wall_field::vol>(k)));
    }
  };
};

}  // namespace sphase
