#pragma once
// Multiphase pressure force with the density-weighted inter-particle pressure of Hu & Adams
// (2009) and Adami, Hu & Adams (2012, eq. 5):
//   a_a = −(1/m_a) Σ_b (V_a² + V_b²) p̃_ab ∇_a W_ab,   p̃_ab = (ρ_b p_a + ρ_a p_b) / (ρ_a + ρ_b).
// Across an interface of large density ratio p̃_ab is close to the lighter phase's pressure, so a
// gas particle does not feel the hydrostatic pressure variation inside the neighbouring liquid
// (with eq. 15 it does, and is accelerated by ~ρ_liquid/ρ_gas · g). Within one phase it reduces
// to ½(p_a + p_b)(V_a² + V_b²). Antisymmetric: momentum is conserved to round-off.
//
// Difference form (`difference`, what `particles.pressure_term = "difference"` gives with two or
// more phases): the same sum less p_a Σ_b (V_a² + V_b²) ∇_a W_ab, the zeroth-order part that
// vanishes on a lattice and in the continuum but not on an arrangement the flow has deformed by
// less than a spacing:
//   a_a = −(1/m_a) Σ_b (V_a² + V_b²) (p̃_ab − p_a) ∇_a W_ab,   p̃_ab − p_a = ρ_a (p_b − p_a)/(ρ_a + ρ_b),
// computed from the difference p_b − p_a (no cancellation of the pressure level). Within one
// phase it is −(1/ρ_a) Σ_b V_b (p_b − p_a) ∇_a W_ab (V_a ≈ V_b), the difference form of Monaghan
// (1992) (pressure_difference_monaghan1992.hpp): a uniform pressure exerts no force on any
// arrangement, so the pressure level is no elastic stiffness of the deformed lattice (with the
// symmetric form a small-amplitude Rayleigh–Taylor mode grows 8.6 % too slowly at 120 particles
// per wavelength, with this form 0.5 %: docs/validation.md). Across an interface the weight
// ρ_a/(ρ_a + ρ_b) keeps what the density weighting does: a gas particle hardly feels the liquid's
// pressure gradient (weight ~ρ_gas/ρ_liquid), a liquid particle takes the gas neighbour's
// difference in full. Not antisymmetric: momentum is conserved to the accuracy of the gradient;
// there is no restoring force on disorder, so the case needs particle shifting
// (io/case_config.cpp). A capillary oscillation is worse with it (docs/validation.md, the
// oscillating drop): the symmetric form stays the default.
// Units: p [Pa], ρ [kg/m³], V [m^D], ∇W [1/m^(D+1)] → m_a a_a [N].
#include "sphase/core/pair_term.hpp"
#include "sphase/physics/eos/tait.hpp"

namespace sphase {

struct PressureDensityWeightedAdami2012 {
  SPHASE_INLINE static Real interparticle_pressure(Real p_a, Real rho_a, Real p_b, Real rho_b) {
    return (rho_b * p_a + rho_a * p_b) / (rho_a + rho_b);
  }
  /// m_a a_a contribution of the pair (divide the sum by m_a).
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real p_a, Real rho_a, Real vol_a, Real p_b, Real rho_b, Real vol_b,
                           const Vec<D>& grad_w) {
    return -((vol_a * vol_a + vol_b * vol_b) * interparticle_pressure(p_a, rho_a, p_b, rho_b)) * grad_w;
  }
  /// The difference form's m_a a_a: −(V_a² + V_b²) ρ_a (p_b − p_a)/(ρ_a + ρ_b) ∇_a W_ab, from the
  /// difference itself (no cancellation of the pressure level; exactly 0 for a uniform pressure).
  template <int D>
  SPHASE_INLINE static Vec<D> difference_force(Real p_a, Real rho_a, Real vol_a, Real p_b, Real rho_b, Real vol_b,
                                               const Vec<D>& grad_w) {
    return -((vol_a * vol_a + vol_b * vol_b) * (rho_a * (p_b - p_a) / (rho_a + rho_b))) * grad_w;
  }

  /// Pair-loop term: fluid pairs, and wall pairs with the wall pressure each phase sees and the
  /// wall density for the pair from that pressure through a's EOS (Adami et al. 2012), or, with
  /// no EOS (the projection schemes, incompressible), a's own density.
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::p, fluid_field::rho, fluid_field::vol, fluid_field::phase>;
    using wall_reads = FieldList<wall_field::vol>;
    using sums = SumList<sum::force>;
    const Real* wall_pressure;  // [wall * phases + phase] [Pa]
    std::size_t phases;
    const TaitEos* eos;         // per phase; nullptr: the wall takes ρ_a
    bool difference = false;    // the difference form (a run-time choice)

    struct Particle { Real p, rho, vol; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::p>(i), f.template get<fluid_field::rho>(i), f.template get<fluid_field::vol>(i),
              f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      if (difference) {
        const Vec<D> grad = g.grad();
        return {Sums<D, sums>(difference_force(a.p, a.rho, a.vol, b.p, b.rho, b.vol, grad)),
                Sums<D, sums>(difference_force(b.p, b.rho, b.vol, a.p, a.rho, a.vol, Vec<D>(-grad)))};
      }
      const Vec<D> f = pair_force(a.p, a.rho, a.vol, b.p, b.rho, b.vol, g.grad());
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k, const PairGeometry<D>& g) const {
      const Real p_w = wall_pressure[k * phases + static_cast<std::size_t>(a.phase)];
      const Real rho_w = eos ? eos[a.phase].density(p_w) : a.rho;
      const Real vol_w = w.template get<wall_field::vol>(k);
      if (difference) return Sums<D, sums>(difference_force(a.p, a.rho, a.vol, p_w, rho_w, vol_w, g.grad()));
      return Sums<D, sums>(pair_force(a.p, a.rho, a.vol, p_w, rho_w, vol_w, g.grad()));
    }
  };
};

}  // namespace sphase
