#pragma once
// Multiphase pressure force of Hu & Adams (2006), paper eq. (15) read with the volume V = 1/σ:
//   a_a = −(1/m_a) Σ_b (p_a V_a² + p_b V_b²) ∇_a W_ab.
// Antisymmetric in a,b (m_a a_a = −m_b a_b), so total momentum is conserved to round-off.
// Units: p [Pa], V [m^D], m [kg], ∇W [1/m^(D+1)] → a [m/s²].
#include "sphase/core/pair_term.hpp"

namespace sphase {

struct PressureHuAdams2006 {
  /// m_a a_a contribution of the pair (divide the sum by m_a).
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real p_a, Real vol_a, Real p_b, Real vol_b, const Vec<D>& grad_w) {
    return -(p_a * vol_a * vol_a + p_b * vol_b * vol_b) * grad_w;
  }

  /// Pair-loop term: fluid pairs, and wall pairs with the wall pressure each phase sees
  /// (boundary/wall_adami2012.hpp) and the wall's lattice volume.
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::p, fluid_field::vol, fluid_field::phase>;
    using wall_reads = FieldList<wall_field::vol>;
    using sums = SumList<sum::force>;
    const Real* wall_pressure;  // [wall * phases + phase] [Pa]
    std::size_t phases;

    struct Particle { Real p, vol; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::p>(i), f.template get<fluid_field::vol>(i), f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> f = pair_force(a.p, a.vol, b.p, b.vol, g.grad());
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k, const PairGeometry<D>& g) const {
      const Real p_w = wall_pressure[k * phases + static_cast<std::size_t>(a.phase)];
      return Sums<D, sums>(pair_force(a.p, a.vol, p_w, w.template get<wall_field::vol>(k), g.grad()));
    }
  };
};

}  // namespace sphase
