#pragma once
// Weakly compressible multiphase SPH of Hu & Adams (2006) as used by Szewc & Pozorski: the
// shared passes (engine/schemes/multiphase_passes.hpp: density and pressure from the Tait
// equation of state per phase, eq. 31, walls, forces) and this scheme's integrator:
// kick–drift–kick velocity Verlet with one force evaluation per step (second order)
// [; with the continuity form the rate pass (eq. 11) inside the step; with shifting the drift
// adds the shift δr = −A h U Δt ∇C and carries u along with it; each particle keeps its heat],
// the specific enthalpy H kicked with the velocity (T = H/c), an adaptive step from the
// acoustic CFL, viscous, body-force, thermal and capillary limits. A conduction-only case
// (solids) keeps the particles still.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "sphase/engine/pair_loop.hpp"
#include "sphase/engine/particle_system.hpp"
#include "sphase/engine/schemes/multiphase_passes.hpp"
#include "sphase/physics/density/continuity_colagrossi2003.hpp"
#include "sphase/physics/shifting/particle_shifting_lind2012.hpp"

namespace sphase {

template <int D, class Kernel>
class WcsphHuAdams2006 {
 public:
  using Passes = MultiphasePasses<D, Kernel>;
  using VecD = Vec<D>;
  using System = ParticleSystem<D, Kernel>;
  using HaloFields = typename Passes::HaloFields;
  using Continuity = typename Passes::Continuity;
  using RatePass = PairPass<D, Pairs::List, Pairs::List, Continuity>;
  /// Largest shift per step, as a fraction of h (a safety limit; typical shifts are ~1e-3 h).
  static constexpr Real kShiftCap = 0.05;

  /// Fluid and wall fields: the passes' (the continuity form's ρ rate among them).
  static FieldMask fluid_fields(const SimulationConfig& cfg) { return Passes::fluid_fields(cfg); }
  static FieldMask wall_fields(const SimulationConfig& cfg) { return Passes::wall_fields(cfg); }
  static std::vector<HaloFields> halo_fields(const SimulationConfig& cfg) { return Passes::halo_fields(cfg); }

  WcsphHuAdams2006(const SimulationConfig& cfg, const Kernel& kernel) : passes_(cfg, kernel) {}

  void start(System& s) { passes_.start(s); }
  const std::vector<TaitEos>& eos() const { return passes_.eos(); }
  Real max_sound_speed() const { return passes_.max_sound_speed(); }
  VecD gravity_at(Real t) const { return passes_.gravity_at(t); }

  /// Density, pressure, wall fields and accelerations at the current positions.
  void evaluate(System& s) {
    s.update_lists();
    passes_.run_passes(s);
  }

