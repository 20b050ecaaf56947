#pragma once
// Filter of the gauge projection's accumulated pressure: each step, after pⁿ⁺¹ = pⁿ + φ − μ ∇·u*
// (engine/schemes/isph_projection.hpp), the pressure is relaxed towards a linearly corrected
// Shepard average over the particles of its own phase,
//   p_a ← p_a + θ (p̄_a − p_a),
//   p̄_a = [Σ_b W_ab p_b − M_a · g_a] / Σ_b W_ab                 (b over a's phase, self included),
//   M_a = Σ_b W_ab (r_b − r_a),   g_a = A_a⁻¹ Σ_b V_b (p_b − p_a) ∇_a W_ab,
//   (A_a)_kj = Σ_b V_b ∂_k W_ab (r_b − r_a)_j,
// with 0 ≤ θ ≤ 1 (scheme.pressure_filter). g_a is the renormalised gradient (exact for a linear
// p), and subtracting its first-moment term makes p̄ exact for a linear p on any support: next
// to a wall or an interface, where the plain average of a sloping p is biased by O(h ∇p).
//
// Why: the gauge (incremental) projection adds to p each step the potential φ = L⁻¹ D(u*)/Δt of
// the compact Poisson operator L, while the velocity feels p through the wide pressure gradient
// G of the pressure term. Modes of p that D G barely sees but L does (the particle-to-particle
// sawtooth) are not driven back by the next solve; where D G is slightly negative on such a
// mode relative to L, the accumulation amplifies it. At density ratio 1000 this is a sawtooth
// along the liquid's top row that grew by about 1.4 % per step until the run collapsed
// (docs/projection.md). This is the decoupled-mode instability of approximate projections,
// which are stabilised with a filter of the pressure (cf. Almgren, Bell & Crutchfield 2000,
// SIAM J. Sci. Comput. 22:1139, on approximate projections; Ren, Liu & Zhang 2007, Commun.
// Comput. Phys. 2:746, a pressure filter against odd-even decoupling on collocated grids).
//
// Properties: a constant and a linear p are unchanged (the hydrostatic pressure of each phase,
// the level); on a lattice the sawtooth of spacing dx has g = 0 and a p̄ of at most half its
// amplitude, so it loses at least θ/2 of its amplitude per step.
// Averaging within one phase keeps a pressure jump at an interface (a drop's Laplace jump, the
// change of slope between liquid and gas). The walls take no part. Where A is singular (fewer
// than D independent neighbours of the phase) g = 0: the plain average.
// Units: p [Pa], W [1/m^D], V [m^D], ∇W [1/m^(D+1)] → g [Pa/m], p̄ [Pa].
#include <cmath>
#include <cstdint>

#include "sphase/core/pair_term.hpp"
#include "sphase/core/tensor.hpp"

namespace sphase {

namespace sum {
/// Σ_b W_ab p_b [Pa/m^D], Σ_b W_ab [1/m^D], M = Σ_b W_ab (r_b − r_a) [1/m^(D−1)],
/// Σ_b V_b (p_b − p_a) ∇_a W_ab [Pa/m] and A (row k: Σ_b V_b ∂_k W_ab (r_b − r_a)) [-], over a's phase.
struct phase_pressure_weight { template <int D> using type = Real; static constexpr std::string_view name = "phase_pressure_weight"; };
struct phase_weight { template <int D> using type = Real; static constexpr std::string_view name = "phase_weight"; };
struct phase_weight_moment { template <int D> using type = Vec<D>; static constexpr std::string_view name = "phase_weight_moment"; };
struct phase_pressure_gradient { template <int D> using type = Vec<D>; static constexpr std::string_view name = "phase_pressure_gradient"; };
struct phase_moment_matrix { template <int D> using type = Tensor<D>; static constexpr std::string_view name = "phase_moment_matrix"; };
}  // namespace sum

struct PressureFilterSamePhase {
  /// The filtered pressure of a particle from its sums.
  template <int D, class S>
  static Real filtered(Real p, const S& sum, Real theta) {
    const Real w = sum.template get<sum::phase_weight>();
    if (!(w > 0)) return p;
    const Vec<D> g = solve_rows(sum.template get<sum::phase_moment_matrix>(), sum.template get<sum::phase_pressure_gradient>());
    const Real pbar = (sum.template get<sum::phase_pressure_weight>() - dot(sum.template get<sum::phase_weight_moment>(), g)) / w;
    return p + theta * (pbar - p);
  }

  /// Pass over the kept fluid pairs.
  template <int D, class Kernel>
  struct Term {
    using reads = FieldList<fluid_field::p, fluid_field::vol, fluid_field::phase>;
    using sums = SumList<sum::phase_pressure_weight, sum::phase_weight, sum::phase_weight_moment, sum::phase_pressure_gradient,
                         sum::phase_moment_matrix>;
    Kernel kernel;
    Real w_self;  // W(0) [1/m^D]

    struct Particle { Real p, vol; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::p>(i), f.template get<fluid_field::vol>(i), f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE Sums<D, sums> self(const Particle& a) const {
      return Sums<D, sums>(a.p * w_self, w_self, Vec<D>{}, Vec<D>{}, Tensor<D>{});
    }
    // r = r_a − r_b, ∇_a W_ab = r f; for b, r_a − r_b = r and ∇_b W_ba = −r f.
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      if (a.phase != b.phase) return {Sums<D, sums>(), Sums<D, sums>()};
      Real w, f_over_r;
      kernel.value_and_derivative_over_r(std::sqrt(g.r2), w, f_over_r);
      const Vec<D> gw = g.grad();
      const Real dp = b.p - a.p;
      return {Sums<D, sums>(b.p * w, w, -w * g.r, (b.vol * dp) * gw, outer_gradient(-1.0 * g.r, b.vol * gw)),
              Sums<D, sums>(a.p * w, w, w * g.r, (a.vol * dp) * gw, outer_gradient(-1.0 * g.r, a.vol * gw))};
    }
  };
};

}  // namespace sphase
