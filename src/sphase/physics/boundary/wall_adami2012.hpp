#pragma once
// Generalized wall boundary condition of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057.
// For a wall particle w with fluid neighbours f (eqs. 22 and 27 of that paper):
//   p_w = [Σ_f p_f W_wf + (g − a_w) · Σ_f ρ_f r_wf W_wf] / Σ_f W_wf,   r_wf = r_w − r_f,
//   v̂_w = Σ_f v_f W_wf / Σ_f W_wf,   no-slip ghost velocity u_w = 2 v_wall − v̂_w.
// The wall enters the pressure and viscous terms with its lattice volume V_w. Free-slip walls
// exert no viscous stress. Units: p [Pa], ρ [kg/m³], r [m], g, a_w [m/s²], v [m/s].
#include <cstddef>

#include "sphase/core/pair_term.hpp"
#include "sphase/core/simulation_config.hpp"
#include "sphase/physics/buoyancy/boussinesq.hpp"
#include "sphase/physics/heat/conduction_cleary_monaghan1999.hpp"

namespace sphase {

template <int D>
struct WallAdami2012 {
  /// Sums over the fluid neighbours of one wall particle.
  struct Accumulator {
    Real sum_w = 0, sum_pw = 0;
    Vec<D> sum_rho_r_w{}, sum_vw{};

    SPHASE_INLINE void add(Real w, Real p_f, Real rho_f, const Vec<D>& r_wf, const Vec<D>& v_f) {
      sum_w += w;
      sum_pw += p_f * w;
      sum_rho_r_w += (rho_f * w) * r_wf;
      sum_vw += w * v_f;
    }
    /// Adds the sums of another accumulator (partial sums over different fluid particles).
    void merge(const Accumulator& o) {
      sum_w += o.sum_w;
      sum_pw += o.sum_pw;
      sum_rho_r_w += o.sum_rho_r_w;
      sum_vw += o.sum_vw;
    }
  };

  /// Wall pressure from the fluid, including the body force minus the wall's acceleration.
  static Real pressure(const Accumulator& acc, const Vec<D>& body_minus_wall_accel, Real p_empty) {
    if (acc.sum_w <= 0) return p_empty;
    return (acc.sum_pw + dot(body_minus_wall_accel, acc.sum_rho_r_w)) / acc.sum_w;
  }
  /// Ghost velocity for the viscous term: 2 v_wall − v̂_w on no-slip walls.
  static Vec<D> ghost_velocity(const Accumulator& acc, const Vec<D>& v_wall) {
    if (acc.sum_w <= 0) return v_wall;
    return 2.0 * v_wall - acc.sum_vw / acc.sum_w;
  }

  /// Pair-loop term (a scatter from the fluid side, engine/pair_loop.hpp WallScatterPass):
  /// each fluid particle adds its weight to the wall particle's sums over all phases (slot 0)
  /// and, in multiphase cases, over its own phase (slot 1 + phase).
  struct Term {
    using Accumulator = WallAdami2012::Accumulator;
    using reads = FieldList<fluid_field::p, fluid_field::rho, fluid_field::v, fluid_field::phase>;
    static constexpr std::size_t max_slots = kMaxPhases + 1;  // all phases + each phase
    bool per_phase;

    struct Particle { Real p, rho; Vec<D> v; std::size_t slot; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<fluid_field::p>(i), f.template get<fluid_field::rho>(i), f.template get<fluid_field::v>(i),
              1 + static_cast<std::size_t>(f.template get<fluid_field::phase>(i))};
    }
    /// g is the pair geometry from the fluid side (r = r_f − r_w): r_wf = −r.
    SPHASE_INLINE void scatter(const Particle& a, std::uint32_t, const PairGeometry<D>& g, Accumulator* wall_slots) const {
      const Vec<D> r_wf = -g.r;
      wall_slots[0].add(g.w, a.p, a.rho, r_wf, a.v);
      if (per_phase) wall_slots[a.slot].add(g.w, a.p, a.rho, r_wf, a.v);
    }
  };

  /// The same with heat transfer. The body force on each fluid particle is g φ_f with the
  /// Boussinesq factor φ_f = w − β (T_f − T_ref) (physics/buoyancy/boussinesq.hpp; φ = 1 with
  /// the weight and no Boussinesq term), less ρ_bal/ρ_f where the weight of the reference density
  /// ρ_bal is split off (physics/buoyancy/thermal_reference_density_szewc2011.hpp), so the weight
  /// term becomes g · Σ_f ρ_f φ_f r_wf W_wf with ρ_f φ_f = ρ_f (w − β (T_f − T_ref)) − ρ_bal;
  /// and slot 0 also sums the exchange weights of the wall particle (physics/heat/
  /// conduction_cleary_monaghan1999.hpp): Σ_f ω_wf T_f and Σ_f ω_wf, from which the adiabatic and
  /// fixed-flux sides take the offset that balances their heat.
  struct ThermalAccumulator : Accumulator {
    Real sum_omega_t = 0, sum_omega = 0;
    void merge(const ThermalAccumulator& o) {
      Accumulator::merge(o);
      sum_omega_t += o.sum_omega_t;
      sum_omega += o.sum_omega;
    }
  };
  struct ThermalTerm {
    using Accumulator = ThermalAccumulator;
    using reads = FieldList<fluid_field::x, fluid_field::p, fluid_field::rho, fluid_field::v, fluid_field::phase, fluid_field::T,
                            fluid_field::vol>;
    static constexpr std::size_t max_slots = Term::max_slots;
    bool per_phase;
    const Real* beta;  // per phase, 0 without the Boussinesq term [1/K]
    Real weight;       // 1, or 0 where the uniform weight is left out [-]
    const Real* rho_balanced;  // per phase, the density whose weight is split off (else 0) [kg/m³]
    ReferenceTemperature<D> t_ref;  // T_ref(x) [K]
    const Real* k;     // conductivity per phase [W/(m K)]
    Real eta2;         // (0.01 h)² [m²]
    const Real* wall_k;  // per wall particle, the conductivity it exchanges with (wall_field::conductivity) [W/(m K)]

    struct Particle { Real p, rho_phi; Vec<D> v; std::size_t slot; Real T, k, vol; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const std::int32_t ph = f.template get<fluid_field::phase>(i);
      const Real T = f.template get<fluid_field::T>(i);
      const Real phi = weight - beta[ph] * (T - t_ref.at(f.template get<fluid_field::x>(i)));
      const Real rho = f.template get<fluid_field::rho>(i);
      return {f.template get<fluid_field::p>(i), rho * phi - rho_balanced[ph], f.template get<fluid_field::v>(i),
              1 + static_cast<std::size_t>(ph), T, k[ph], f.template get<fluid_field::vol>(i)};
    }
    SPHASE_INLINE void scatter(const Particle& a, std::uint32_t w, const PairGeometry<D>& g, Accumulator* wall_slots) const {
      const Vec<D> r_wf = -g.r;
      wall_slots[0].add(g.w, a.p, a.rho_phi, r_wf, a.v);
      if (per_phase) wall_slots[a.slot].add(g.w, a.p, a.rho_phi, r_wf, a.v);
      // ω_wf = k̄ V_f (r·∇W)/(r² + η²) (conduction header), k̄ the pair's harmonic mean.
      const Real omega = ConductionClearyMonaghan1999::wall_weight(
          ConductionClearyMonaghan1999::pair_conductivity(a.k, wall_k[w]), a.vol, g.r2 * g.f, g.r2, eta2);
      wall_slots[0].sum_omega_t += omega * a.T;
      wall_slots[0].sum_omega += omega;
    }
  };
};

}  // namespace sphase
