#pragma once
// Runs any scheme: builds the particles from the lattices the caller gives, enables the fields
// the scheme and the case use, steps, chooses the time step, checks stability, inserts and
// removes particles, and saves and restores the state (checkpoints). The scheme
// (engine/schemes/) supplies the passes and the integrator.
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sphase/cases/hydrostatic_initial_state.hpp"
#include "sphase/cases/laplace_equilibrium_initial_state.hpp"
#include "sphase/cases/lattice_fill.hpp"
#include "sphase/core/error.hpp"
#include "sphase/engine/particle_system.hpp"
#include "sphase/engine/schemes/scheme_choice.hpp"
#include "sphase/engine/solver_state.hpp"
#include "sphase/kernels/kernels.hpp"
#include "sphase/physics/buoyancy/boussinesq.hpp"
#include "sphase/physics/heat/enthalpy_law_cleary2006.hpp"

namespace sphase {

template <int D, class Kernel, class Scheme>
class Solver {
 public:
  using VecD = Vec<D>;
  using State = SolverState<D>;

  /// Builds the particles of `fluid` and `walls` (cases/lattice_fill, or hand-placed in tests)
  /// and evaluates the first accelerations.
  Solver(const SimulationConfig& cfg, const cases::FluidLattice<D>& fluid, const cases::WallLattice<D>& walls);

  /// Advances the state by one time step of the current size; then chooses the next step and
  /// checks stability.
  void step();

  /// The fluid fields a run of `cfg` holds: the scheme's and those the case writes.
  static FieldMask fluid_fields(const SimulationConfig& cfg) {
    FieldMask out = 0;
    SPHASE_REQUIRE(output_mask<FluidParticles<D>>(cfg.output_fields, out), "internal: unknown output field name");
    return Scheme::fluid_fields(cfg) | out;
  }
  static FieldMask wall_fields(const SimulationConfig& cfg) { return Scheme::wall_fields(cfg); }

  Real time() const { return s_.time; }
  long steps() const { return s_.steps; }
  Real dt() const { return s_.dt; }
  StepLimit step_limit() const { return s_.limit; }
  /// The heat the energy equation took in since t = 0 [J] (the heat through the walls; NaN after
  /// a restart from a checkpoint that did not record it).
  Real heat_in() const { return s_.heat_in; }
  /// What boiling has done since t = 0 (engine/schemes/boiling.hpp).
  const BoilingTally& boiling_tally() const { return s_.boiling; }
  /// Fluid–fluid and fluid–wall pair interactions in the last step (all passes).
  std::uint64_t pair_count() const { return s_.pairs; }
  long list_builds() const { return s_.list_builds; }
  Real max_sound_speed() const { return scheme_.max_sound_speed(); }

  const FluidSet<D>& fluid() const { return s_.fluid; }
  FluidSet<D>& fluid() { return s_.fluid; }
  const WallSet<D>& walls() const { return s_.walls; }
  const SimulationConfig& config() const { return s_.cfg; }
  const std::vector<TaitEos>& eos() const { return scheme_.eos(); }
  const Kernel& kernel() const { return s_.kernel; }
  const Box<D>& box() const { return s_.box; }
  const CellList<D>& fluid_cells() const { return s_.fluid_cells; }
  VecD gravity_now() const { return scheme_.gravity_at(s_.time); }
  /// What the Poisson solves of a projection scheme did (nullptr for WCSPH).
  const ProjectionStats* projection_stats() const {
    if constexpr (requires { scheme_.projection_stats(); }) return scheme_.projection_stats();
    else return nullptr;
  }

  /// Recomputes density, pressure, wall fields and accelerations at the current positions.
  void evaluate();
  /// dρ/dt of the continuity form at the current positions and velocities (into drho).
  void compute_density_rate();

  // ---- Particles that come and go (phase change). Both mark the lists stale and re-evaluate
  // at once, so that the state is consistent for output, checkpoints and the next step.

