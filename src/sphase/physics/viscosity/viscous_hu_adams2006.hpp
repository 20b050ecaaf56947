#pragma once
// Multiphase viscous force of Hu & Adams (2006), paper eq. (16) read with V = 1/σ:
//   a_a = (1/m_a) Σ_b [2 μ_a μ_b/(μ_a + μ_b)] (V_a² + V_b²) (r_ab·∇_a W_ab)/(r_ab² + η²) u_ab,
// η = 0.01 h. r_ab·∇_a W_ab = r dW/dr < 0, so the force opposes the relative velocity.
// Lattice normalisation, as for heat conduction (physics/heat/conduction_cleary_monaghan1999.hpp):
// the particle mass is ρ0 dx^D while the number density of a uniform lattice is s0/dx^D with
// s0 = Σ_lattice W dx^D (kernels/kernels.hpp: lattice_kernel_sum), so V = 1/σ = dx^D/s0 and the
// pair's V_a² + V_b² is (1/s0)² too small: the operator's viscosity came out
// (Σ_lattice dx^D r² (dW/dr)/r / D)/s0² = 0.9974/1.0051² = 0.987 μ at h = 1.5 dx in 2-D with the
// Wendland C2 kernel (0.994 μ in 3-D), which showed as a 1 % overshoot of the Poiseuille profile.
// The fluid volumes enter as s0 V (dx^D on the lattice), which makes it 0.9974 μ; the wall
// particles already carry the lattice volume dx^D. The force stays antisymmetric.
// Units: μ [Pa s], V [m^D], r [m], u [m/s], m [kg] → a [m/s²].
#include "sphase/core/pair_term.hpp"

namespace sphase {

struct ViscousHuAdams2006 {
  /// Inter-particle viscosity: harmonic mean 2 μ_a μ_b/(μ_a + μ_b) [Pa s].
  SPHASE_INLINE static Real pair_viscosity(Real mu_a, Real mu_b) {
    const Real s = mu_a + mu_b;
    return s > 0 ? 2 * mu_a * mu_b / s : 0;
  }
  /// m_a a_a contribution of the pair; r_dwdr = r_ab · ∇_a W_ab, eta2 = (0.01 h)².
  template <int D>
  SPHASE_INLINE static Vec<D> pair_force(Real mu_ab, Real vol_a, Real vol_b, Real r_dot_gradw, Real r2, Real eta2,
                           const Vec<D>& u_ab) {
    return (mu_ab * (vol_a * vol_a + vol_b * vol_b) * r_dot_gradw / (r2 + eta2)) * u_ab;
  }

  /// Pair-loop term: fluid pairs with the harmonic-mean viscosity of the phase pair; no-slip
  /// wall pairs with the phase's viscosity and the wall's ghost velocity (free-slip walls: none).
  template <int D>
  struct Term {
    using reads = FieldList<fluid_field::v, fluid_field::vol, fluid_field::phase>;
    using wall_reads = FieldList<wall_field::v_ghost, wall_field::vol, wall_field::no_slip>;
    using sums = SumList<sum::force>;
    const Real* pair_mu;   // [phase_a * phases + phase_b] [Pa s]
    const Real* mu;        // per phase [Pa s]
    std::size_t phases;
    Real eta2;             // (0.01 h)² [m²]
    Real volume_scale = 1;  // s0, the lattice normalisation of the fluid volumes [-]

    struct Particle { Vec<D> v; Real vol; const Real* mu_row; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const std::int32_t ph = f.template get<fluid_field::phase>(i);
      return {f.template get<fluid_field::v>(i), volume_scale * f.template get<fluid_field::vol>(i),
              pair_mu + static_cast<std::size_t>(ph) * phases, ph};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> f = pair_force(a.mu_row[b.phase], a.vol, b.vol, g.r2 * g.f, g.r2, eta2, Vec<D>(a.v - b.v));
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k, const PairGeometry<D>& g) const {
      if (!w.template get<wall_field::no_slip>(k)) return {};
      return Sums<D, sums>(pair_force(mu[a.phase], a.vol, w.template get<wall_field::vol>(k), g.r2 * g.f, g.r2, eta2,
                                         Vec<D>(a.v - w.template get<wall_field::v_ghost>(k))));
    }
  };

  /// The same term with each particle's own viscosity (fluid_field::mu: a viscosity that
  /// follows the temperature): the pair takes the harmonic mean 2 μ_a μ_b/(μ_a + μ_b) of the
  /// two particles, a no-slip wall pair the fluid particle's μ_a.
  template <int D>
  struct ParticleTerm {
    using reads = FieldList<fluid_field::v, fluid_field::vol, fluid_field::mu>;
    using wall_reads = FieldList<wall_field::v_ghost, wall_field::vol, wall_field::no_slip>;
    using sums = SumList<sum::force>;
    Real eta2;              // (0.01 h)² [m²]
    Real volume_scale = 1;  // s0 [-]

    struct Particle { Vec<D> v; Real vol, mu; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::v>(i), volume_scale * f.template get<fluid_field::vol>(i), f.template get<fluid_field::mu>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> f = pair_force(pair_viscosity(a.mu, b.mu), a.vol, b.vol, g.r2 * g.f, g.r2, eta2, Vec<D>(a.v - b.v));
      return {Sums<D, sums>(f), Sums<D, sums>(-f)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k, const PairGeometry<D>& g) const {
      if (!w.template get<wall_field::no_slip>(k)) return {};
      return Sums<D, sums>(pair_force(a.mu, a.vol, w.template get<wall_field::vol>(k), g.r2 * g.f, g.r2, eta2,
                                         Vec<D>(a.v - w.template get<wall_field::v_ghost>(k))));
    }
  };
};

}  // namespace sphase
