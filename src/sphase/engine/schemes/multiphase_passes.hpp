#pragma once
// The passes the multiphase schemes share (Hu & Adams 2006 as used by Szewc & Pozorski): the
// particles' properties per phase, the plan of passes a case selects, and one evaluation of
// them at the current positions. The weakly compressible scheme (engine/schemes/
// wcsph_hu_adams2006.hpp) and the projection schemes (engine/schemes/isph_projection.hpp) each
// hold one and add their integrator; neither reaches into the other.
//   density   number density σ (eq. 14) → ρ, V [, p: Tait per phase, eq. 31]; keeps the pairs
//             [continuity form: V = m/ρ, p]
//             [surface tension: and the smoothed colour (eq. 25); then the interface normal
//             (eq. 26) and the curvature (eq. 27) over the kept pairs]
//             [full viscous stress: ∇u and ∇μ over the kept pairs → the viscosity-jump force
//             density (physics/viscosity/viscosity_jump_stress.hpp), added in the core finish]
//   [gradient ∇T for the corrected conduction, over the kept pairs]
//   walls     wall pressure and ghost velocity (Adami, Hu & Adams 2012), per phase
//   forces    the core pass: pressure (eq. 15, density-weighted, or the difference form; none
//             in a projection scheme) and viscous (eq. 16) fused → a = F/m + g (− settling
//             damping) [× buoyancy factor]
//             [sharpness (eq. 29 or 30): a pass of its own, a += F/m]
//             [surface tension: CSF (eq. 28, per particle) or the capillary stress of Hu &
//             Adams 2006: a pass of its own, a += F/m]
//             [heat conduction (eq. 19, or corrected): a pass of its own, dH/dt = Q/m]
//             [particle shifting's gradients (Lind et al. 2012): a pass of its own]
//             all over the pairs the density pass kept (continuity: the lists)
// The non-Boussinesq form (Szewc et al. 2011) enters the equation of state instead of the
// body force. A conduction-only case (solids) runs the density, wall and conduction passes
// only. The case's choices make the plan of passes once, when the object is built
// (force_plan, for_each_force_pass); each pass is compiled once, so the compiled passes grow
// with the number of options, not with their combinations. The pair loops never branch on
// the choices (the finishes test the plan once per particle). Also here, shared by the
// integrators: the enthalpy kick (T = H/c), the end-of-step scans and the time-step limits.
#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "sphase/cases/expression.hpp"
#include "sphase/engine/pair_loop.hpp"
#include "sphase/engine/particle_system.hpp"
#include "sphase/engine/schemes/boiling.hpp"
#include "sphase/physics/body_force/gravity.hpp"
#include "sphase/physics/boundary/frozen_solid_adami2012.hpp"
#include "sphase/physics/boundary/wall_adami2012.hpp"
#include "sphase/physics/density/continuity_colagrossi2003.hpp"
#include "sphase/physics/density/number_density_hu_adams2006.hpp"
#include "sphase/physics/buoyancy/boussinesq.hpp"
#include "sphase/physics/buoyancy/thermal_reference_density_szewc2011.hpp"
#include "sphase/physics/eos/tait.hpp"
#include "sphase/physics/heat/conduction_cleary_monaghan1999.hpp"
#include "sphase/physics/heat/conduction_cleary_monaghan1999_corrected.hpp"
#include "sphase/physics/heat/enthalpy_law_cleary2006.hpp"
#include "sphase/physics/pressure/pressure_density_weighted_adami2012.hpp"
#include "sphase/physics/pressure/pressure_difference_monaghan1992.hpp"
#include "sphase/physics/pressure/pressure_hu_adams2006.hpp"
#include "sphase/physics/sharpness/interface_sharpness_grenier2009.hpp"
#include "sphase/physics/viscosity/viscosity_jump_stress.hpp"
#include "sphase/physics/shifting/particle_shifting_lind2012.hpp"
#include "sphase/physics/sharpness/no_penetration_das_das2009.hpp"
#include "sphase/physics/surface_tension/capillary_stress_hu_adams2006.hpp"
#include "sphase/physics/surface_tension/csf_morris2000.hpp"
#include "sphase/physics/material/property_law_piecewise_linear.hpp"
#include "sphase/physics/material/viscosity_pseudo_fluid_solid.hpp"
#include "sphase/physics/viscosity/viscous_hu_adams2006.hpp"

namespace sphase {

/// What the end of a step found: the largest speed² and acceleration² (for the next time
/// step) and the first particle that failed the stability checks (size() if none).
struct StepScan {
  Real vmax2 = 0, amax2 = 0;
  Real nu_max = 0;     // largest μ_i/ρ0 over the particles whose viscosity follows the temperature (else 0)
  Real alpha_max = 0;  // largest k_i/(ρ0 c) where a conductivity follows the temperature (else 0)
  std::size_t first_bad = std::numeric_limits<std::size_t>::max();
};

template <int D, class Kernel>
class MultiphasePasses {
 public:
  using VecD = Vec<D>;
  using System = ParticleSystem<D, Kernel>;

  // Terms, by pass.
  using NumberDensity = NumberDensityHuAdams2006::Term<D>;
  using Continuity = ContinuityColagrossi2003::Term<D>;
  using WallExtrapolation = typename WallAdami2012<D>::Term;
  using Pressure = PressureHuAdams2006::Term<D>;
  using PressureWeighted = PressureDensityWeightedAdami2012::Term<D>;
  using PressureDifference = PressureDifferenceMonaghan1992::Term<D>;
  using Viscous = ViscousHuAdams2006::Term<D>;
  using ViscousParticle = ViscousHuAdams2006::ParticleTerm<D>;  // each particle's own μ (a viscosity law μ(T))
  using JumpGradient = ViscosityJumpStress::GradientTerm<D>;
  using Sharpness = InterfaceSharpnessGrenier2009::Term<D>;
  using Conduction = ConductionClearyMonaghan1999::Term<D>;
  using ConductionParticle = ConductionClearyMonaghan1999::ParticleTerm<D>;  // each particle's own k (a law k(T))
  using ConductionCorrected = ConductionClearyMonaghan1999Corrected::Term<D>;
  using TemperatureGradient = ConductionClearyMonaghan1999Corrected::GradientTerm<D>;
  using NoPenetration = NoPenetrationDasDas2009::Term<D>;
  using Colour = CsfMorris2000::ColourTerm<D>;
  using Normal = CsfMorris2000::NormalTerm<D>;
  using Curvature = CsfMorris2000::CurvatureTerm<D>;
  using SurfaceTension = CsfMorris2000::ForceTerm<D>;
  using CapillaryStress = CapillaryStressHuAdams2006::Term<D>;
  using Shifting = ParticleShiftingLind2012::Term<D>;
  using ShiftingInterfaces = ParticleShiftingLind2012::Term<D, true>;

  // Passes.
  using DensityPass = PairPass<D, Pairs::ListKeep, Pairs::ListKeep, NumberDensity>;
  using StatePass = PairPass<D, Pairs::None, Pairs::ListKeep>;  // continuity: keeps the wall pairs
  using WallPass = WallScatterPass<D, WallExtrapolation>;
  using WallExtrapolationThermal = typename WallAdami2012<D>::ThermalTerm;  // with heat transfer
  template <Pairs FluidSrc, class... Terms> using ForcePass = PairPass<D, FluidSrc, Pairs::Kept, Terms...>;
  // Surface tension: the density pass also sums the colour; normals and curvature over the kept pairs.
  using ColourDensityPass = PairPass<D, Pairs::ListKeep, Pairs::ListKeep, NumberDensity, Colour>;
  using TemperatureGradientPass = PairPass<D, Pairs::Kept, Pairs::None, TemperatureGradient>;  // corrected conduction
  using NormalPass = PairPass<D, Pairs::Kept, Pairs::None, Normal>;
  using ColourPass = PairPass<D, Pairs::Kept, Pairs::None, Colour>;  // the colour of a second (third, ...) phase pair
  using CurvaturePass = PairPass<D, Pairs::Kept, Pairs::None, Curvature>;
  // The full viscous stress: ∇u and ∇μ over the kept pairs, before the force pass.
  using JumpGradientPass = PairPass<D, Pairs::Kept, Pairs::None, JumpGradient>;
  // Frozen particles (solid_treatment = "frozen"): their wall pressure and every particle's solid
  // neighbours, over the density pass's kept pairs, after its pressure.
  using FrozenSolid = typename FrozenSolidAdami2012::template Term<D, Kernel>;
  using FrozenSolidPass = PairPass<D, Pairs::Kept, Pairs::Kept, FrozenSolid>;
  using InterfaceFields = FieldList<fluid_field::colour, fluid_field::normal, fluid_field::unit_normal, fluid_field::curvature>;

