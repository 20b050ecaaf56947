#pragma once
// Density by number-density summation, Hu & Adams (2006), paper eq. (14):
//   σ_a = Σ_b W_ab (self term included),  ρ_a = m_a σ_a,  V_a = 1/σ_a.
// Neighbours of either phase and wall particles (on the fluid lattice) count alike, so a phase's
// density does not feel the other phase's mass. Units: W [1/m^D], m [kg], ρ [kg/m³].
#include "sphase/core/pair_term.hpp"

namespace sphase {

struct NumberDensityHuAdams2006 {
  /// Accumulates the number density; the caller adds the self term W(0).
  SPHASE_INLINE static Real pair(Real w_ab) { return w_ab; }
  static Real density(Real mass, Real number_density) { return mass * number_density; }
  static Real volume(Real number_density) { return 1 / number_density; }

  /// Pair-loop term: σ over fluid pairs (each adds W to both), wall pairs and the self term.
  template <int D>
  struct Term {
    using reads = FieldList<>;
    using sums = SumList<sum::number_density>;
    Real w_self;  // W(0) [1/m^D]

    struct Particle {};
    SPHASE_INLINE Particle particle(const FluidView<D, reads>&, std::size_t) const { return {}; }
    SPHASE_INLINE Sums<D, sums> self(const Particle&) const { return Sums<D, sums>(NumberDensityHuAdams2006::pair(w_self)); }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle&, const Particle&, const PairGeometry<D>& g) const {
      const Real w = NumberDensityHuAdams2006::pair(g.w);
      return {Sums<D, sums>(w), Sums<D, sums>(w)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle&, const WallView<D, FieldList<>>&, std::size_t, const PairGeometry<D>& g) const {
      return Sums<D, sums>(NumberDensityHuAdams2006::pair(g.w));
    }
  };
};

}  // namespace sphase
