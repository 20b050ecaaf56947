#pragma once
// Continuum surface force (CSF) of Brackbill et al. (1992) in the SPH form of Morris (2000),
// paper eqs. (25)-(28), between the two phases of one phase pair with coefficient σ. Colour
// c_b = 1 for particles of the pair's first phase, 0 for the second (eq. 22). Three passes:
//   smoothed colour (eq. 25)  c̃_a = Σ_b c_b W_ab V_b, taken in the Shepard form
//                             Σ_b c_b W_ab / Σ_b W_ab (fluid particles, self included), i.e. with
//                             V_b ≈ V_a = 1/Σ_b W_ab: exactly 0 or 1 away from the interface
//                             and free of the walls (which carry no colour); in the density pass,
//                             which has W.
//   normal (eq. 26)           n_a = Σ_b (c̃_b − c̃_a) ∇_a W_ab V_b (METHOD.md: no leading ρ_a) [1/m];
//                             reliable where |n_a| > ε/h (Morris 2000; ε ≈ 0.01), else n_a = 0;
//                             n̂_a = n_a/|n_a| where reliable, else 0.
//   curvature (eq. 27)        κ_a = −Σ_b N_b (n̂_b − n̂_a)·∇_a W_ab V_b / Σ_b N_b W_ab V_b [1/m],
//                             N_b = 1 where b's normal is reliable: the normalisation over the
//                             reliable neighbours keeps κ from being underestimated at the edge
//                             of the transition zone (Morris 2000); κ_a = 0 where a's own
//                             normal is unreliable.
//   force (eq. 28, δ_s = |n|) a_a = (σ/ρ_a) κ_a n_a, i.e. m_a a_a = σ κ_a n_a V_a [N].
// n points from the second phase into the first, so that κ > 0 where the first phase is convex
// (a drop of it) and the force points to the centre of curvature whichever phase is inside.
// Units: σ [N/m] (per unit depth in 2-D: [N/m] likewise), W [1/m^D], V [m^D], ∇W [1/m^(D+1)].
#include <cmath>
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

struct CsfMorris2000 {
  /// Smoothed colour from the colour-weighted and the plain fluid number densities.
  static Real smoothed_colour(Real colour_weight, Real fluid_weight) { return fluid_weight > 0 ? colour_weight / fluid_weight : 0; }

  /// A normal is reliable where |n| > ε/h (Morris 2000).
  template <int D>
  static bool reliable(const Vec<D>& n, Real epsilon, Real h) { return norm2(n) * h * h > epsilon * epsilon; }

  /// Curvature from the reliable neighbours' divergence sum and weight (0 where none is reliable).
  static Real curvature(Real normal_divergence, Real reliable_weight) {
    return reliable_weight > 0 ? -normal_divergence / reliable_weight : 0;
  }

  /// m_a a_a of eq. (28) with δ_s = |n|: σ κ n V [N].
  template <int D>
  SPHASE_INLINE static Vec<D> force(Real sigma, Real kappa, const Vec<D>& n, Real vol) { return (sigma * kappa * vol) * n; }

  /// Colour sums of one phase pair (a, b): Σ_b c_b W_ab and Σ_b W_ab over the neighbours of the
  /// pair's two phases (a neighbour of a third phase counts in neither), and the self term. In
  /// the density pass (the first pair) or a pass of its own over the kept pairs (the others).
  /// With two phases every neighbour is of the pair: Σ_b W_ab over all.
  template <int D>
  struct ColourTerm {
    using reads = FieldList<fluid_field::phase>;
    using sums = SumList<sum::colour_weight, sum::fluid_weight>;
    static constexpr bool needs_fluid_w = true;  // the pass keeps W for the curvature pass
    std::int32_t colour_phase;  // the pair's first phase: c = 1
    std::int32_t other_phase;   // its second phase: c = 0
    Real w_self;                // W(0) [1/m^D]

    struct Particle { Real c, in; };  // colour, and 1 for a particle of the pair's phases
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const std::int32_t ph = f.template get<fluid_field::phase>(i);
      return {ph == colour_phase ? Real(1) : Real(0), ph == colour_phase || ph == other_phase ? Real(1) : Real(0)};
    }
    SPHASE_INLINE Sums<D, sums> self(const Particle& a) const { return Sums<D, sums>(a.c * w_self, w_self); }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      return {Sums<D, sums>(b.c * g.w, b.in * g.w), Sums<D, sums>(a.c * g.w, a.in * g.w)};
    }
  };

  /// Normal pass (eq. 26) over the kept fluid pairs.
  template <int D>
  struct NormalTerm {
    using reads = FieldList<fluid_field::colour, fluid_field::vol>;
    using sums = SumList<sum::colour_gradient>;

    struct Particle { Real c, vol; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::colour>(i), f.template get<fluid_field::vol>(i)};
    }
    // ∇_b W_ba = −∇_a W_ab, so b's sum gets (c̃_a − c̃_b)(−∇_a W_ab) V_a.
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> dg = (b.c - a.c) * g.grad();
      return {Sums<D, sums>(b.vol * dg), Sums<D, sums>(a.vol * dg)};
    }
  };

  /// Curvature pass (eq. 27 with the Morris normalisation) over the kept fluid pairs, with the
  /// W the density pass kept.
  template <int D>
  struct CurvatureTerm {
    using reads = FieldList<fluid_field::unit_normal, fluid_field::vol>;
    using sums = SumList<sum::normal_divergence, sum::reliable_weight>;
    static constexpr bool needs_fluid_w = true;
    Real w_self;  // W(0) [1/m^D]

    struct Particle { Vec<D> n; Real nv; };  // n̂ and N V (V where reliable, else 0)
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const Vec<D> n = f.template get<fluid_field::unit_normal>(i);
      return {n, norm2(n) > 0 ? f.template get<fluid_field::vol>(i) : Real(0)};
    }
    SPHASE_INLINE Sums<D, sums> self(const Particle& a) const { return Sums<D, sums>(Real(0), a.nv * w_self); }
    // b's sum: N_a (n̂_a − n̂_b)·∇_b W_ba V_a = N_a (n̂_b − n̂_a)·∇_a W_ab V_a.
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Real div = dot(Vec<D>(b.n - a.n), g.grad());
      return {Sums<D, sums>(b.nv * div, b.nv * g.w), Sums<D, sums>(a.nv * div, a.nv * g.w)};
    }
  };

  /// Force pass: the CSF force as a per-particle term (no pair part), σ κ n V of every phase
  /// pair the particle belongs to, summed in the interface passes (fluid_field::surface_force).
  template <int D>
  struct ForceTerm {
    using reads = FieldList<fluid_field::surface_force>;
    using sums = SumList<sum::force>;

    struct Particle { Vec<D> f; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::surface_force>(i)};
    }
    SPHASE_INLINE Sums<D, sums> self(const Particle& a) const { return Sums<D, sums>(a.f); }
  };
};

}  // namespace sphase