  /// Fluid fields the scheme uses: its terms' declarations and the integrator's own (x, v, a,
  /// mass, id; drho with the continuity form).
  static FieldMask fluid_fields(const SimulationConfig& cfg) {
    FieldMask m = FieldList<fluid_field::x, fluid_field::v, fluid_field::a, fluid_field::mass, fluid_field::rho,
                            fluid_field::vol, fluid_field::p, fluid_field::phase, fluid_field::id>::mask;
    m |= NumberDensity::reads::mask | WallExtrapolation::reads::mask | force_reads(cfg).fluid;
    if (cfg.density == DensityMethod::Continuity) m |= Continuity::reads::mask | FieldList<fluid_field::drho>::mask;
    if (cfg.heat.enabled) m |= FieldList<fluid_field::T, fluid_field::H, fluid_field::dHdt>::mask;
    if (force_plan(cfg).phase_change) m |= FieldList<fluid_field::liquid_fraction>::mask;
    if (force_plan(cfg).frozen) m |= FrozenSolid::reads::mask | FieldList<fluid_field::liquid_fraction>::mask;
    if (corrected_conduction(cfg)) m |= FieldList<fluid_field::grad_T>::mask;
    if (cfg.has_surface_tension()) m |= Colour::reads::mask | Normal::reads::mask | Curvature::reads::mask | InterfaceFields::mask;
    if (cfg.shifting == ShiftingKind::Fickian) m |= FieldList<fluid_field::shift, fluid_field::shift_dv>::mask;
    if (cfg.viscous_term == ViscousTerm::FullStress) m |= JumpGradient::reads::mask | FieldList<fluid_field::viscous_jump>::mask;
    m |= Boiling<D, Kernel>::fluid_fields(cfg);
    return m;
  }
  /// Wall fields: all, less the thermal ones without heat transfer.
  static FieldMask wall_fields(const SimulationConfig& cfg) {
    using namespace wall_field;
    const FieldMask all = WallSet<D>::all_fields & ~FieldList<gauge, correction>::mask;  // projection schemes only
    if (cfg.heat.enabled) return all;
    return all & ~FieldList<T, q, conductivity, n_in, thermal_side>::mask;
  }

  /// Fields read by each pass of a step (density, walls, forces) that an earlier stage of the
  /// step wrote (the integrator: x, v [, ρ]; the density pass: ρ, V, p; the wall pass: the wall
  /// pressure and ghost velocity), plus the positions: what halo copies of neighbouring
  /// particles must carry before that pass. Derived from the terms' declarations.
  struct HaloFields { FieldMask fluid = 0, walls = 0; };
  static std::vector<HaloFields> halo_fields(const SimulationConfig& cfg) {
    using namespace fluid_field;
    const ForcePlan plan = force_plan(cfg);
    const bool continuity = !plan.kept;
    FieldMask changed = FieldList<x, v>::mask | (continuity ? FieldList<rho, drho>::mask : 0) |
                        (cfg.heat.enabled ? FieldList<T, H>::mask : 0);
    FieldMask changed_walls = 0;
    std::vector<HaloFields> out;
    auto pass = [&](FieldMask reads, FieldMask wall_reads, FieldMask writes, FieldMask wall_writes) {
      out.push_back({FieldList<x>::mask | (reads & changed), wall_reads & changed_walls});
      changed |= writes;
      changed_walls |= wall_writes;
    };
    const bool tension = plan.tension != TensionForm::None;
    pass(continuity ? FieldMask{0} : NumberDensity::reads::mask | (tension ? Colour::reads::mask : 0), 0,
         continuity ? FieldList<vol, p>::mask : FieldList<rho, vol, p>::mask | (tension ? FieldList<colour>::mask : 0), 0);
    if (plan.frozen) pass(FrozenSolid::reads::mask, 0, FieldList<p, frozen>::mask, 0);
    if (cfg.boiling.enabled) pass(Boiling<D, Kernel>::Term::reads::mask, 0, FieldList<interface_conductance, vapour_normal>::mask, 0);
    if (plan.heat == HeatForm::Corrected) pass(TemperatureGradient::reads::mask, 0, FieldList<grad_T>::mask, 0);
    if (tension) {
      pass(Normal::reads::mask, 0, FieldList<normal, unit_normal>::mask, 0);
      if (plan.tension == TensionForm::Csf) pass(Curvature::reads::mask, 0, FieldList<curvature>::mask, 0);
    }
    if (plan.full_stress) pass(JumpGradient::reads::mask, 0, FieldList<viscous_jump>::mask, 0);
    pass(cfg.heat.enabled ? WallExtrapolationThermal::reads::mask : WallExtrapolation::reads::mask, 0, 0,
         FieldList<wall_field::p, wall_field::v_ghost>::mask);
    for_each_force_pass(plan, [&]<Pairs, Pairs, class First, class... Rest>() {
      const FieldMask writes = std::is_same_v<First, Conduction> || std::is_same_v<First, ConductionCorrected> ||
                                       std::is_same_v<First, ConductionParticle>
                                   ? FieldList<dHdt>::mask
                               : std::is_same_v<First, Shifting> || std::is_same_v<First, ShiftingInterfaces> ? FieldList<shift, shift_dv>::mask
                                                                                                               : FieldList<a>::mask;
      pass((First::reads::mask | ... | Rest::reads::mask),
           (detail::WallReadsOf<First>::type::mask | ... | detail::WallReadsOf<Rest>::type::mask), writes, 0);
    });
    return out;
  }

  MultiphasePasses(const SimulationConfig& cfg, const Kernel& kernel) : eta2_(1e-4 * kernel.h * kernel.h), boiling_(cfg, kernel) {
    SPHASE_REQUIRE(!cfg.phases.empty(), "no phases defined");
    SPHASE_REQUIRE(cfg.phases.size() <= kMaxPhases, "at most " << kMaxPhases << " phases are supported");
    const PhaseConfig& ref = cfg.phases[cfg.reference_phase];
    const Real p0 = ref.density * cfg.sound_speed * cfg.sound_speed / ref.gamma;
    for (const auto& ph : cfg.phases) {
      eos_.push_back(TaitEos{ph.density, ph.gamma, p0, cfg.background_pressure});
      mu_.push_back(ph.viscosity);
      c_max_ = std::max(c_max_, eos_.back().sound_speed());
      nu_max_ = std::max(nu_max_, ph.viscosity / ph.density);
    }
    for (std::size_t a = 0; a < mu_.size(); ++a)
      for (std::size_t b = 0; b < mu_.size(); ++b) mu_pair_.push_back(ViscousHuAdams2006::pair_viscosity(mu_[a], mu_[b]));
    for (int d = 0; d < D; ++d) gravity_.g[d] = cfg.gravity.empty() ? 0 : cfg.gravity[d];
    gravity_.ramp_time = cfg.gravity_ramp_time;
    w_self_ = kernel.value(0);
    viscous_volume_scale_ = lattice_kernel_sum<D>(kernel, cfg.dx);  // physics/viscosity/viscous_hu_adams2006.hpp
    plan_ = force_plan(cfg);
    if (plan_.particle_viscosity) {
      // One law per phase; a phase of constant viscosity is a one-point law.
      for (const auto& ph : cfg.phases) {
        law_points_.push_back(ph.viscosity_follows_temperature() ? ph.law_temperature : std::vector<Real>{0});
        law_points_.push_back(ph.viscosity_follows_temperature() ? ph.law_viscosity : std::vector<Real>{ph.viscosity});
      }
      for (std::size_t q = 0; q < cfg.phases.size(); ++q) {
        viscosity_law_.push_back({law_points_[2 * q].data(), law_points_[2 * q + 1].data(), law_points_[2 * q].size()});
        const PhaseConfig& ph = cfg.phases[q];
        pseudo_solid_.push_back(ph.solid_is_pseudo_fluid() ? ViscosityPseudoFluidSolid::of(ph.viscosity, ph.viscosity_solid)
                                                           : ViscosityPseudoFluidSolid{});
      }
    }
    if (plan_.particle_conductivity) {
      for (const auto& ph : cfg.phases) {
        k_law_points_.push_back(ph.conductivity_follows_temperature() ? ph.k_law_temperature : std::vector<Real>{0});
        k_law_points_.push_back(ph.conductivity_follows_temperature() ? ph.k_law_conductivity : std::vector<Real>{ph.conductivity});
        // The smaller heat capacity of the two states bounds the diffusivity of either.
        inv_rho_c_.push_back(1 / (ph.density * (ph.changes_phase() ? std::min(ph.heat_capacity, ph.heat_capacity_solid) : ph.heat_capacity)));
        k_solid_.push_back(ph.changes_phase() ? ph.conductivity_solid : ph.conductivity);
      }
      for (std::size_t q = 0; q < cfg.phases.size(); ++q)
        conductivity_law_.push_back({k_law_points_[2 * q].data(), k_law_points_[2 * q + 1].data(), k_law_points_[2 * q].size()});
    }
    if (cfg.has_surface_tension()) {
      // Each pair with σ > 0; the capillary time step from the pair of the largest σ/ρ_min.
      for (const SurfaceTensionConfig& st : cfg.surface_tension) {
        if (!(st.coefficient > 0)) continue;
        tension_pairs_.push_back({st.phase_a, st.phase_b, st.coefficient});
        const Real rho_min = std::min(cfg.phases[st.phase_a].density, cfg.phases[st.phase_b].density);
        if (sigma_ == 0 || st.coefficient * tension_rho_min_ > sigma_ * rho_min) {
          sigma_ = st.coefficient;
          tension_rho_min_ = rho_min;
        }
      }
    }
    if (cfg.heat.enabled) {
      const HeatConfig& heat = cfg.heat;
      for (const auto& ph : cfg.phases) {
        k_.push_back(ph.conductivity);
        enthalpy_law_.push_back(ph.changes_phase() ? EnthalpyLawCleary2006::melting(ph.heat_capacity, ph.heat_capacity_solid, ph.latent_heat,
                                                                                    ph.solidus, ph.liquidus)
                                                   : EnthalpyLawCleary2006::sensible(ph.heat_capacity));
        beta_boussinesq_.push_back(heat.buoyancy == HeatConfig::Buoyancy::Boussinesq ? ph.expansion : 0);
        beta_reference_.push_back(heat.buoyancy == HeatConfig::Buoyancy::ReferenceDensity ? ph.expansion : 0);
        // Non-Boussinesq without the weight: ρ0 g and its hydrostatic pressure are split off.
        rho_balanced_.push_back(heat.buoyancy == HeatConfig::Buoyancy::ReferenceDensity && !heat.weight ? ph.density : 0);
        if (ph.conductivity > 0) diffusion_time_ = std::min(diffusion_time_, ph.density * ph.heat_capacity / ph.conductivity);
      }
      for (Real ka : k_)
        for (Real kb : k_) k_pair_.push_back(ConductionClearyMonaghan1999::pair_conductivity(ka, kb));
      weight_ = heat.buoyancy == HeatConfig::Buoyancy::Boussinesq && !heat.weight ? 0 : 1;
      volume_scale2_ = ConductionClearyMonaghan1999::volume_scale2<D>(kernel, cfg.dx);
      reference_density_ = heat.buoyancy == HeatConfig::Buoyancy::ReferenceDensity;
      t_ref_ = ReferenceTemperature<D>::from(heat);
      const std::vector<std::string> vars = D == 2 ? std::vector<std::string>{"x", "y", "t"}
                                                   : std::vector<std::string>{"x", "y", "z", "t"};
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
          const ThermalWallConfig& w = heat.walls[d][side];
          wall_temperature_.push_back(w.kind == ThermalWallConfig::Kind::Temperature
                                          ? cases::Expression::parse(w.temperature, vars)
                                          : cases::Expression::parse("0", vars));
          fixed_temperature_.push_back(w.kind == ThermalWallConfig::Kind::Temperature);
        }
    }
  }