  /// Appends k copies of fluid particle `from` with new ids; `edit(index)` then sets each
  /// one's fields (position, phase, mass, ...). Returns nothing: indices change with the sort.
  template <class Edit>
  void insert_particles(std::size_t from, std::size_t k, Edit&& edit) {
    SPHASE_REQUIRE(s_.pending.empty(), "internal: particles inserted now with changes queued for the next step");
    const std::size_t first = s_.fluid.insert_copies(from, k);
    for (std::size_t i = first; i < first + k; ++i) edit(i);
    s_.lists_built = false;
    evaluate();
  }
  /// The particle changes the next step applies as one batch (after its drift, before its force
  /// evaluation; a projection scheme at the start of the step), with the lists rebuilt once and
  /// no extra evaluation: fill copy_from / remove / edit of the returned batch (ParticleSystem::
  /// Changes). A checkpoint cannot be taken while changes are queued.
  typename ParticleSystem<D, Kernel>::Changes& queued_changes() { return s_.pending; }
  /// Removes the fluid particles with remove[i] != 0.
  void remove_particles(const std::vector<std::uint8_t>& remove);

  // ---- Checkpoint and restart. state() copies what decides the continuation; restore() puts it
  // back and rebuilds the cell and neighbour lists from the positions they were last built from,
  // which gives the lists of the run that wrote the state, so the restored run continues bit for
  // bit (same thread count) and writing a state never perturbs the run.
  State state() const {
    SPHASE_REQUIRE(s_.pending.empty(), "internal: a checkpoint with particle changes queued for the next step");
    return State{s_.fluid, s_.walls, s_.x_at_build, s_.time, s_.dt, s_.dt_initial, s_.steps, s_.list_builds, s_.limit, s_.heat_in, s_.boiling};
  }

  /// Replaces the particles and scalars by `st` (taken from a solver of the same case).
  void restore(const State& st) {
    const std::size_t n = st.fluid.size(), nw = st.walls.size();
    const FieldMask fluid_fields = s_.fluid.enabled(), wall_fields = s_.walls.enabled();
    SPHASE_REQUIRE((st.fluid.enabled() & fluid_fields) == fluid_fields && (st.walls.enabled() & wall_fields) == wall_fields,
                   "restore: the state lacks fields this run uses");
    st.fluid.for_each_field([&](const FieldInfo& f, const auto& v) {
      SPHASE_REQUIRE(v.size() == n, "restore: fluid field '" << f.name << "' has " << v.size() << " values for " << n << " particles");
    });
    st.walls.for_each_field([&](const FieldInfo& f, const auto& v) {
      SPHASE_REQUIRE(v.size() == nw, "restore: wall field '" << f.name << "' has " << v.size() << " values for " << nw << " particles");
    });
    SPHASE_REQUIRE(n > 0 && st.x_at_build.size() == n, "restore: " << st.x_at_build.size() << " list-build positions for " << n << " particles");
    const int nph = static_cast<int>(s_.cfg.phases.size());
    std::int64_t max_id = -1;
    for (std::size_t i = 0; i < n; ++i) {
      SPHASE_REQUIRE(st.fluid.phase[i] >= 0 && st.fluid.phase[i] < nph,
                     "restore: particle " << st.fluid.id[i] << " has phase index " << st.fluid.phase[i] << " but the case has "
                                          << nph << " phases");
      max_id = std::max(max_id, st.fluid.id[i]);
    }
    SPHASE_REQUIRE(st.fluid.next_id() > max_id, "restore: the next particle id " << st.fluid.next_id()
                                                    << " is not above the largest id in use (" << max_id << ")");
    s_.walls = st.walls;
    s_.walls.enable(wall_fields);
    const auto& wall_order = s_.wall_cells.build(s_.walls.x);
    for (std::size_t k = 0; k < wall_order.size(); ++k)
      SPHASE_REQUIRE(wall_order[k] == k, "restore: the wall particles are not in cell order");
    s_.fluid = st.fluid;
    s_.fluid.enable(fluid_fields);  // a state may hold more (an older checkpoint): those are dropped
    s_.fluid.x = st.x_at_build;
    s_.lists_built = false;
    s_.update_lists();
    SPHASE_REQUIRE(s_.fluid.id == st.fluid.id, "restore: the fluid particles are not in the cell order of their last list build");
    s_.fluid.x = st.fluid.x;
    s_.time = st.time;
    s_.dt = st.dt;
    s_.dt_initial = st.dt_initial;
    s_.steps = st.steps;
    s_.list_builds = st.list_builds;
    s_.limit = st.limit;
    s_.heat_in = st.heat_in;
    s_.boiling = st.boiling;
    s_.heat_rate = s_.cfg.heat.enabled ? s_.sum_heat_rate() : 0;  // the rate of the restored dH/dt, summed as the passes sum it
  }
  // ---- end of checkpoint and restart.

  /// Shortens the next step so that it ends exactly at t_target (for output times).
  void clip_dt_to(Real t_target) {
    if (s_.time + s_.dt > t_target && t_target > s_.time) s_.dt = t_target - s_.time;
  }