  /// Advances `s` by one step of size s.dt (Störmer–Verlet):
  ///   u½ = uⁿ + ½Δt aⁿ;  xⁿ⁺¹ = xⁿ + Δt u½;  [continuity: ρⁿ⁺¹ = ρⁿ + Δt D(xⁿ, u½)];
  ///   aⁿ⁺¹ = a(xⁿ⁺¹, ρⁿ⁺¹, u½);  uⁿ⁺¹ = u½ + ½Δt aⁿ⁺¹.
  /// With the continuity form the density is advanced like a position, with the rate of the
  /// new half-step velocity; using the old rate instead makes the acoustic coupling of u and ρ
  /// a forward-Euler update, which is unconditionally unstable.
  StepScan step(System& s) {
    if (s.cfg.heat.conduction_only) return conduction_step(s);
    passes_.begin_step(s);  // boiling: the interface heat and the step's particle changes (queued)
    const Real dt = s.dt;
    const std::size_t n = s.fluid.size();
    VecD* x = s.fluid.x.data();
    VecD* v = s.fluid.v.data();
    const VecD* a = s.fluid.a.data();
    const auto heat = passes_.heat_kick(s.fluid, 0.5 * dt);
    std::uint64_t rate_pairs = 0;
    Real moved2 = 0;  // largest squared displacement since the last list build
    if (s.cfg.density == DensityMethod::Continuity) {
      const auto ctx = s.pair_context();
      RatePass rate;
      rate.prepare(ctx);
      const std::tuple<Continuity> terms{Continuity{}};
      Real* rho = s.fluid.rho.data();
      Real* drho = s.fluid.drho.data();
      #pragma omp parallel
      {
        #pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          v[i] += (0.5 * dt) * a[i];
          if (heat.on) heat.kick(i);
        }
        rate.run(ctx, terms, rate_finish(s.fluid));
        #pragma omp for schedule(static) reduction(max : moved2)
        for (std::size_t i = 0; i < n; ++i) {
          rho[i] += dt * drho[i];
          x[i] += dt * v[i];
          s.wrap_periodic(x[i]);
          moved2 = std::max(moved2, s.moved2(i));
        }
      }
      rate_pairs = rate.pairs();
    } else if (s.cfg.shifting == ShiftingKind::Fickian) {
      // δr = −A h U Δt ∇C (at most kShiftCap h), u carried along to first order; U the
      // largest speed at the start of the step (a function of the state: restarts bit for bit).
      Real vmax2 = 0;
      #pragma omp parallel for schedule(static) reduction(max : vmax2)
      for (std::size_t i = 0; i < n; ++i) vmax2 = std::max(vmax2, norm2(v[i]));
      const Real k_full = ParticleShiftingLind2012::coefficient(s.cfg.shifting_coefficient, s.kernel.h, std::sqrt(vmax2), dt);
      const Real cap = kShiftCap * s.kernel.h;
      const VecD* grad_c = s.fluid.shift.data();
      const VecD* dv = s.fluid.shift_dv.data();
      #pragma omp parallel for schedule(static) reduction(max : moved2)
      for (std::size_t i = 0; i < n; ++i) {
        v[i] += (0.5 * dt) * a[i];
        if (heat.on) heat.kick(i);
        const Real k = ParticleShiftingLind2012::factor(k_full, norm(grad_c[i]), cap);
        v[i] -= k * dv[i];
        x[i] += dt * v[i] - k * grad_c[i];
        s.wrap_periodic(x[i]);
        moved2 = std::max(moved2, s.moved2(i));
      }
    } else {
      #pragma omp parallel for schedule(static) reduction(max : moved2)
      for (std::size_t i = 0; i < n; ++i) {
        v[i] += (0.5 * dt) * a[i];
        if (heat.on) heat.kick(i);
        x[i] += dt * v[i];
        s.wrap_periodic(x[i]);
        moved2 = std::max(moved2, s.moved2(i));
      }
    }
    s.time += dt;
    ++s.steps;
    if (heat.on) s.heat_in += 0.5 * dt * s.heat_rate;  // the first half kick's heat
    s.apply_changes();  // the step's particle changes, at the drifted positions
    if (s.lists_stale(moved2)) s.rebuild_lists();
    passes_.run_passes(s);
    s.pairs += rate_pairs;
    if (heat.on) s.heat_in += 0.5 * dt * s.heat_rate;  // the second's
    return passes_.kick_and_scan(s, 0.5 * dt, speed_limit());
  }

  /// dρ/dt of the continuity form (eq. 11) at the current positions and velocities.
  void density_rate(System& s) {
    const auto ctx = s.pair_context();
    RatePass rate;
    rate.prepare(ctx);
    const std::tuple<Continuity> terms{Continuity{}};
    FluidSet<D>& f = s.fluid;
    #pragma omp parallel
    rate.run(ctx, terms, rate_finish(f));
  }

  /// The end-of-step scan without a kick (after construction or a restore).
  StepScan scan(System& s) { return passes_.kick_and_scan(s, 0, speed_limit()); }

  /// Next time step from the acoustic, viscous, body-force, thermal and capillary limits (and
  /// the case's maximum); a conduction-only case has the thermal limit alone.
  Real time_step(System& s, const StepScan& scan) const { return passes_.time_step_for(s, scan, max_sound_speed()); }

  /// The speed beyond which a run is unstable: the sound speed (a blow-up in WCSPH).
  Real speed_limit() const { return passes_.max_sound_speed(); }

 private:
  // dρ_a/dt = ρ_a Σ_b u_ab·∇_a W_ab V_b (eq. 11): the rate pass's finishing step.
  static auto rate_finish(FluidSet<D>& f) {
    return [rho = f.rho.data(), drho = f.drho.data()](std::size_t i, const auto& sum) {
      drho[i] = rho[i] * sum.template get<sum::velocity_divergence>();
    };
  }

  // A step of a conduction-only case: the particles stay where they are.
  StepScan conduction_step(System& s) {
    const Real dt = s.dt;
    const auto heat = passes_.heat_kick(s.fluid, 0.5 * dt);
    const std::size_t n = s.fluid.size();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) heat.kick(i);
    s.heat_in += 0.5 * dt * s.heat_rate;
    s.time += dt;
    ++s.steps;
    s.apply_changes();
    if (!s.lists_built) s.rebuild_lists();
    passes_.run_passes(s);
    s.heat_in += 0.5 * dt * s.heat_rate;
    return passes_.kick_and_scan(s, 0.5 * dt, speed_limit());
  }

  Passes passes_;
};

}  // namespace sphase