  /// Sets the walls' thermal fields from the case (after the particles are built).
  void start(System& s) {
    boiling_.start(s);
    if (!s.cfg.heat.enabled) return;
    if (plan_.frozen) std::fill(s.fluid.frozen.begin(), s.fluid.frozen.end(), 0);  // frozen by the first evaluation's rule
    // The particles' state from their enthalpy: T [, μ, f_l, k] (only where a property follows
    // it: otherwise T stays as the case gave it).
    if (plan_.phase_change || plan_.particle_viscosity || plan_.particle_conductivity) {
      HeatKick state = heat_kick(s.fluid, 1);
      for (std::size_t i = 0; i < s.fluid.size(); ++i) state.update(i);
    }
    WallSet<D>& w = s.walls;
    for (std::size_t k = 0; k < w.size(); ++k) {
      const int side = w.thermal_side[k];
      const ThermalWallConfig* c = side >= 0 ? &s.cfg.heat.walls[side / 2][side % 2] : nullptr;
      w.q[k] = c && c->kind == ThermalWallConfig::Kind::HeatFlux ? c->heat_flux : 0;
    }
  }

  const std::vector<TaitEos>& eos() const { return eos_; }
  Real max_sound_speed() const { return c_max_; }
  VecD gravity_at(Real t) const { return gravity_.at(t); }

  /// The force passes a case runs, chosen once from the case when the scheme is built (run
  /// time, never per particle or pair). Every flow case has the core pass: its pressure form
  /// and the viscous term fused into one traversal (the pair geometry is shared, and every
  /// benchmark case runs this pass alone). Each optional family is a pass of its own over the
  /// same pairs, compiled once: the number of compiled force passes is the sum of the options,
  /// not the product of their combinations (docs/architecture.md).
  enum class PressureForm : std::uint8_t { Projection, HuAdams, Weighted, Difference };  // Projection: the scheme's own
  enum class SharpnessForm : std::uint8_t { None, Grenier, Das };
  enum class TensionForm : std::uint8_t { None, Csf, Stress };
  enum class HeatForm : std::uint8_t { None, Conduction, Corrected };
  enum class ShiftForm : std::uint8_t { None, Plain, Interfaces };
  struct ForcePlan {
    bool flow = true;   // false: conduction only (solids), no force passes
    bool kept = true;   // fluid pairs kept by the density pass (summation), else the lists (continuity)
    bool full_stress = false;  // the viscosity-jump gradients before the forces
    bool particle_viscosity = false;  // a phase's viscosity follows the temperature or its state (a pseudo-fluid solid): μ per particle
    bool particle_conductivity = false;  // a phase's conductivity follows the temperature or its state: k per particle
    bool phase_change = false;  // a phase melts and solidifies: the liquid fraction per particle
    bool frozen = false;  // its solid is held in place as frozen particles (a flow case)
    PressureForm pressure = PressureForm::HuAdams;
    SharpnessForm sharpness = SharpnessForm::None;
    TensionForm tension = TensionForm::None;
    HeatForm heat = HeatForm::None;
    ShiftForm shift = ShiftForm::None;
  };

  /// The corrected conduction (one phase and number-density summation, io/case_config.cpp):
  /// its temperature gradient is a pass over the density pass's kept pairs, before the forces.
  static bool corrected_conduction(const SimulationConfig& cfg) {
    return cfg.heat.enabled && !cfg.heat.conduction_only && cfg.heat.conduction == HeatConfig::Conduction::ClearyMonaghan1999Corrected;
  }

  static ForcePlan force_plan(const SimulationConfig& cfg) {
    ForcePlan p;
    p.kept = cfg.density == DensityMethod::Summation;
    const bool interfaces = cfg.phases.size() > 1;
    if (cfg.heat.enabled) p.heat = corrected_conduction(cfg) ? HeatForm::Corrected : HeatForm::Conduction;
    for (const auto& ph : cfg.phases) {
      p.phase_change = p.phase_change || (cfg.heat.enabled && ph.changes_phase());
      p.particle_conductivity = p.particle_conductivity || (cfg.heat.enabled && (ph.conductivity_follows_temperature() || ph.changes_phase()));
    }
    SPHASE_REQUIRE(!(p.particle_conductivity && p.heat == HeatForm::Corrected), "internal: the corrected conduction with a conductivity law");
    if (cfg.heat.enabled && cfg.heat.conduction_only) {
      p.flow = false;
      return p;
    }
    p.full_stress = cfg.viscous_term == ViscousTerm::FullStress && p.kept;
    for (const auto& ph : cfg.phases) p.frozen = p.frozen || (cfg.heat.enabled && ph.solid_freezes());
    SPHASE_REQUIRE(!p.frozen || (p.kept && !interfaces && cfg.shifting == ShiftingKind::None),
                   "internal: frozen particles with several phases, the continuity form or shifting");
    for (const auto& ph : cfg.phases)
      p.particle_viscosity = p.particle_viscosity || (cfg.heat.enabled && (ph.viscosity_follows_temperature() || ph.solid_is_pseudo_fluid()));
    SPHASE_REQUIRE(!(p.particle_viscosity && p.full_stress), "internal: the full viscous stress with a viscosity law");
    // The difference form: with one phase Monaghan's (no interface terms); with several the
    // density-weighted term in its difference form (a run-time flag of that term).
    const bool monaghan = cfg.pressure_term == PressureTerm::Difference && !interfaces;
    if (cfg.projection_scheme()) p.pressure = PressureForm::Projection;
    else if (monaghan) p.pressure = PressureForm::Difference;
    else if (cfg.pressure_term != PressureTerm::HuAdams2006) p.pressure = PressureForm::Weighted;
    if (!monaghan && cfg.interface_sharpness > 0)
      p.sharpness = cfg.sharpness_model == SimulationConfig::SharpnessModel::DasDas2009 ? SharpnessForm::Das : SharpnessForm::Grenier;
    // Surface tension with the summation density only (its colour joins the density pass).
    if (!monaghan && p.kept && cfg.has_surface_tension())
      p.tension = cfg.surface_tension_model == SurfaceTensionModel::CapillaryStressHuAdams2006 ? TensionForm::Stress : TensionForm::Csf;
    if (cfg.shifting == ShiftingKind::Fickian) p.shift = interfaces ? ShiftForm::Interfaces : ShiftForm::Plain;
    // Refused in io/case_config.cpp; a plan that reaches here otherwise is a bug.
    SPHASE_REQUIRE(p.shift == ShiftForm::None || (p.kept && p.pressure != PressureForm::Projection),
                   "internal: particle shifting with the continuity form or a projection scheme");
    SPHASE_REQUIRE(p.heat != HeatForm::Corrected || (p.kept && !interfaces), "internal: the corrected conduction with several phases");
    return p;
  }