 private:
  void setup_box() {
    const SimulationConfig& cfg = s_.cfg;
    for (int d = 0; d < D; ++d) {
      s_.box.lo[d] = cfg.domain_min[d];
      s_.box.hi[d] = cfg.domain_max[d];
      s_.box.periodic[d] = cfg.boundary[d][0] == BoundaryKind::Periodic;
    }
    // The skin shrinks where a short periodic axis could not hold three cells of support + skin
    // (with no skin left the lists are rebuilt every step).
    const Real support = s_.support;
    s_.list_radius = support * (1 + cfg.neighbor_skin);
    for (int d = 0; d < D; ++d)
      if (s_.box.periodic[d]) s_.list_radius = std::max(support, std::min(s_.list_radius, s_.box.length(d) / 3));
    s_.skin = s_.list_radius - support;
    const Real margin = (cases::wall_layer_count(cfg) + 1) * cfg.dx + s_.list_radius;
    s_.fluid_cells.configure(s_.box, s_.list_radius, margin);
    s_.fluid_nbrs.set_half(true);  // the fluid passes visit each fluid pair once
    s_.wall_cells.configure(s_.box, s_.list_radius, margin);
  }

  void enable_fields() {
    s_.fluid.enable(fluid_fields(s_.cfg));
    s_.walls.enable(Scheme::wall_fields(s_.cfg));
  }

  /// Number density Σ_b W_ab of a particle inside a full lattice of spacing dx.
  Real lattice_number_density() const {
    const Real dx = s_.cfg.dx;
    const int n = static_cast<int>(std::ceil(s_.support / dx));
    Real sigma = 0;
    std::array<int, D> i;
    i.fill(-n);
    while (true) {
      Real r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (i[d] * dx) * (i[d] * dx);
      sigma += s_.kernel.value(std::sqrt(r2));
      int d = 0;
      while (d < D && ++i[d] > n) i[d++] = -n;
      if (d == D) break;
    }
    return sigma;
  }

