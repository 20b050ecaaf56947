#pragma once
// The part of the Newtonian viscous stress that the pairwise term of Hu & Adams (2006)
// (viscous_hu_adams2006.hpp) leaves out where the viscosity jumps between phases. The stress
//   τ = μ (∇u + (∇u)ᵀ) − (2/D) μ (∇·u) I
// has the divergence
//   ∇·τ = ∇·(μ ∇u) + (∇u)ᵀ·∇μ − (2/D) (∇·u) ∇μ + (1 − 2/D) μ ∇(∇·u),
// with (∇u)_ik = ∂u_i/∂x_k. The pairwise term approximates ∇·(μ ∇u) (its harmonic-mean
// viscosity carries the shear stress across a jump). This term adds the next two, which vanish
// wherever μ is uniform and act only at an interface between phases of different viscosity:
//   f_a = (∇u_a)ᵀ·∇μ_a − (2/D) (∇·u_a) ∇μ_a   [N/m³],
// so that the normal viscous stress 2 μ ∂u_n/∂n and the shear stress's μ ∂u_n/∂s part jump with
// μ as the interface conditions require. The last part, μ ∇(∇·u) (1 − 2/D), is zero in 2-D and
// in 3-D of the order of the weakly compressible fluid's density changes: left out. SPH gradients
// over the fluid neighbours (walls add nothing to ∇μ; the jump meets a wall only at a contact line):
//   ∇u_a = Σ_b V_b (u_b − u_a) ⊗ ∇_a W_ab,   ∇μ_a = 2 Σ_b V_b (μ_ab − μ_a) ∇_a W_ab,
// μ_ab the pairwise term's harmonic mean. ∇μ_a is the viscosity gradient that the pairwise term
// itself implies: for a linear u its sum is (∇u)·[2 Σ_b V_b (μ_ab − μ_a) ∇_a W_ab]/ρ_a, i.e.
// ∇μ·∇u with this ∇μ (μ_ab − μ_a → −½ r_ab·∇μ for a smooth μ, so it is ∇μ in the continuum).
// With the same ∇μ, a rigid rotation, which has no stress, feels no force at each particle, not
// only in sum: with Σ_b V_b (μ_b − μ_a) ∇_a W_ab instead (the same integral across the jump, 2 [μ]
// per pair of particles on either side, but split evenly rather than mostly onto the viscous
// side as the harmonic mean splits it) the particles on either side of the jump felt opposite
// forces of the size of the pairwise term's (tests/unit/test_viscosity_jump.cpp).
// a_a = f_a / ρ_a. Not pairwise antisymmetric: momentum is conserved only to the accuracy of the
// gradients (the force integrates to Σ_a V_a f_a, which vanishes in the continuum limit).
// The volumes are those of the pairwise term, the number-density volumes times the lattice
// kernel sum s0 (viscous_hu_adams2006.hpp), so that ∇μ stays the gradient the pairwise term
// implies and the rigid rotation stays force-free.
// Units: μ [Pa s], u [m/s], V [m^D], ∇W [1/m^(D+1)] → ∇u [1/s], ∇μ [Pa s/m], f [N/m³].
#include <cstdint>
#include <string_view>

#include "sphase/core/pair_term.hpp"
#include "sphase/core/tensor.hpp"

namespace sphase {

namespace sum {
/// 2 Σ_b V_b (μ_ab − μ_a) ∇_a W_ab [Pa s/m].
struct viscosity_gradient { template <int D> using type = Vec<D>; static constexpr std::string_view name = "viscosity_gradient"; };
}  // namespace sum

struct ViscosityJumpStress {
  /// f = (∇u)ᵀ·∇μ − (2/D) (∇·u) ∇μ [N/m³].
  template <int D>
  SPHASE_INLINE static Vec<D> force_density(const Tensor<D>& grad_u, const Vec<D>& grad_mu) {
    return grad_u.transpose_along(grad_mu) - (Real(2) / D) * grad_u.trace() * grad_mu;
  }

  /// Gradient pass over the kept fluid pairs, after the density pass (it needs the volumes).
  template <int D>
  struct GradientTerm {
    using reads = FieldList<fluid_field::v, fluid_field::vol, fluid_field::phase>;
    using sums = SumList<sum::velocity_gradient, sum::viscosity_gradient>;
    const Real* pair_mu;  // harmonic mean per phase pair [phase_a * phases + phase_b] [Pa s]
    std::size_t phases;
    Real volume_scale = 1;  // s0: the volumes as the pairwise term normalises them [-]

    struct Particle { Vec<D> v; Real vol, mu; const Real* mu_row; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const std::int32_t ph = f.template get<fluid_field::phase>(i);
      const Real* row = pair_mu + static_cast<std::size_t>(ph) * phases;
      return {f.template get<fluid_field::v>(i), volume_scale * f.template get<fluid_field::vol>(i), row[ph], row, ph};
    }
    // ∇_b W_ba = −∇_a W_ab: b gets (u_a − u_b) ⊗ (−∇_a W_ab) V_a = (u_b − u_a) ⊗ ∇_a W_ab V_a, and
    // 2 (μ_ab − μ_b) (−∇_a W_ab) V_a.
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> gw = g.grad();
      const Vec<D> du = b.v - a.v;
      const Real mu_ab = a.mu_row[b.phase];
      const Vec<D> gb = b.vol * gw, ga = a.vol * gw;
      return {Sums<D, sums>(outer_gradient(du, gb), (2 * (mu_ab - a.mu)) * gb),
              Sums<D, sums>(outer_gradient(du, ga), (2 * (b.mu - mu_ab)) * ga)};
    }
  };
};

}  // namespace sphase