  /// Calls f.template operator()<FluidPairs, WallPairs, Terms...>() for each force pass of the
  /// plan, in the order they run: the one list from which the passes' fields, halo fields,
  /// runs and pair counts all follow. A pass adds to a, dH/dt or the shift fields (its
  /// finish, run_force_pass).
  template <class F>
  static void for_each_force_pass(const ForcePlan& p, F&& f) {
    constexpr Pairs K = Pairs::Kept, L = Pairs::List, N = Pairs::None;
    if (p.flow) {
      // The pressure form with the viscous term of the phase tables or of each particle's μ.
      auto with_src = [&]<class... T>() {
        if (p.kept) f.template operator()<K, K, T...>();
        else f.template operator()<L, K, T...>();
      };
      auto core = [&]<class... P>() {
        if (p.particle_viscosity) with_src.template operator()<P..., ViscousParticle>();
        else with_src.template operator()<P..., Viscous>();
      };
      switch (p.pressure) {
        case PressureForm::Projection:
          if (p.particle_viscosity) f.template operator()<K, K, ViscousParticle>();
          else f.template operator()<K, K, Viscous>();
          break;
        case PressureForm::HuAdams: core.template operator()<Pressure>(); break;
        case PressureForm::Weighted: core.template operator()<PressureWeighted>(); break;
        case PressureForm::Difference: core.template operator()<PressureDifference>(); break;
      }
      auto fluid_only = [&]<class T>() {
        if (p.kept) f.template operator()<K, N, T>();
        else f.template operator()<L, N, T>();
      };
      if (p.sharpness == SharpnessForm::Grenier) fluid_only.template operator()<Sharpness>();
      if (p.sharpness == SharpnessForm::Das) fluid_only.template operator()<NoPenetration>();
      if (p.tension == TensionForm::Csf) f.template operator()<N, N, SurfaceTension>();  // per particle: self only
      if (p.tension == TensionForm::Stress) f.template operator()<K, N, CapillaryStress>();
    }
    if (p.heat == HeatForm::Conduction && !p.particle_conductivity) {
      if (p.kept) f.template operator()<K, K, Conduction>();
      else f.template operator()<L, K, Conduction>();
    }
    if (p.heat == HeatForm::Conduction && p.particle_conductivity) {
      if (p.kept) f.template operator()<K, K, ConductionParticle>();
      else f.template operator()<L, K, ConductionParticle>();
    }
    if (p.heat == HeatForm::Corrected) f.template operator()<K, K, ConductionCorrected>();
    if (p.shift == ShiftForm::Plain) f.template operator()<K, K, Shifting>();
    if (p.shift == ShiftForm::Interfaces) f.template operator()<K, K, ShiftingInterfaces>();
  }

  /// Fluid and wall fields read by the force passes the case selects.
  static HaloFields force_reads(const SimulationConfig& cfg) {
    HaloFields r;
    for_each_force_pass(force_plan(cfg), [&]<Pairs, Pairs, class... T>() {
      r.fluid |= (FieldMask{0} | ... | T::reads::mask);
      r.walls |= (FieldMask{0} | ... | detail::WallReadsOf<T>::type::mask);
    });
    return r;
  }



  /// The same with sound speed c: with c = 0 (a projection scheme) the CFL limit is the
  /// advective one, h/|u|max, named "advective".
  Real time_step_for(System& s, const StepScan& scan, Real c) const {
    const Real h = s.kernel.h;
    Real dt = std::numeric_limits<Real>::infinity();
    if (s.cfg.heat.enabled && plan_.particle_conductivity) {
      // The particles' own diffusivities k_i/(ρ0 c) where a conductivity follows the temperature.
      if (scan.alpha_max > 0) {
        dt = s.cfg.thermal_factor * h * h / scan.alpha_max;
        s.limit = StepLimit::Thermal;
      }
    } else if (s.cfg.heat.enabled && diffusion_time_ < std::numeric_limits<Real>::infinity()) {
      // Explicit diffusion: dt <= factor h² / a with a = k/(ρ c) the largest diffusivity.
      dt = s.cfg.thermal_factor * h * h * diffusion_time_;
      s.limit = StepLimit::Thermal;
    }
    if (s.cfg.heat.conduction_only) {
      if (s.cfg.dt_max > 0 && s.cfg.dt_max < dt) { dt = s.cfg.dt_max; s.limit = StepLimit::Maximum; }
      return dt;
    }
    const Real da = s.cfg.cfl * h / (c + std::sqrt(scan.vmax2));
    if (da < dt) { dt = da; s.limit = c > 0 ? StepLimit::Acoustic : StepLimit::Advective; }
    // The particles' own μ/ρ0 where a viscosity follows the temperature; else the phases'.
    const Real nu_max = plan_.particle_viscosity ? scan.nu_max : nu_max_;
    if (nu_max > 0) {
      const Real dv = s.cfg.viscous_factor * h * h / nu_max;
      if (dv < dt) { dt = dv; s.limit = StepLimit::Viscous; }
    }
    if (scan.amax2 > 0) {
      const Real df = s.cfg.force_factor * std::sqrt(h / std::sqrt(scan.amax2));
      if (df < dt) { dt = df; s.limit = StepLimit::BodyForce; }
    }
    if (sigma_ > 0) {  // capillary waves: Δt ≤ 0.25 √(ρ_min h³ / (2π σ)) (Brackbill et al. 1992)
      const Real dc = 0.25 * std::sqrt(tension_rho_min_ * h * h * h / (2 * pi * sigma_));
      if (dc < dt) { dt = dc; s.limit = StepLimit::Capillary; }
    }
    if (s.cfg.dt_max > 0 && s.cfg.dt_max < dt) { dt = s.cfg.dt_max; s.limit = StepLimit::Maximum; }
    return dt;
  }


 public:

  // The passes before the forces.
  struct FrontPasses {
    DensityPass density;
    ColourDensityPass colour_density;
    StatePass state;
    TemperatureGradientPass temperature_gradient;
    JumpGradientPass jump;
    WallPass wall;
    WallScatterPass<D, WallExtrapolationThermal> thermal_wall;
  };

  // What every pass of one evaluation shares.
  struct EvalInputs {
    VecD body;
    Real damping = 0, p_bg = 0;
    std::size_t nph = 1;
    bool heat = false, flow = true;
    bool pressure = true;  // the equation of state in the density pass (not in a projection scheme)
    bool split = false;    // non-Boussinesq without the weight: the factor 1 − ρ0/ρ on g
  };