  void build_particles(const cases::FluidLattice<D>& lattice, const cases::WallLattice<D>& wl) {
    const SimulationConfig& cfg = s_.cfg;
    SPHASE_REQUIRE(!lattice.x.empty(), "the case's regions place no fluid particle in the domain");
    const Real lattice_volume = std::pow(cfg.dx, D);
    // With number-density summation the mass is chosen so that the undisturbed lattice has
    // exactly the reference density (m = ρ0 / Σ_b W_ab); with the continuity form m = ρ0 dx^D.
    const Real volume = cfg.density == DensityMethod::Summation ? 1 / lattice_number_density() : lattice_volume;
    const auto& eos = scheme_.eos();
    FluidSet<D>& f = s_.fluid;
    f.resize(lattice.x.size());
    // Initial density: ρ0 of the phase (at rest, p = p_bg everywhere) or hydrostatic; the mass
    // is that density times the particle's lattice volume either way.
    // With heat transfer the weight of a particle is φ m g (Boussinesq) and its reference
    // density s ρ0 (non-Boussinesq), both from its initial temperature.
    std::vector<Real> weight, scale;
    if (cfg.hydrostatic_start && Scheme::compressible(cfg) && cfg.heat.enabled && cfg.heat.buoyancy != HeatConfig::Buoyancy::None) {
      const HeatConfig& heat = cfg.heat;
      const bool boussinesq = heat.buoyancy == HeatConfig::Buoyancy::Boussinesq;
      const auto t_ref = ReferenceTemperature<D>::from(heat);  // T_0 + G·x (physics/buoyancy/boussinesq.hpp)
      for (std::size_t i = 0; i < lattice.x.size(); ++i) {
        const Real beta = cfg.phases[lattice.phase[i]].expansion, dT = lattice.temperature[i] - t_ref.at(lattice.x[i]);
        // Non-Boussinesq without the weight: the body force g (1 − ρ0/ρ) with ρ = s ρ0.
        weight.push_back(boussinesq ? (heat.weight ? 1 : 0) - beta * dT : (heat.weight ? 1 : 1 - 1 / (1 - beta * dT)));
        scale.push_back(boussinesq ? 1 : 1 - beta * dT);
      }
    }
    if (cfg.projection_scheme()) {
      // A projection scheme keeps the density at ρ0 and needs the fluid to fill its domain.
      std::size_t sites = 1;
      for (int d = 0; d < D; ++d) sites *= static_cast<std::size_t>(std::llround((cfg.domain_max[d] - cfg.domain_min[d]) / cfg.dx));
      SPHASE_REQUIRE(lattice.x.size() >= sites,
                     "scheme.name = \"" << (cfg.scheme == SchemeKind::ProjectionGps ? "isph_gps" : "isph_pps")
                         << "\": the regions leave " << sites - lattice.x.size() << " of the domain's " << sites
                         << " lattice sites empty, which makes a free surface; the projection schemes need the fluid "
                            "to fill the domain (a free surface is not supported yet: use scheme.name = \"wcsph\")");
    }
    const bool compress = Scheme::compressible(cfg);
    std::vector<Real> rho_start;
    if (cfg.equilibrium_start && compress) {
      std::array<bool, D> periodic{};
      for (int d = 0; d < D; ++d) periodic[d] = cfg.boundary[static_cast<std::size_t>(d)][0] == BoundaryKind::Periodic;
      auto sigma = [&](std::int32_t a, std::int32_t b) {
        for (const SurfaceTensionConfig& st : cfg.surface_tension)
          if ((st.phase_a == a && st.phase_b == b) || (st.phase_a == b && st.phase_b == a)) return st.coefficient;
        return Real(0);
      };
      rho_start = cases::laplace_equilibrium_densities<D>(lattice.x, lattice.phase, eos, cfg.gravity, cfg.dx, cfg.background_pressure,
                                                          cfg.domain_min, cfg.domain_max, periodic, sigma);
    } else if (cfg.hydrostatic_start && compress) {
      rho_start = cases::hydrostatic_densities<D>(lattice.x, lattice.phase, eos, cfg.gravity, cfg.dx, cfg.background_pressure,
                                                  weight, scale);
    }
    for (std::size_t i = 0; i < lattice.x.size(); ++i) {
      const int ph = lattice.phase[i];
      SPHASE_REQUIRE(ph >= 0 && ph < static_cast<int>(cfg.phases.size()), "internal: bad phase index " << ph);
      f.x[i] = lattice.x[i];
      f.v[i] = lattice.velocity.empty() ? VecD{} : lattice.velocity[i];
      f.a[i] = VecD{};
      f.phase[i] = ph;
      f.rho[i] = rho_start.empty() ? cfg.phases[ph].density : rho_start[i];
      f.mass[i] = f.rho[i] * volume;
      if (f.template is_enabled<fluid_field::drho>()) f.drho[i] = 0;
      f.vol[i] = volume;
      f.p[i] = eos[ph].pressure(f.rho[i]);
      f.id[i] = static_cast<std::int64_t>(i);
    }
    if (cfg.heat.enabled) {
      SPHASE_REQUIRE(lattice.temperature.size() == lattice.x.size(), "internal: no initial temperatures");
      for (std::size_t i = 0; i < lattice.x.size(); ++i) {
        f.T[i] = lattice.temperature[i];
        const PhaseConfig& ph = cfg.phases[f.phase[i]];
        f.H[i] = (ph.changes_phase() ? EnthalpyLawCleary2006::melting(ph.heat_capacity, ph.heat_capacity_solid, ph.latent_heat, ph.solidus,
                                                                      ph.liquidus)
                                     : EnthalpyLawCleary2006::sensible(ph.heat_capacity))
                     .enthalpy(f.T[i]);
        f.dHdt[i] = 0;
      }
    }
    f.set_next_id(static_cast<std::int64_t>(lattice.x.size()));
    WallSet<D>& w = s_.walls;
    SPHASE_REQUIRE(!cfg.heat.enabled || wl.thermal_side.size() == wl.x.size(), "internal: wall particles without a thermal side");
    for (std::size_t i = 0; cfg.heat.enabled && i < wl.x.size(); ++i)
      SPHASE_REQUIRE(wl.thermal_side[i] >= 0 && wl.thermal_side[i] < 2 * D, "internal: wall particle " << i << " has no wall side");
    w.resize(wl.x.size());
    for (std::size_t i = 0; i < wl.x.size(); ++i) {
      w.x[i] = wl.x[i];
      w.v_wall[i] = VecD{};
      w.v_ghost[i] = VecD{};
      w.vol[i] = volume;
      w.p[i] = cfg.background_pressure;
      w.no_slip[i] = wl.no_slip[i];
      w.id[i] = static_cast<std::int64_t>(i);
      if (cfg.heat.enabled) {
        w.thermal_side[i] = wl.thermal_side[i];
        for (int d = 0; d < D; ++d) w.n_in[i][d] = 0;
        if (wl.thermal_side[i] >= 0) w.n_in[i][wl.thermal_side[i] / 2] = wl.thermal_side[i] % 2 == 0 ? 1 : -1;
      }
    }
    w.set_next_id(static_cast<std::int64_t>(wl.x.size()));
    w.reorder(s_.wall_cells.build(w.x));
    s_.wall_cells.build(w.x);
  }

