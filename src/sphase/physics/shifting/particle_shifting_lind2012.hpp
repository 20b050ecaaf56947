#pragma once
// Fickian particle shifting of Lind et al. (2012), J. Comput. Phys. 231:1499, with the
// diffusion coefficient of Skillen et al. (2013), Comput. Methods Appl. Mech. Eng. 265:163:
//   δr_a = −D ∇C_a,   ∇C_a = Σ_b V_b ∇_a W_ab,   D = A h U Δt,
// C the particle concentration (its gradient vanishes on a uniform arrangement, walls included),
// A the case's coefficient (about 1-6), U the fluid's largest speed (as in the δ+-SPH form of
// Sun et al. 2017, so that slow regions are kept uniform too) and Δt the step. The particles
// move by δr on top of their velocity, which keeps them from the disordered arrangements of a
// weakly compressible fluid at a low background pressure: on those, the noise of the pair
// forces carries momentum across a shear flow like an extra viscosity (a buoyant flow between
// differentially heated plates came out 5-8 % too slow, docs/validation.md). The fields then
// follow the shifted particle to first order (Lind et al. eq. 13), φ_a += δr_a · ∇φ_a, with
//   ∇φ_a = Σ_b V_b (φ_b − φ_a) ∇_a W_ab
// for the velocity (φ = each component) and, with heat transfer, the specific enthalpy
// (wall particles: the ghost velocity of no-slip walls, none on free-slip ones; the enthalpy
// c_a T_w of the wall temperature). This term only sums ∇C, the velocity gradient and the
// enthalpy gradient; the integrator scales δr with D and applies it in its drift.
// Shifting neither conserves momentum nor heat exactly (the corrections are interpolations).
// Units: V [m^D], ∇W [1/m^(D+1)] → ∇C [1/m]; ∇u [1/s]; ∇H [J/(kg m)]; D [m²].
#include <array>
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

/// D × D tensor as D vectors: t.row[k] is ∂_k of a vector field.
template <int D>
struct Tensor {
  std::array<Vec<D>, D> row{};
  constexpr Tensor& operator+=(const Tensor& o) {
    for (int k = 0; k < D; ++k) row[static_cast<std::size_t>(k)] += o.row[static_cast<std::size_t>(k)];
    return *this;
  }
  /// (s · ∇) u = Σ_k s_k ∂_k u.
  constexpr Vec<D> along(const Vec<D>& s) const {
    Vec<D> out{};
    for (int k = 0; k < D; ++k) out += s[k] * row[static_cast<std::size_t>(k)];
    return out;
  }
};

namespace sum {
/// Σ_b V_b ∇_a W_ab, the gradient of the particle concentration [1/m].
struct concentration_gradient { template <int D> using type = Vec<D>; static constexpr std::string_view name = "concentration_gradient"; };
/// Σ_b V_b (u_b − u_a) ⊗ ∇_a W_ab, row k the derivative along axis k [1/s].
struct velocity_gradient { template <int D> using type = Tensor<D>; static constexpr std::string_view name = "velocity_gradient"; };
/// Σ_b V_b (H_b − H_a) ∇_a W_ab [J/(kg m)].
struct enthalpy_gradient { template <int D> using type = Vec<D>; static constexpr std::string_view name = "enthalpy_gradient"; };
}  // namespace sum

struct ParticleShiftingLind2012 {
  /// Tensor (u_b − u_a) ⊗ (V ∇W): row k = V ∂_k W (u_b − u_a).
  template <int D>
  SPHASE_INLINE static Tensor<D> outer(const Vec<D>& du, const Vec<D>& vgrad) {
    Tensor<D> t;
    for (int k = 0; k < D; ++k) t.row[static_cast<std::size_t>(k)] = vgrad[k] * du;
    return t;
  }

  /// D = A h U Δt [m²].
  SPHASE_INLINE static Real coefficient(Real a, Real h, Real speed, Real dt) { return a * h * speed * dt; }
  /// The factor k of δr = −k ∇C for a particle: D, or less where |δr| would exceed cap (the
  /// velocity and enthalpy corrections take the same k: the fields follow the limited shift).
  SPHASE_INLINE static Real factor(Real d, Real grad_c_norm, Real cap) { return d * grad_c_norm > cap ? cap / grad_c_norm : d; }

  /// Pair-loop term (joins the force pass). Heat: also the enthalpy gradient.
  template <int D, bool Heat>
  struct Term;

  template <int D>
  struct Term<D, false> {
    using reads = FieldList<fluid_field::v, fluid_field::vol>;
    using wall_reads = FieldList<wall_field::v_ghost, wall_field::vol, wall_field::no_slip>;
    using sums = SumList<sum::concentration_gradient, sum::velocity_gradient>;

    struct Particle { Vec<D> v; Real vol; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::v>(i), f.template get<fluid_field::vol>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> gw = g.grad();  // ∇_a W_ab = −∇_b W_ba
      const Vec<D> du = b.v - a.v;
      return {Sums<D, sums>(b.vol * gw, outer(du, Vec<D>(b.vol * gw))),
              Sums<D, sums>(-a.vol * gw, outer(du, Vec<D>(a.vol * gw)))};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k,
                                          const PairGeometry<D>& g) const {
      const Vec<D> vgw = w.template get<wall_field::vol>(k) * g.grad();
      const Real no_slip = w.template get<wall_field::no_slip>(k) ? 1 : 0;  // free-slip walls: no velocity
      return Sums<D, sums>(vgw, outer(Vec<D>(no_slip * (w.template get<wall_field::v_ghost>(k) - a.v)), vgw));
    }
  };

  template <int D>
  struct Term<D, true> {
    using reads = FieldList<fluid_field::v, fluid_field::vol, fluid_field::H, fluid_field::phase>;
    using wall_reads = FieldList<wall_field::v_ghost, wall_field::vol, wall_field::no_slip, wall_field::T>;
    using sums = SumList<sum::concentration_gradient, sum::velocity_gradient, sum::enthalpy_gradient>;
    const Real* heat_capacity;  // per phase [J/(kg K)]

    struct Particle { Vec<D> v; Real vol, H, c; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::v>(i), f.template get<fluid_field::vol>(i), f.template get<fluid_field::H>(i),
              heat_capacity[f.template get<fluid_field::phase>(i)]};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> gw = g.grad();
      const Vec<D> du = b.v - a.v;
      const Real dh = b.H - a.H;
      return {Sums<D, sums>(b.vol * gw, outer(du, Vec<D>(b.vol * gw)), (dh * b.vol) * gw),
              Sums<D, sums>(-a.vol * gw, outer(du, Vec<D>(a.vol * gw)), (dh * a.vol) * gw)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k,
                                          const PairGeometry<D>& g) const {
      const Vec<D> vgw = w.template get<wall_field::vol>(k) * g.grad();
      const Real no_slip = w.template get<wall_field::no_slip>(k) ? 1 : 0;  // free-slip walls: no velocity
      return Sums<D, sums>(vgw, outer(Vec<D>(no_slip * (w.template get<wall_field::v_ghost>(k) - a.v)), vgw),
                           (a.c * w.template get<wall_field::T>(k) - a.H) * vgw);
    }
  };
};

}  // namespace sphase