  // The passes at the current positions, in one parallel region: the density pass [, the
  // interface and gradient passes], the walls, then the force passes of the plan. A
  // projection scheme's plan has no equation of state and no pressure term (the scheme solves
  // for the pressure and applies it itself): the force passes then give the acceleration of
  // every other force. A conduction-only case runs the density, wall and conduction passes.
  void run_passes(System& s) {
    const ForcePlan& plan = plan_;
    const bool heat = s.cfg.heat.enabled;
    if (heat) {
      exchange_t_.resize(s.walls.size());
      exchange_.resize(s.walls.size());
      set_wall_temperatures(s, s.time);
    }
    const auto ctx = s.pair_context();
    const std::size_t nph = eos_.size(), nw = s.walls.size();
    const bool tension = plan.tension != TensionForm::None;
    FrontPasses& fp = front_;
    if (!plan.kept) fp.state.prepare(ctx);
    else if (tension) fp.colour_density.prepare(ctx);
    else fp.density.prepare(ctx);
    interface_pairs_.store(0, std::memory_order_relaxed);
    if (plan.full_stress) fp.jump.prepare(ctx);
    if (plan.heat == HeatForm::Corrected) fp.temperature_gradient.prepare(ctx);
    const std::size_t slots = plan.flow && nph > 1 ? nph + 1 : 1;
    if (heat) fp.thermal_wall.prepare(nw, slots);
    else fp.wall.prepare(nw, slots);
    force_pairs_.store(0, std::memory_order_relaxed);
    frozen_pairs_.store(0, std::memory_order_relaxed);
    wall_phase_pressure_.resize(nw * nph);

    EvalInputs in;
    in.body = gravity_.at(s.time);
    in.damping = s.time < s.cfg.damping_until ? s.cfg.damping_rate : 0;  // settling only
    in.p_bg = s.cfg.background_pressure;
    in.nph = nph;
    in.heat = heat;
    in.flow = plan.flow;
    in.pressure = plan.flow && plan.pressure != PressureForm::Projection;
    in.split = reference_density_ && !s.cfg.heat.weight;
    // The frozen particles' pass runs while a particle is frozen or has no liquid left (a
    // candidate); a flow that is all liquid skips it.
    frozen_active_ = false;
    if (plan.frozen) {
      frozen_ghost_.resize(s.fluid.size());
      for (std::size_t i = 0; i < s.fluid.size() && !frozen_active_; ++i)
        frozen_active_ = s.fluid.frozen[i] != 0 || s.fluid.liquid_fraction[i] <= 0;
    }
    const bool frozen = frozen_active_;
    #pragma omp parallel
    {
      density_stage(s, ctx, in);
      if (boiling_.on()) boiling_.interface_stage(s, ctx);
      wall_stage(s, ctx, in);
      // Frozen particles move with their ghost velocity in the force passes only (at rest otherwise).
      if (frozen) swap_frozen_velocity(s.fluid);
      for_each_force_pass(plan, [&]<Pairs A, Pairs B, class... T>() { run_force_pass<A, B, T...>(s, ctx, in); });
      if (frozen) swap_frozen_velocity(s.fluid);
    }
    s.pairs = !plan.kept ? fp.state.pairs() : tension ? fp.colour_density.pairs() : fp.density.pairs();
    s.pairs += interface_pairs_.load(std::memory_order_relaxed);
    if (plan.full_stress) s.pairs += fp.jump.pairs();
    if (plan.heat == HeatForm::Corrected) s.pairs += fp.temperature_gradient.pairs();
    s.pairs += heat ? fp.thermal_wall.pairs() : fp.wall.pairs();
    s.pairs += force_pairs_.load(std::memory_order_relaxed);
    s.pairs += frozen_pairs_.load(std::memory_order_relaxed);
    s.pairs += boiling_.take_pairs();
    if (s.cfg.heat.enabled) s.heat_rate = s.sum_heat_rate();
  }

