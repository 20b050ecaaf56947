#pragma once
// Momentum-conserving surface tension: the capillary stress tensor of Lafaurie et al. (1994) in
// the SPH form of Hu & Adams (2006), J. Comput. Phys. 213:844, written like the pressure term:
//   m_a a_a = Σ_b (S_a V_a² + S_b V_b²) · ∇_a W_ab,   S = σ |n| (I/D − n̂ ⊗ n̂),
// with the interface normal n = ∇c̃ of the CSF passes (csf_morris2000.hpp: smoothed colour,
// eq. 26, Morris filtering). S is the surface stress σ δ_s (I − n̂ n̂) less the isotropic part
// σ δ_s (1 − 1/D) I, which vanishes on both sides of the interface and so leaves the pressure
// jump alone (Hu & Adams 2006). Across a circle ∫ (S_θθ − S_rr)/r dr = σ/R: the Laplace jump,
// without a curvature. Each pair adds equal and opposite forces: momentum is conserved.
// Units: σ [N/m], n [1/m], V [m^D], ∇W [1/m^(D+1)] → m_a a_a [N].
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

struct CapillaryStressHuAdams2006 {
  /// S·g for S = σ |n| (I/D − n̂ n̂), given σ|n| (times any scalar factor) and g.
  template <int D>
  SPHASE_INLINE static Vec<D> stress_dot(Real sigma_abs_n, const Vec<D>& unit_n, const Vec<D>& g) {
    return sigma_abs_n * (g * (Real(1) / D) - dot(unit_n, g) * unit_n);
  }
  /// m_a a_a contribution of the pair (−it to b).
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real sigma, Real abs_n_a, const Vec<D>& unit_n_a, Real vol_a, Real abs_n_b,
                                         const Vec<D>& unit_n_b, Real vol_b, const Vec<D>& grad_w) {
    return stress_dot(sigma * abs_n_a * vol_a * vol_a, unit_n_a, grad_w) + stress_dot(sigma * abs_n_b * vol_b * vol_b, unit_n_b, grad_w);
  }

  /// Force-pass term over the fluid pairs (walls carry no colour).
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::normal, fluid_field::unit_normal, fluid_field::vol>;
    using sums = SumList<sum::force>;
    Real sigma;  // [N/m]

    struct Particle { Vec<D> unit_n; Real abs_n, vol; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const Vec<D> u = f.template get<fluid_field::unit_normal>(i);
      return {u, dot(f.template get<fluid_field::normal>(i), u), f.template get<fluid_field::vol>(i)};  // |n| = n·n̂
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> f = pair_force(sigma, a.abs_n, a.unit_n, a.vol, b.abs_n, b.unit_n, b.vol, g.grad());
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
  };
};

}  // namespace sphase