  [[noreturn]] void fail(std::size_t i, const std::string& quantity, Real value) const {
    const FluidSet<D>& f = s_.fluid;
    std::ostringstream os;
    os << "unstable at step " << s_.steps << ", t = " << s_.time << ": particle " << f.id[i] << " (phase '"
       << s_.cfg.phases[f.phase[i]].name << "', at";
    for (int d = 0; d < D; ++d) os << ' ' << f.x[i][d];
    os << "): " << quantity << " = " << value;
    throw InstabilityError(os.str());
  }

  /// The case's keys that set a time-step limit (for errors about the time step).
  std::string limit_keys(StepLimit l) const {
    switch (l) {
      case StepLimit::Acoustic: return "eos.sound_speed and the phases' density and gamma";
      case StepLimit::Viscous: return "the phases' viscosity";
      case StepLimit::BodyForce:
        return "the largest acceleration: body_force.gravity, interface.surface_tension, interface.sharpness or the pressure";
      case StepLimit::Maximum: return "time.max_dt";
      case StepLimit::Thermal: return "the phases' conductivity and heat_capacity";
      case StepLimit::Capillary: return "interface.surface_tension coefficient";
      case StepLimit::Advective: return "the largest flow speed";
    }
    return "";
  }

  /// The state the case starts from, before anything is written: every particle's density,
  /// pressure and mass (and enthalpy with heat) finite, and a first time step the run can
  /// advance by (above 0, and at most 1e10 steps to time.end unless time.max_steps bounds the run).
  void check_initial_state() const {
    const FluidSet<D>& f = s_.fluid;
    const SimulationConfig& cfg = s_.cfg;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const char* what = !std::isfinite(f.rho[i]) ? "density" : !std::isfinite(f.p[i]) ? "pressure" : !std::isfinite(f.mass[i]) ? "mass" : nullptr;
      if (!what && cfg.heat.enabled && !std::isfinite(f.H[i])) what = "enthalpy H = c T";
      if (!what && !std::isfinite(norm2(f.a[i]))) what = "acceleration |a|";
      if (!what) continue;
      std::ostringstream os;
      os << "the initial state is not finite: particle " << f.id[i] << " (phase '" << cfg.phases[f.phase[i]].name << "', at";
      for (int d = 0; d < D; ++d) os << ' ' << f.x[i][d];
      os << ") has " << what << " = "
         << (what[0] == 'd' ? f.rho[i] : what[0] == 'p' ? f.p[i] : what[0] == 'm' ? f.mass[i] : what[0] == 'a' ? norm(f.a[i]) : f.H[i]);
      if (what[0] == 'a')
        os << " (from body_force.gravity, interface.surface_tension, interface.sharpness, the viscosities or the pressure)";
      else if (what[0] == 'e')
        os << " (phase[" << f.phase[i] << "].heat_capacity " << cfg.phases[f.phase[i]].heat_capacity << " times T = " << f.T[i] << ")";
      else
        os << " (from the phase's density, eos.sound_speed, eos.background_pressure and body_force.gravity)";
      throw Error(os.str());
    }
    if (!(s_.dt > 0) || !std::isfinite(s_.dt) || (cfg.max_steps <= 0 && cfg.t_end / s_.dt > 1e10)) {
      std::ostringstream os;
      os << "the first time step is " << s_.dt << " s (" << step_limit_name(s_.limit) << " limit, set by " << limit_keys(s_.limit)
         << ")";
      if (s_.dt > 0 && std::isfinite(s_.dt)) os << ": time.end = " << cfg.t_end << " s would take " << cfg.t_end / s_.dt << " steps (more than 1e10; time.max_steps bounds a run)";
      else os << ": the run cannot advance";
      throw Error(os.str());
    }
  }