  // Density (number-density summation, or the continuity form's V = m/ρ), pressure from the
  // equation of state [, colour, normals and curvature] [, ∇T] [, the viscosity-jump force
  // density]. Called by every thread of the passes' parallel region.
  void density_stage(System& s, const PairLoopContext<D, Kernel>& ctx, const EvalInputs& in) {
    FluidSet<D>& f = s.fluid;
    const TaitEos* eos = eos_.data();
    const ForcePlan& plan = plan_;
    if (!plan.kept) {
      front_.state.run(ctx, std::tuple<>{}, [&](std::size_t i, const auto&) {
        f.vol[i] = f.mass[i] / f.rho[i];
        if (in.pressure) f.p[i] = pressure_of(f, eos, i);
      });
      return;
    }
    if (plan.tension != TensionForm::None) {
      // One phase pair after the other, the last first (its colour in the density pass), so
      // that the interface fields left for output are those of the first pair: colour,
      // normals [, curvature and its CSF force σ κ n V added to the particles of the pair].
      const std::size_t np = tension_pairs_.size();
      const TensionPair& last = tension_pairs_.back();
      const std::tuple<NumberDensity, Colour> terms{NumberDensity{w_self_}, Colour{last.a, last.b, w_self_}};
      auto colour_finish = [&](std::size_t i, const auto& sum) {
        f.colour[i] = CsfMorris2000::smoothed_colour(sum.template get<sum::colour_weight>(), sum.template get<sum::fluid_weight>());
      };
      front_.colour_density.run(ctx, terms, [&](std::size_t i, const auto& sum) {
        set_density(f, i, sum.template get<sum::number_density>());
        if (in.pressure) f.p[i] = pressure_of(f, eos, i);
        colour_finish(i, sum);
      });
      const Real normal_threshold = s.cfg.normal_threshold, h = s.kernel.h;
      std::uint64_t np_pairs = 0;
      for (std::size_t q = np; q-- > 0;) {
        const TensionPair& tp = tension_pairs_[q];
        // Passes over the kept pairs need no preparation: one instance per thread.
        if (q + 1 < np) {
          ColourPass colour;
          colour.run(ctx, std::tuple<Colour>{Colour{tp.a, tp.b, w_self_}}, colour_finish);
          np_pairs += colour.pairs();
        }
        NormalPass normal;
        normal.run(ctx, std::tuple<Normal>{Normal{}}, [&](std::size_t i, const auto& sum) {
          const VecD n = sum.template get<sum::colour_gradient>();
          const bool ok = CsfMorris2000::reliable(n, normal_threshold, h);
          f.normal[i] = ok ? n : VecD{};
          f.unit_normal[i] = ok ? n / norm(n) : VecD{};
        });
        np_pairs += normal.pairs();
        if (plan.tension != TensionForm::Csf) continue;
        CurvaturePass curvature;
        curvature.run(ctx, std::tuple<Curvature>{Curvature{w_self_}}, [&](std::size_t i, const auto& sum) {
          // Only where the particle's own normal is reliable (elsewhere n = 0 and no force acts).
          f.curvature[i] = norm2(f.unit_normal[i]) > 0 ? CsfMorris2000::curvature(sum.template get<sum::normal_divergence>(),
                                                                                   sum.template get<sum::reliable_weight>())
                                                       : Real(0);
        });
        np_pairs += curvature.pairs();
        const std::size_t n = f.size();
        const bool first = q + 1 == np;
        #pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          const bool member = f.phase[i] == tp.a || f.phase[i] == tp.b;
          const VecD force = member ? CsfMorris2000::force<D>(tp.sigma, f.curvature[i], f.normal[i], f.vol[i]) : VecD{};
          f.surface_force[i] = first ? force : f.surface_force[i] + force;
        }
      }
      interface_pairs_.fetch_add(np_pairs, std::memory_order_relaxed);
    } else {
      front_.density.run(ctx, std::tuple<NumberDensity>{NumberDensity{w_self_}}, [&](std::size_t i, const auto& sum) {
        set_density(f, i, sum.template get<sum::number_density>());
        if (in.pressure) f.p[i] = pressure_of(f, eos, i);
      });
    }
    if (frozen_active_) frozen_stage(s, ctx, in);
    if (plan.heat == HeatForm::Corrected)
      front_.temperature_gradient.run(ctx, std::tuple<TemperatureGradient>{}, [&](std::size_t i, const auto& sum) {
        f.grad_T[i] = ConductionClearyMonaghan1999Corrected::gradient<D>(sum.template get<sum::gradient_metric>(),
                                                                        sum.template get<sum::temperature_difference_gradient>());
      });
    if (plan.full_stress) {
      const std::tuple<JumpGradient> terms{JumpGradient{mu_pair_.data(), mu_.size(), viscous_volume_scale_}};
      front_.jump.run(ctx, terms, [&](std::size_t i, const auto& sum) {
        f.viscous_jump[i] = ViscosityJumpStress::force_density(sum.template get<sum::velocity_gradient>(),
                                                               sum.template get<sum::viscosity_gradient>());
      });
    }
  }

  // v ↔ the ghost velocity of the frozen particles (0 for the others): before the force passes
  // and back after them. Called by every thread of the passes' parallel region.
  void swap_frozen_velocity(FluidSet<D>& f) {
    const std::size_t n = f.size();
    #pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (f.frozen[i]) std::swap(f.v[i], frozen_ghost_[i]);
  }

  // Frozen particles (physics/boundary/frozen_solid_adami2012.hpp): the pressure of each frozen
  // particle extrapolated from its fluid neighbours, then the freezing rule on every particle
  // (its liquid fraction of the last kick and its solid neighbours now); a particle that
  // freezes stops. Called by every thread of the passes' parallel region.
  void frozen_stage(System& s, const PairLoopContext<D, Kernel>& ctx, const EvalInputs& in) {
    FluidSet<D>& f = s.fluid;
    const VecD g = weight_ * in.body;  // the weight the hydrostatic pressure balances
    FrozenSolidPass pass;
    pass.run(ctx, std::tuple<FrozenSolid>{FrozenSolid{s.kernel}}, [&](std::size_t i, const auto& sum) {
      const bool was = f.frozen[i] != 0;
      if (was)
        f.p[i] = FrozenSolidAdami2012::pressure<D>(sum.template get<sum::frozen_pressure_weight>(),
                                                   sum.template get<sum::frozen_density_moment>(),
                                                   sum.template get<sum::frozen_weight>(), g, in.p_bg);
      const bool now = FrozenSolidAdami2012::frozen(was, f.liquid_fraction[i], sum.template get<sum::solid_neighbours>());
      f.frozen[i] = now ? 1 : 0;
      if (now && !was) f.v[i] = VecD{};
      frozen_ghost_[i] = now ? FrozenSolidAdami2012::ghost_velocity<D>(sum.template get<sum::frozen_velocity_weight>(),
                                                                         sum.template get<sum::frozen_weight>())
                             : VecD{};
    });
    frozen_pairs_.fetch_add(pass.pairs(), std::memory_order_relaxed);
  }

  // Wall pressure and ghost velocity from the fluid (Adami et al. 2012). In multiphase cases
  // the pressure is also extrapolated from each phase's own neighbours, and a fluid particle
  // sees the wall pressure of its phase: mixing a liquid's hydrostatic head ρ_l g Δy into
  // the pressure a gas particle sees next to a wall would accelerate it by ~ρ_l/ρ_g · g.
  // With heat transfer also the exchange sums of the wall temperatures (then balanced).
  void wall_stage(System& s, const PairLoopContext<D, Kernel>& ctx, const EvalInputs& in) {
    WallSet<D>& w = s.walls;
    Real* pw_phase = wall_phase_pressure_.data();
    const std::size_t nph = in.nph;
    auto finish = [&](std::size_t k, const auto* acc) {
      if (in.flow) {
        const Real p_all = WallAdami2012<D>::pressure(acc[0], in.body, in.p_bg);
        w.p[k] = p_all;
        for (std::size_t q = 0; q < nph; ++q)
          pw_phase[k * nph + q] = nph > 1 ? WallAdami2012<D>::pressure(acc[1 + q], in.body, p_all) : p_all;
        w.v_ghost[k] = w.no_slip[k] ? WallAdami2012<D>::ghost_velocity(acc[0], w.v_wall[k]) : w.v_wall[k];
      }
      if constexpr (requires { acc[0].sum_omega_t; }) keep_exchange_sums(k, acc[0]);
    };
    if (in.heat) {
      const WallExtrapolationThermal term{in.flow && nph > 1, beta_boussinesq_.data(), weight_, rho_balanced_.data(), t_ref_, k_.data(), eta2_,
                                          w.conductivity.data()};
      front_.thermal_wall.run(ctx, term, finish);
      #pragma omp single
      balance_wall_temperatures(s);
    } else {
      front_.wall.run(ctx, WallExtrapolation{nph > 1}, finish);
    }
  }

  // One force pass and its finish: the core pass sets a = F/m + φ g − damping·v [+ the
  // viscosity-jump force density / ρ] (φ: the Boussinesq factor, or 1 − ρ0/ρ for the
  // non-Boussinesq form without the weight, 1 otherwise); a further force adds F/m; the
  // conduction sets dH/dt = Q/m; shifting keeps ∇C and (∇C·∇)u for the next drift.
  template <Pairs A, Pairs B, class First, class... Rest>
  void run_force_pass(System& s, const PairLoopContext<D, Kernel>& ctx, const EvalInputs& in) {
    // A pass over kept pairs or the lists needs no preparation: each thread runs its own
    // instance (one compiled body per pass type) and adds its pair count.
    static_assert(A != Pairs::ListKeep && B != Pairs::ListKeep);
    PairPass<D, A, B, First, Rest...> pass;
    const std::tuple<First, Rest...> terms{make_term<First>(s.cfg), make_term<Rest>(s.cfg)...};
    FluidSet<D>& f = s.fluid;
    if constexpr (std::is_same_v<First, Viscous> || std::is_same_v<First, ViscousParticle> || sizeof...(Rest) > 0) {
      const bool full_stress = plan_.full_stress;
      const std::int32_t* frozen = plan_.frozen ? f.frozen.data() : nullptr;
      const Real weight = weight_;
      const ReferenceTemperature<D> t_ref = t_ref_;
      const Real* beta_b = beta_boussinesq_.data();
      const Real* rho_bal = rho_balanced_.data();
      pass.run(ctx, terms, [&](std::size_t i, const auto& sum) {
        Real buoyancy = 1;
        if (in.heat) {
          const std::int32_t ph = f.phase[i];
          buoyancy = in.split ? ThermalReferenceDensitySzewc2011::body_factor(rho_bal[ph], f.rho[i])
                              : BoussinesqBuoyancy::factor(weight, beta_b[ph], f.T[i], t_ref.at(f.x[i]));
        }
        f.a[i] = sum.template get<sum::force>() / f.mass[i] + buoyancy * in.body - in.damping * f.v[i];
        if (full_stress) f.a[i] += f.viscous_jump[i] / f.rho[i];
        if (frozen && frozen[i]) f.a[i] = VecD{};  // held in place
      });
    } else if constexpr (std::is_same_v<First, Conduction> || std::is_same_v<First, ConductionCorrected> ||
                         std::is_same_v<First, ConductionParticle>) {
      pass.run(ctx, terms, [&](std::size_t i, const auto& sum) { f.dHdt[i] = sum.template get<sum::heat>() / f.mass[i]; });
    } else if constexpr (std::is_same_v<First, Shifting> || std::is_same_v<First, ShiftingInterfaces>) {
      pass.run(ctx, terms, [&](std::size_t i, const auto& sum) {
        VecD grad_c = sum.template get<sum::concentration_gradient>();
        if constexpr (std::is_same_v<First, ShiftingInterfaces>)
          grad_c = ParticleShiftingLind2012::tangential(grad_c, sum.template get<sum::other_phase_gradient>());
        f.shift[i] = grad_c;
        f.shift_dv[i] = sum.template get<sum::velocity_gradient>().along(grad_c);
      });
    } else {
      static_assert(std::is_same_v<typename First::sums, SumList<sum::force>>, "a force pass adds to a, dH/dt or the shift");
      pass.run(ctx, terms, [&](std::size_t i, const auto& sum) { f.a[i] += sum.template get<sum::force>() / f.mass[i]; });
    }
    force_pairs_.fetch_add(pass.pairs(), std::memory_order_relaxed);
  }
  // Specific enthalpy kick H += kick dH/dt and T = H/c (no phase change), fused into the
  // velocity kicks.
  struct HeatKick {
    bool on = false;
    Real amount = 0;  // ½ Δt [s]
    Real* H = nullptr; Real* T = nullptr; const Real* dHdt = nullptr; const std::int32_t* phase = nullptr;
    const EnthalpyLawCleary2006* enthalpy_law = nullptr;  // per phase
    Real* mu = nullptr;  // with a viscosity law: μ = μ_phase(T) follows the temperature
    const PropertyLawPiecewiseLinear* law = nullptr;
    const ViscosityPseudoFluidSolid* pseudo_solid = nullptr;  // per phase: μ rises with f_s (a pseudo-fluid solid)
    Real* k = nullptr;   // with a conductivity law: k = k_phase(T); of a material that melts, by its state
    const PropertyLawPiecewiseLinear* k_law = nullptr;
    Real* fl = nullptr;  // with phase change: the liquid fraction f_l(H)
    const Real* k_solid = nullptr;
    SPHASE_INLINE void kick(std::size_t i) const {
      H[i] += amount * dHdt[i];
      update(i);
    }
    // T [, μ, f_l, k] from H.
    SPHASE_INLINE void update(std::size_t i) const {
      const EnthalpyLawCleary2006& e = enthalpy_law[phase[i]];
      T[i] = e.temperature(H[i]);
      if (fl) fl[i] = e.liquid_fraction(H[i]);
      if (mu) mu[i] = fl ? pseudo_solid[phase[i]].viscosity(law[phase[i]].at(T[i]), fl[i]) : law[phase[i]].at(T[i]);
      if (k) {
        // k = k_s + f_l (k_l − k_s) for a material that melts (k_l its law's single value).
        const Real k_l = k_law[phase[i]].at(T[i]);
        k[i] = e.L > 0 ? k_solid[phase[i]] + fl[i] * (k_l - k_solid[phase[i]]) : k_l;
      }
    }
  };
  HeatKick heat_kick(FluidSet<D>& f, Real kick) const {
    if (!f.template is_enabled<fluid_field::H>() || kick == 0) return {};
    return {true, kick, f.H.data(), f.T.data(), f.dHdt.data(), f.phase.data(), enthalpy_law_.data(),
            plan_.particle_viscosity ? f.mu.data() : nullptr, viscosity_law_.data(), pseudo_solid_.data(),
            plan_.particle_conductivity ? f.conductivity.data() : nullptr, conductivity_law_.data(),
            plan_.phase_change ? f.liquid_fraction.data() : nullptr, k_solid_.data()};
  }

  // Wall temperatures and conductivities at time t, before the passes. Every wall particle is a
  // ghost of the fluid at its mirror image x_m in the wall and takes the conductivity of the
  // fluid particle nearest x_m (so that a pair across a material interface next to the wall
  // takes the harmonic mean, physics/heat/conduction_cleary_monaghan1999.hpp).
  // Fixed-temperature sides: the continuation of the fluid's temperature through the wall that
  // is exact for a linear profile. T_s is the side's temperature at the wall point nearest the
  // particle and T̃ the fluid temperature at x_m by Shepard interpolation. T̃ is exact for a
  // linear profile at the centroid x̄ of its weights, which the one-sided support near the wall
  // puts deeper into the fluid than x_m, so the profile is extrapolated from there:
  //   T_w = T_s − (T̃ − T_s) d_w / d_x̄,  d the distances from the wall surface
  // (the plain odd continuation 2 T_s − T̃(x_m) where x̄ is closer to the wall than d_w/4, which
  // does not occur on a wall with full layers). The fluid next to the wall then feels T_s at
  // the wall surface. With every wall particle simply at T_s the near-wall gradient was too
  // weak (10 % lower effective Rayleigh number); the odd continuation 2 T_s − T̃(x_m) gave a
  // conduction layer an interior gradient 1.1 % (h = 1.5 dx, 60 × 30) too steep, and the heated
  // cavity a Nusselt number that grew away from the reference under refinement
  // (docs/validation.md).
  // Adiabatic and fixed-flux sides: the even continuation T_m, the temperature of the fluid
  // particle nearest x_m (on the lattice the mirror of a wall particle is a fluid particle), to
  // which balance_wall_temperatures adds the side's offset after the wall pass.
  void set_wall_temperatures(System& s, Real t) const {
    WallSet<D>& w = s.walls;
    const FluidSet<D>& f = s.fluid;
    const auto& cfg = s.cfg;
    const Real support = s.support;
    const std::size_t nw = w.size();
    const Real* k_particle = plan_.particle_conductivity ? f.conductivity.data() : nullptr;  // a conductivity law k(T)
    #pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nw; ++k) {
      if (w.thermal_side[k] < 0) continue;
      const auto side = static_cast<std::size_t>(w.thermal_side[k]);
      std::array<double, D + 1> at{};
      VecD xm = w.x[k];
      for (int d = 0; d < D; ++d) {
        const Real lo = cfg.domain_min[d], hi = cfg.domain_max[d];
        at[d] = std::clamp(w.x[k][d], lo, hi);
        if (w.x[k][d] < lo) xm[d] = 2 * lo - w.x[k][d];
        else if (w.x[k][d] > hi) xm[d] = 2 * hi - w.x[k][d];
      }
      at[D] = t;
      Real num = 0, den = 0, off = 0, nearest2 = std::numeric_limits<Real>::infinity(), t_near = w.T[k];
      std::int32_t phase_near = -1;
      std::uint32_t b_near = 0;
      const int axis = static_cast<int>(side / 2);
      const bool fixed = fixed_temperature_[side];  // only these need the Shepard sums
      if (s.lists_built)
        s.fluid_cells.for_each_neighbor(xm, f.x, support, [&](std::uint32_t b, const VecD& r, Real r2) {
          if (fixed) {
            const Real wv = s.kernel.value(std::sqrt(r2)) * f.vol[b];
            num += wv * f.T[b];
            den += wv;
            off += wv * r[axis];  // r = x_m − x_b
          }
          if (r2 < nearest2) {
            nearest2 = r2;
            t_near = f.T[b];
            phase_near = f.phase[b];
            b_near = b;
          }
        });
      if (phase_near >= 0) w.conductivity[k] = k_particle ? k_particle[b_near] : k_[static_cast<std::size_t>(phase_near)];
      else if (w.conductivity[k] <= 0) w.conductivity[k] = k_.front();
      if (!fixed) {
        w.T[k] = t_near;
        continue;
      }
      const Real t_s = wall_temperature_[side](std::span<const double>(at.data(), at.size()));
      if (den <= 0) { w.T[k] = t_s; continue; }
      // The Shepard mean is exact for a linear profile at the neighbours' centroid x̄, which a
      // one-sided support puts deeper into the fluid than x_m: extrapolate from there.
      const Real depth = std::abs(w.x[k][axis] - (side % 2 == 0 ? cfg.domain_min[axis] : cfg.domain_max[axis]));
      const Real centroid = depth - (side % 2 == 0 ? 1 : -1) * off / den;  // distance of x̄ from the wall
      w.T[k] = centroid > 0.25 * depth ? t_s - (num / den - t_s) * depth / centroid : 2 * t_s - num / den;
    }
  }

  // The wall pass's exchange sums of wall particle k, Σ_a ω_aw T_a and Σ_a ω_aw.
  template <class Acc>
  SPHASE_INLINE void keep_exchange_sums(std::size_t k, const Acc& acc) {
    exchange_t_[k] = acc.sum_omega_t;
    exchange_[k] = acc.sum_omega;
  }

  // Adiabatic and fixed-flux sides: T_w = T_m + δ with one offset per side,
  //   δ = Σ_w V_w (Σ_a ω_aw T_a − T_m,w Σ_a ω_aw) / Σ_w V_w Σ_a ω_aw,
  // so that no heat crosses the side by the temperature pairs (the fixed flux adds its own).
  // Serial over the wall particles in storage order, so the result does not depend on threads.
  void balance_wall_temperatures(System& s) {
    WallSet<D>& w = s.walls;
    std::array<Real, 6> num{}, den{};
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (w.thermal_side[k] < 0) continue;
      const auto side = static_cast<std::size_t>(w.thermal_side[k]);
      if (fixed_temperature_[side]) continue;
      num[side] += w.vol[k] * (exchange_t_[k] - w.T[k] * exchange_[k]);
      den[side] += w.vol[k] * exchange_[k];
    }
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (w.thermal_side[k] < 0) continue;
      const auto side = static_cast<std::size_t>(w.thermal_side[k]);
      // (A wall particle without fluid neighbours exchanges nothing: it keeps its temperature
      // rather than gathering the offset step after step.)
      if (!fixed_temperature_[side] && den[side] != 0 && exchange_[k] != 0) w.T[k] += num[side] / den[side];
    }
  }

  // ρ = m σ and V = 1/σ from the number density (eq. 14): the density pass's finish.
  SPHASE_INLINE static void set_density(FluidSet<D>& f, std::size_t i, Real sigma) {
    f.rho[i] = NumberDensityHuAdams2006::density(f.mass[i], sigma);
    f.vol[i] = NumberDensityHuAdams2006::volume(sigma);
  }

  // Pressure of particle i from its density: the phase's Tait law, with the reference density
  // following the temperature in the non-Boussinesq form.
  SPHASE_INLINE Real pressure_of(const FluidSet<D>& f, const TaitEos* eos, std::size_t i) const {
    const std::int32_t ph = f.phase[i];
    if (reference_density_)
      return ThermalReferenceDensitySzewc2011::pressure(eos[ph], f.rho[i], beta_reference_[ph], f.T[i], t_ref_.t0);
    return eos[ph].pressure(f.rho[i]);
  }

  template <class T>
  T make_term(const SimulationConfig& cfg) const {
    const std::size_t nph = eos_.size();
    if constexpr (std::is_same_v<T, Pressure> || std::is_same_v<T, PressureWeighted> || std::is_same_v<T, PressureDifference>) {
      T pressure{};
      pressure.wall_pressure = wall_phase_pressure_.data();
      pressure.phases = nph;
      if constexpr (std::is_same_v<T, PressureWeighted>) {
        pressure.eos = eos_.data();
        pressure.difference = cfg.pressure_term == PressureTerm::Difference;
      }
      return pressure;
    } else if constexpr (std::is_same_v<T, Viscous>) {
      return Viscous{mu_pair_.data(), mu_.data(), nph, eta2_, viscous_volume_scale_};
    } else if constexpr (std::is_same_v<T, ViscousParticle>) {
      return ViscousParticle{eta2_, viscous_volume_scale_};
    } else if constexpr (std::is_same_v<T, Sharpness>) {
      return Sharpness{cfg.interface_sharpness};
    } else if constexpr (std::is_same_v<T, NoPenetration>) {
      const Real h = cfg.h_over_dx * cfg.dx;
      return NoPenetration{cfg.interface_sharpness, h * h};
    } else if constexpr (std::is_same_v<T, SurfaceTension>) {
      return SurfaceTension{};
    } else if constexpr (std::is_same_v<T, CapillaryStress>) {
      return CapillaryStress{tension_pairs_.front().sigma};  // one pair (io/case_config.cpp)
    } else if constexpr (std::is_same_v<T, Shifting> || std::is_same_v<T, ShiftingInterfaces>) {
      return T{};
    } else if constexpr (std::is_same_v<T, ConductionParticle>) {
      return ConductionParticle{eta2_, volume_scale2_};
    } else if constexpr (std::is_same_v<T, ConductionCorrected>) {
      return ConductionCorrected{make_term<Conduction>(cfg)};
    } else {
      static_assert(std::is_same_v<T, Conduction>);
      return Conduction{k_pair_.data(), k_.data(), nph, eta2_, volume_scale2_};
    }
  }
  // What the end of a step checks of particle i: its speed and acceleration for the next time
  // step, and whether it is still sound (finite, density deviation, speed below the sound speed).
  struct ScanLimits {
    const VecD* x; const VecD* v; const VecD* a; const Real* rho; const std::int32_t* phase;
    const TaitEos* eos; Real max_dev, vlimit2;
    const Real* T;   // nullptr without heat transfer
    const Real* mu;  // nullptr unless a viscosity follows the temperature
    const Real* k;   // nullptr unless a conductivity follows the temperature
    const Real* inv_rho_c;  // per phase 1/(ρ0 c), with k
  };
  ScanLimits scan_limits(const System& s, Real speed_limit) const {
    const FluidSet<D>& f = s.fluid;
    // A conduction-only case keeps its particles and densities: no density check.
    const Real max_dev = s.cfg.heat.conduction_only ? std::numeric_limits<Real>::infinity() : s.cfg.max_density_deviation;
    return {f.x.data(), f.v.data(), f.a.data(), f.rho.data(), f.phase.data(), eos_.data(), max_dev,
            speed_limit * speed_limit, f.template is_enabled<fluid_field::T>() ? f.T.data() : nullptr,
            plan_.particle_viscosity ? f.mu.data() : nullptr, plan_.particle_conductivity ? f.conductivity.data() : nullptr,
            inv_rho_c_.data()};
  }
  SPHASE_INLINE static void scan_particle(const ScanLimits& l, std::size_t i, StepScan& scan) {
    const Real v2 = norm2(l.v[i]);
    scan.vmax2 = std::max(scan.vmax2, v2);
    scan.amax2 = std::max(scan.amax2, norm2(l.a[i]));
    const Real dev = std::abs(l.rho[i] / l.eos[l.phase[i]].rho0 - 1);
    bool ok = std::isfinite(dev) && std::isfinite(v2) && std::isfinite(norm2(l.x[i]));
    ok = ok && dev <= l.max_dev && v2 <= l.vlimit2;
    if (l.T) ok = ok && std::isfinite(l.T[i]);
    if (l.mu) scan.nu_max = std::max(scan.nu_max, l.mu[i] / l.eos[l.phase[i]].rho0);
    if (l.k) scan.alpha_max = std::max(scan.alpha_max, l.k[i] * l.inv_rho_c[l.phase[i]]);
    if (!ok) scan.first_bad = std::min(scan.first_bad, i);
  }
  // Second half kick (kick = ½Δt, or 0 for a plain scan) fused with the scans that follow a
  // step. (Fusing it into the force pass's finishing step saved a parallel region but made
  // the force pass's pair loop 30 % slower with g++ 12: measured, dropped.)
  StepScan kick_and_scan(System& s, Real kick, Real speed_limit) {
    StepScan out;
    const ScanLimits lim = scan_limits(s, speed_limit);
    VecD* v = s.fluid.v.data();
    const std::size_t n = s.fluid.size();
    const HeatKick heat = heat_kick(s.fluid, kick);
    #pragma omp parallel
    {
      StepScan mine;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        if (kick != 0) v[i] += kick * lim.a[i];
        if (heat.on) heat.kick(i);
        scan_particle(lim, i, mine);
      }
      merge_scan(mine, out);
    }
    return out;
  }

  // Maxima and the smallest index do not depend on the order of merging.
  static void merge_scan(const StepScan& mine, StepScan& all) {
    #pragma omp critical(sphase_step_scan)
    {
      all.vmax2 = std::max(all.vmax2, mine.vmax2);
      all.amax2 = std::max(all.amax2, mine.amax2);
      all.nu_max = std::max(all.nu_max, mine.nu_max);
      all.alpha_max = std::max(all.alpha_max, mine.alpha_max);
      all.first_bad = std::min(all.first_bad, mine.first_bad);
    }
  }

  // What the schemes read of the shared properties.
  const std::vector<Real>& viscosities() const { return mu_; }
  Real self_weight() const { return w_self_; }  // W(0)
  Real eta2() const { return eta2_; }           // the viscous and conduction terms' 10⁻⁴ h²
  Real weight() const { return weight_; }       // 0 where the Boussinesq form splits off the weight, else 1
  const std::vector<Real>& boussinesq_expansion() const { return beta_boussinesq_; }
  const ReferenceTemperature<D>& reference_temperature() const { return t_ref_; }
  /// The wall pressure each phase sees, [wall * n_phases + phase] (the projection writes its own).
  std::vector<Real>& wall_phase_pressure() { return wall_phase_pressure_; }
  const ForcePlan& plan() const { return plan_; }
  /// Boiling (engine/schemes/boiling.hpp): the start of a step's interface heat and particle changes.
  void begin_step(System& s) { boiling_.begin_step(s); }
  const Boiling<D, Kernel>& boiling() const { return boiling_; }

 private:
  std::vector<TaitEos> eos_;
  std::vector<Real> mu_;
  std::vector<std::vector<Real>> law_points_;  // per phase: temperatures, viscosities of its μ(T)
  std::vector<PropertyLawPiecewiseLinear> viscosity_law_;  // per phase, with a viscosity law
  std::vector<ViscosityPseudoFluidSolid> pseudo_solid_;    // per phase, with a viscosity law (none: μ = μ_l)
  std::vector<std::vector<Real>> k_law_points_;  // per phase: temperatures, conductivities of its k(T)
  std::vector<PropertyLawPiecewiseLinear> conductivity_law_;  // per phase, with a conductivity law
  std::vector<Real> inv_rho_c_;  // per phase 1/(ρ0 c), with a conductivity law
  std::vector<Real> mu_pair_;  // harmonic-mean viscosity per phase pair [a * n_phases + b]
  Real c_max_ = 0, nu_max_ = 0, eta2_ = 0, w_self_ = 0;
  struct TensionPair { std::int32_t a, b; Real sigma; };  // colour 1 in phase a, 0 in b; σ [N/m]
  std::vector<TensionPair> tension_pairs_;
  Real sigma_ = 0, tension_rho_min_ = 0;  // σ and the smaller density of the pair that limits the capillary step
  std::atomic<std::uint64_t> interface_pairs_{0};  // pair interactions of the interface passes of the last evaluation
  Gravity<D> gravity_;
  std::vector<Real> wall_phase_pressure_;  // [wall * n_phases + phase]
  std::vector<VecD> frozen_ghost_;  // per particle: the no-slip ghost velocity of a frozen one (its v during the force passes)
  bool frozen_active_ = false;       // this evaluation runs the frozen particles' pass
  // Heat transfer.
  std::vector<Real> k_, k_pair_;  // conductivity, harmonic mean per phase pair
  std::vector<EnthalpyLawCleary2006> enthalpy_law_;  // per phase: T(H) [, f_l(H)]
  std::vector<Real> k_solid_;  // per phase: the solid's conductivity of a material that melts (else its k)
  std::vector<Real> beta_boussinesq_, beta_reference_;  // β per phase of the selected buoyancy form, else 0
  std::vector<Real> rho_balanced_;  // per phase: ρ0 where its weight is split off (non-Boussinesq, no weight), else 0
  Real weight_ = 1;
  ReferenceTemperature<D> t_ref_{};  // T_ref(x) of the buoyancy terms
  Real volume_scale2_ = 1;  // s0² of the conduction term (lattice_kernel_sum squared)
  Real viscous_volume_scale_ = 1;  // s0 of the viscous term (lattice_kernel_sum)
  bool reference_density_ = false;
  Real diffusion_time_ = std::numeric_limits<Real>::infinity();  // min over phases of ρ c / k [s/m²]
  std::vector<cases::Expression> wall_temperature_;  // per side 2 axis + (0 min, 1 max): T(x, [y, z,] t)
  std::vector<char> fixed_temperature_;  // per side: a fixed temperature (else T_w from the fluid)
  std::vector<Real> exchange_t_, exchange_;  // per wall particle, Σ_a ω_aw T_a and Σ_a ω_aw of the last wall pass
  // The passes.
  ForcePlan plan_;
  FrontPasses front_;
  std::atomic<std::uint64_t> force_pairs_{0};  // pair interactions of the force passes of the last evaluation
  std::atomic<std::uint64_t> frozen_pairs_{0};  // and of the frozen particles' pass
  Boiling<D, Kernel> boiling_;  // off unless the case boils
};

}  // namespace sphase