  void check_stability(const StepScan& scan) const {
    if (scan.first_bad == std::numeric_limits<std::size_t>::max() && !(s_.dt > 0)) {
      std::ostringstream os;
      os << "unstable at step " << s_.steps << ", t = " << s_.time << ": time step " << s_.dt << " (" << step_limit_name(s_.limit)
         << " limit, set by " << limit_keys(s_.limit) << ")";
      throw InstabilityError(os.str());
    }
    if (scan.first_bad == std::numeric_limits<std::size_t>::max()) {
      if (s_.dt_initial > 0 && s_.dt < s_.cfg.dt_collapse_factor * s_.dt_initial) {
        std::ostringstream os;
        os << "unstable at step " << s_.steps << ", t = " << s_.time << ": time step collapsed to " << s_.dt << " (initial "
           << s_.dt_initial << ")";
        throw InstabilityError(os.str());
      }
      return;
    }
    const FluidSet<D>& f = s_.fluid;
    const std::size_t i = scan.first_bad;
    const Real vlimit = scheme_.speed_limit();
    if (!std::isfinite(norm2(f.x[i]))) fail(i, "position (not finite)", norm2(f.x[i]));
    if (!std::isfinite(f.rho[i])) fail(i, "density (not finite)", f.rho[i]);
    if (!std::isfinite(norm2(f.v[i]))) fail(i, "velocity (not finite)", norm2(f.v[i]));
    const Real dev = std::abs(f.rho[i] / scheme_.eos()[f.phase[i]].rho0 - 1);
    if (dev > s_.cfg.max_density_deviation)
      fail(i, "relative density deviation |rho/rho0 - 1| (limit " + std::to_string(s_.cfg.max_density_deviation) + ")", dev);
    fail(i, "speed |u| (limit: sound speed " + std::to_string(vlimit) + ")", norm(f.v[i]));
  }

  ParticleSystem<D, Kernel> s_;
  Scheme scheme_;
};


// The members that run the scheme's passes are defined out of the class, so that the
// instantiations of the built-in solvers are compiled once (engine/solver_instances_*.cpp)
// instead of in every file that runs a solver.

template <int D, class Kernel, class Scheme>
Solver<D, Kernel, Scheme>::Solver(const SimulationConfig& cfg, const cases::FluidLattice<D>& fluid,
                                  const cases::WallLattice<D>& walls)
    : s_(cfg), scheme_(cfg, s_.kernel) {
  SPHASE_REQUIRE(cfg.dim == D, "internal: dimension mismatch");
  setup_box();
  enable_fields();
  build_particles(fluid, walls);
  scheme_.start(s_);
  scheme_.evaluate(s_);
  s_.dt = scheme_.time_step(s_, scheme_.scan(s_));
  s_.dt_initial = s_.dt;
  check_initial_state();
}

template <int D, class Kernel, class Scheme>
void Solver<D, Kernel, Scheme>::step() {
  const StepScan scan = scheme_.step(s_);
  s_.dt = scheme_.time_step(s_, scan);  // before the check: a step clipped to an output time is not a collapse
  check_stability(scan);
}

template <int D, class Kernel, class Scheme>
void Solver<D, Kernel, Scheme>::evaluate() {
  scheme_.evaluate(s_);
}

template <int D, class Kernel, class Scheme>
void Solver<D, Kernel, Scheme>::compute_density_rate() {
  scheme_.density_rate(s_);
}

template <int D, class Kernel, class Scheme>
void Solver<D, Kernel, Scheme>::remove_particles(const std::vector<std::uint8_t>& remove) {
  SPHASE_REQUIRE(s_.pending.empty(), "internal: particles removed now with changes queued for the next step");
  s_.fluid.remove_marked(remove);
  SPHASE_REQUIRE(s_.fluid.size() > 0, "every fluid particle was removed");
  s_.lists_built = false;
  evaluate();
}

/// The solver of a case: the scheme its [scheme] table selects.
template <int D, class Kernel>
using CaseSolver = Solver<D, Kernel, SchemeChoice<D, Kernel>>;

extern template class Solver<2, WendlandC2<2>, SchemeChoice<2, WendlandC2<2>>>;
extern template class Solver<2, WendlandC4<2>, SchemeChoice<2, WendlandC4<2>>>;
extern template class Solver<2, CubicSpline<2>, SchemeChoice<2, CubicSpline<2>>>;
extern template class Solver<3, WendlandC2<3>, SchemeChoice<3, WendlandC2<3>>>;
extern template class Solver<3, WendlandC4<3>, SchemeChoice<3, WendlandC4<3>>>;
extern template class Solver<3, CubicSpline<3>, SchemeChoice<3, CubicSpline<3>>>;

}  // namespace sphase
