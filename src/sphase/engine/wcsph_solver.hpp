#pragma once
// Weakly compressible multiphase SPH of Hu & Adams (2006) as used by Szewc & Pozorski:
// number-density (eq. 14) or continuity (eq. 11) density, Tait EOS per phase (eq. 31), pressure
// (eq. 15) and viscous (eq. 16) terms, body force, walls of Adami, Hu & Adams (2012), periodic
// axes. Time integration: kick–drift–kick velocity Verlet with one force evaluation per step
// (second order), adaptive step from the acoustic CFL, viscous and body-force limits.
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "sphase/cases/hydrostatic_initial_state.hpp"
#include "sphase/cases/lattice_fill.hpp"
#include "sphase/core/error.hpp"
#include "sphase/core/particle_set.hpp"
#include "sphase/engine/config.hpp"
#include "sphase/neighbors/cell_list.hpp"
#include "sphase/neighbors/neighbor_list.hpp"
#include "sphase/physics/body_force/gravity.hpp"
#include "sphase/physics/boundary/wall_adami2012.hpp"
#include "sphase/physics/density/continuity_colagrossi2003.hpp"
#include "sphase/physics/density/number_density_hu_adams2006.hpp"
#include "sphase/physics/eos/tait.hpp"
#include "sphase/physics/pressure/pressure_density_weighted_adami2012.hpp"
#include "sphase/physics/pressure/pressure_hu_adams2006.hpp"
#include "sphase/physics/viscosity/viscous_hu_adams2006.hpp"

namespace sphase {

/// Which limit set the current time step (reported in logs).
enum class StepLimit { Acoustic, Viscous, BodyForce, Maximum };

inline const char* step_limit_name(StepLimit l) {
  switch (l) {
    case StepLimit::Viscous: return "viscous";
    case StepLimit::BodyForce: return "body_force";
    case StepLimit::Maximum: return "maximum";
    case StepLimit::Acoustic: break;
  }
  return "acoustic";
}

/// Most phases a case may define.
inline constexpr std::size_t kMaxPhases = 8;

/// Everything that decides how a run continues (written to and read from checkpoints,
/// io/checkpoint): the particles in their current order, the positions at the last
/// neighbour-list build (which decide the lists and the next rebuild), and the scalars.
template <int D>
struct SolverState {
  FluidSet<D> fluid;
  WallSet<D> walls;
  std::vector<Vec<D>> x_at_build;
  Real time = 0, dt = 0, dt_initial = 0;
  long steps = 0, list_builds = 0;
  StepLimit limit = StepLimit::Acoustic;
};

template <int D, class Kernel>
class WcsphSolver {
 public:
  using VecD = Vec<D>;

  /// Fills the domain from the case's regions and walls.
  explicit WcsphSolver(const SimulationConfig& cfg)
      : WcsphSolver(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg)) {}

  /// Uses the given particles (hand-placed particles in tests, or custom geometry).
  WcsphSolver(const SimulationConfig& cfg, const cases::FluidLattice<D>& fluid,
              const cases::WallLattice<D>& walls)
      : cfg_(cfg), kernel_(cfg.h_over_dx * cfg.dx), support_(cfg.support()),
        eta2_(1e-4 * kernel_.h * kernel_.h) {
    SPHASE_REQUIRE(cfg.dim == D, "internal: dimension mismatch");
    setup_phases();
    setup_box();
    build_particles(fluid, walls);
    evaluate();
    dt_ = compute_dt();
    dt_initial_ = dt_;
  }

  /// Advances the state by one time step of the current size (Störmer–Verlet):
  ///   u½ = uⁿ + ½Δt aⁿ;  xⁿ⁺¹ = xⁿ + Δt u½;  [continuity: ρⁿ⁺¹ = ρⁿ + Δt D(xⁿ, u½)];
  ///   aⁿ⁺¹ = a(xⁿ⁺¹, ρⁿ⁺¹, u½);  uⁿ⁺¹ = u½ + ½Δt aⁿ⁺¹.
  /// With the continuity form the density is advanced like a position, with the rate of the
  /// new half-step velocity; using the old rate instead makes the acoustic coupling of u and ρ
  /// a forward-Euler update, which is unconditionally unstable.
  void step() {
    const Real dt = dt_;
    const std::size_t n = fluid_.size();
    const bool continuity = cfg_.density == DensityMethod::Continuity;
    VecD* x = fluid_.x.data(); VecD* v = fluid_.v.data(); const VecD* a = fluid_.a.data();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) v[i] += (0.5 * dt) * a[i];
    if (continuity) {
      compute_density_rate();
      Real* rho = fluid_.rho.data(); const Real* drho = fluid_.drho.data();
      #pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) rho[i] += dt * drho[i];
    }
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += dt * v[i];
      wrap_periodic(x[i]);
    }
    time_ += dt;
    ++step_;
    evaluate();
    v = fluid_.v.data(); a = fluid_.a.data();
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) v[i] += (0.5 * dt) * a[i];
    dt_ = compute_dt();  // before the check: a step clipped to an output time is not a collapse
    check_stability();
  }

  Real time() const { return time_; }
  long steps() const { return step_; }
  Real dt() const { return dt_; }
  StepLimit step_limit() const { return limit_; }
  /// Fluid–fluid and fluid–wall pairs visited in the last force evaluation (all passes).
  std::uint64_t pair_count() const { return pairs_; }
  /// Number of neighbour-list rebuilds so far.
  long list_builds() const { return list_builds_; }
  Real max_sound_speed() const { return c_max_; }

  const FluidSet<D>& fluid() const { return fluid_; }
  FluidSet<D>& fluid() { return fluid_; }
  const WallSet<D>& walls() const { return walls_; }
  const SimulationConfig& config() const { return cfg_; }
  const std::vector<TaitEos>& eos() const { return eos_; }
  const Kernel& kernel() const { return kernel_; }
  const Box<D>& box() const { return box_; }
  const CellList<D>& fluid_cells() const { return fluid_cells_; }
  VecD gravity_now() const { return gravity_.at(time_); }

  // ---- Checkpoint and restart. state() copies what decides the continuation; restore() puts it
  // back and rebuilds the cell and neighbour lists from the positions they were last built from,
  // which gives the lists of the run that wrote the state, so the restored run continues bit for
  // bit (same thread count) and writing a state never perturbs the run.
  using State = SolverState<D>;

  State state() const {
    return State{fluid_, walls_, x_at_build_, time_, dt_, dt_initial_, step_, list_builds_, limit_};
  }

  /// Replaces the particles and scalars by `s` (taken from a solver of the same case).
  void restore(const State& s) {
    const std::size_t n = s.fluid.size(), nw = s.walls.size();
    s.fluid.for_each_field([&](const FieldInfo& f, const auto& v) {
      SPHASE_REQUIRE(v.size() == n, "restore: fluid field '" << f.name << "' has " << v.size() << " values for " << n << " particles");
    });
    s.walls.for_each_field([&](const FieldInfo& f, const auto& v) {
      SPHASE_REQUIRE(v.size() == nw, "restore: wall field '" << f.name << "' has " << v.size() << " values for " << nw << " particles");
    });
    SPHASE_REQUIRE(n > 0 && s.x_at_build.size() == n, "restore: " << s.x_at_build.size() << " list-build positions for " << n << " particles");
    for (std::size_t i = 0; i < n; ++i)
      SPHASE_REQUIRE(s.fluid.phase[i] >= 0 && s.fluid.phase[i] < static_cast<int>(cfg_.phases.size()),
                     "restore: particle " << s.fluid.id[i] << " has phase index " << s.fluid.phase[i] << " but the case has "
                                         << cfg_.phases.size() << " phases");
    walls_ = s.walls;
    const auto& wall_order = wall_cells_.build(walls_.x);
    for (std::size_t k = 0; k < wall_order.size(); ++k)
      SPHASE_REQUIRE(wall_order[k] == k, "restore: the wall particles are not in cell order");
    fluid_ = s.fluid;
    fluid_.x = s.x_at_build;
    lists_built_ = false;
    update_neighbour_lists();
    SPHASE_REQUIRE(fluid_.id == s.fluid.id, "restore: the fluid particles are not in the cell order of their last list build");
    fluid_.x = s.fluid.x;
    time_ = s.time;
    dt_ = s.dt;
    dt_initial_ = s.dt_initial;
    step_ = s.steps;
    list_builds_ = s.list_builds;
    limit_ = s.limit;
  }
  // ---- end of checkpoint and restart.

  /// Shortens the next step so that it ends exactly at t_target (for output times).
  void clip_dt_to(Real t_target) {
    if (time_ + dt_ > t_target && t_target > time_) dt_ = t_target - time_;
  }

  /// dρ_a/dt of the continuity form (eq. 11) at the current positions and velocities.
  void compute_density_rate() {
    const std::size_t n = fluid_.size();
    const VecD* x = fluid_.x.data();
    const VecD* xw = walls_.x.data();
    const VecD* v = fluid_.v.data();
    const Real* vol = fluid_.vol.data();
    const VecD* vw = walls_.v_wall.data();
    const Real* volw = walls_.vol.data();
    SPHASE_REQUIRE(lists_built_, "internal: neighbour lists not built");
    const Real r2max = support_ * support_;
    const std::uint32_t* js = fluid_nbrs_.neighbors();
    const std::uint32_t* ws = wall_nbrs_.neighbors();
    scalar_scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::uint64_t pairs = 0;
    #pragma omp parallel reduction(+ : pairs)
    {
      const Kernel kern = kernel_;
      std::vector<Real>& mine = scalar_scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      mine.assign(n, 0);
      Real* div = mine.data();
      std::uint64_t np = 0;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        Real di = 0;
        const VecD xi = x[i], ui = v[i];
        const Real vi = vol[i];
        // Branch-free over the lists: (dW/dr)/r is 0 beyond the support, and r = 0 gives ∇W = 0.
        for (std::size_t k = fluid_nbrs_.begin(i), e = fluid_nbrs_.end(i); k < e; ++k) {
          const std::uint32_t j = js[k];
          const VecD r = box_.min_image(xi - x[j]);
          const Real r2 = norm2(r);
          Real w, f;
          kern.value_and_derivative_over_r(std::sqrt(r2), w, f);
          // Each pair once: b's term has u_ba·∇_b W_ba = u_ab·∇_a W_ab.
          const VecD grad = r * f;
          const VecD uab = ui - v[j];
          di += ContinuityColagrossi2003::pair(uab, grad, vol[j]);
          div[j] += ContinuityColagrossi2003::pair(uab, grad, vi);
          np += 2 * (r2 < r2max);
        }
        for (std::size_t k = wall_nbrs_.begin(i), e = wall_nbrs_.end(i); k < e; ++k) {
          const std::uint32_t w = ws[k];
          const VecD r = box_.min_image(xi - xw[w]);
          const Real r2 = norm2(r);
          Real wk, f;
          kern.value_and_derivative_over_r(std::sqrt(r2), wk, f);
          di += ContinuityColagrossi2003::pair(VecD(ui - vw[w]), VecD(r * f), volw[w]);
          np += r2 < r2max;
        }
        div[i] += di;
      }
      pairs += np;
      const int nt = omp_get_num_threads();
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        fluid_.drho[i] = fluid_.rho[i] * thread_sum(scalar_scratch_, nt, i);
      }
    }
    continuity_pairs_ = pairs;
  }

  /// Recomputes density, pressure, wall fields and accelerations at the current positions.
  void evaluate() {
    update_neighbour_lists();
    if (cfg_.density == DensityMethod::Summation) number_density_pass();
    else state_from_density();
    wall_pass();
    if (cfg_.pressure_term == PressureTerm::DensityWeighted) force_pass<PressureTerm::DensityWeighted>();
    else force_pass<PressureTerm::HuAdams2006>();
  }

 private:
  void setup_phases() {
    SPHASE_REQUIRE(!cfg_.phases.empty(), "no phases defined");
    SPHASE_REQUIRE(cfg_.phases.size() <= kMaxPhases, "at most " << kMaxPhases << " phases are supported");
    const PhaseConfig& ref = cfg_.phases[cfg_.reference_phase];
    const Real p0 = ref.density * cfg_.sound_speed * cfg_.sound_speed / ref.gamma;
    c_max_ = 0;
    nu_max_ = 0;
    for (const auto& ph : cfg_.phases) {
      eos_.push_back(TaitEos{ph.density, ph.gamma, p0, cfg_.background_pressure});
      mu_.push_back(ph.viscosity);
      c_max_ = std::max(c_max_, eos_.back().sound_speed());
      nu_max_ = std::max(nu_max_, ph.viscosity / ph.density);
    }
    for (std::size_t a = 0; a < mu_.size(); ++a)
      for (std::size_t b = 0; b < mu_.size(); ++b) mu_pair_.push_back(ViscousHuAdams2006::pair_viscosity(mu_[a], mu_[b]));
    for (int d = 0; d < D; ++d) gravity_.g[d] = cfg_.gravity.empty() ? 0 : cfg_.gravity[d];
    gravity_.ramp_time = cfg_.gravity_ramp_time;
  }

  void setup_box() {
    for (int d = 0; d < D; ++d) {
      box_.lo[d] = cfg_.domain_min[d];
      box_.hi[d] = cfg_.domain_max[d];
      box_.periodic[d] = cfg_.boundary[d][0] == BoundaryKind::Periodic;
    }
    // The skin shrinks where a short periodic axis could not hold three cells of support + skin
    // (with no skin left the lists are rebuilt every step).
    list_radius_ = support_ * (1 + cfg_.neighbor_skin);
    for (int d = 0; d < D; ++d)
      if (box_.periodic[d]) list_radius_ = std::max(support_, std::min(list_radius_, box_.length(d) / 3));
    skin_ = list_radius_ - support_;
    const Real margin = (cases::wall_layer_count(cfg_) + 1) * cfg_.dx + list_radius_;
    fluid_cells_.configure(box_, list_radius_, margin);
    fluid_nbrs_.set_half(true);  // the fluid passes visit each fluid pair once
    wall_cells_.configure(box_, list_radius_, margin);
  }

  /// Number density Σ_b W_ab of a particle inside a full lattice of spacing dx.
  Real lattice_number_density() const {
    const int n = static_cast<int>(std::ceil(support_ / cfg_.dx));
    Real sigma = 0;
    std::array<int, D> i;
    i.fill(-n);
    while (true) {
      Real r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (i[d] * cfg_.dx) * (i[d] * cfg_.dx);
      sigma += kernel_.value(std::sqrt(r2));
      int d = 0;
      while (d < D && ++i[d] > n) i[d++] = -n;
      if (d == D) break;
    }
    return sigma;
  }

  void build_particles(const cases::FluidLattice<D>& lattice, const cases::WallLattice<D>& wl) {
    SPHASE_REQUIRE(!lattice.x.empty(), "the case's regions place no fluid particle in the domain");
    const Real lattice_volume = std::pow(cfg_.dx, D);
    // With number-density summation the mass is chosen so that the undisturbed lattice has
    // exactly the reference density (m = ρ0 / Σ_b W_ab); with the continuity form m = ρ0 dx^D.
    const Real volume = cfg_.density == DensityMethod::Summation ? 1 / lattice_number_density() : lattice_volume;
    fluid_.resize(lattice.x.size());
    // Initial density: ρ0 of the phase (at rest, p = p_bg everywhere) or hydrostatic; the mass
    // is that density times the particle's lattice volume either way.
    const std::vector<Real> rho_start =
        cfg_.hydrostatic_start
            ? cases::hydrostatic_densities<D>(lattice.x, lattice.phase, eos_, cfg_.gravity, cfg_.dx, cfg_.background_pressure)
            : std::vector<Real>{};
    for (std::size_t i = 0; i < lattice.x.size(); ++i) {
      const int ph = lattice.phase[i];
      SPHASE_REQUIRE(ph >= 0 && ph < static_cast<int>(cfg_.phases.size()), "internal: bad phase index " << ph);
      fluid_.x[i] = lattice.x[i];
      fluid_.v[i] = VecD{};
      fluid_.a[i] = VecD{};
      fluid_.phase[i] = ph;
      fluid_.rho[i] = rho_start.empty() ? cfg_.phases[ph].density : rho_start[i];
      fluid_.mass[i] = fluid_.rho[i] * volume;
      fluid_.drho[i] = 0;
      fluid_.vol[i] = volume;
      fluid_.p[i] = eos_[ph].pressure(fluid_.rho[i]);
      fluid_.id[i] = static_cast<std::int64_t>(i);
    }
    walls_.resize(wl.x.size());
    for (std::size_t i = 0; i < wl.x.size(); ++i) {
      walls_.x[i] = wl.x[i];
      walls_.v_wall[i] = VecD{};
      walls_.v_ghost[i] = VecD{};
      walls_.vol[i] = volume;
      walls_.p[i] = cfg_.background_pressure;
      walls_.no_slip[i] = wl.no_slip[i];
      walls_.id[i] = static_cast<std::int64_t>(i);
    }
    walls_.reorder(wall_cells_.build(walls_.x));
    wall_cells_.build(walls_.x);
  }

  void wrap_periodic(VecD& x) const {
    for (int d = 0; d < D; ++d) {
      if (!box_.periodic[d]) continue;
      const Real L = box_.length(d);
      if (x[d] < box_.lo[d]) x[d] += L;
      else if (x[d] >= box_.hi[d]) x[d] -= L;
    }
  }

  // Verlet lists: neighbours within the support plus a skin, rebuilt (with the sort by cell)
  // only when some particle has moved more than half the skin since the last build, so that
  // no pair within the support can be missing. The cell size is the support plus the skin,
  // which keeps the cell list valid for support-radius queries (walls, diagnostics) meanwhile.
  void update_neighbour_lists() {
    if (lists_built_) {
      Real max_d2 = 0;
      const std::size_t n = fluid_.size();
      #pragma omp parallel for schedule(static) reduction(max : max_d2)
      for (std::size_t i = 0; i < n; ++i) max_d2 = std::max(max_d2, norm2(box_.min_image(fluid_.x[i] - x_at_build_[i])));
      if (4 * max_d2 <= skin_ * skin_) return;
    }
    const auto& order = fluid_cells_.build(fluid_.x);
    bool identity = true;
    for (std::size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == k;
    if (!identity) {
      fluid_.reorder(order);
      fluid_cells_.build(fluid_.x);
    }
    const auto none = [](std::size_t) {};
    const auto none4 = [](std::size_t, std::uint32_t, const VecD&, Real) {};
    fluid_nbrs_.build(fluid_.x, fluid_cells_, fluid_.x, list_radius_, box_, none, none4, none);
    wall_nbrs_.build(fluid_.x, wall_cells_, walls_.x, list_radius_, box_, none, none4, none);
    x_at_build_ = fluid_.x;
    lists_built_ = true;
    ++list_builds_;
  }

  // Number density σ_a = Σ_b W_ab over fluid and wall neighbours (eq. 14), self included. Each
  // fluid pair is visited once (half list) and added to both particles through per-thread
  // accumulators; the pairs within the support and their kernel (dW/dr)/r are kept for the
  // force pass, which runs at the same positions.
  void number_density_pass() {
    const std::size_t n = fluid_.size();
    const VecD* x = fluid_.x.data();
    const Real r2max = support_ * support_;
    const Real w_self = NumberDensityHuAdams2006::pair(kernel_.value(0));
    const std::uint32_t* js = fluid_nbrs_.neighbors();
    fluid_pair_f_.resize(fluid_nbrs_.entry_count());
    fluid_pair_j_.resize(fluid_nbrs_.entry_count());
    fluid_pair_n_.resize(n);
    size_wall_pairs();
    Real* ff = fluid_pair_f_.data();
    std::uint32_t* fj = fluid_pair_j_.data();
    scalar_scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::uint64_t pairs = 0;
    #pragma omp parallel reduction(+ : pairs)
    {
      const Kernel kern = kernel_;  // a local copy: the stores below cannot alias it
      std::vector<Real>& mine = scalar_scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      mine.assign(n, 0);
      Real* sig = mine.data();
      std::uint64_t np = 0;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        Real si = w_self;
        const VecD xi = x[i];
        // Branch-free over the list (W = 0 beyond the support); the entries within the support
        // are compacted to the front of i's slots with their (dW/dr)/r.
        std::size_t c = fluid_nbrs_.begin(i);
        for (std::size_t k = c, e = fluid_nbrs_.end(i); k < e; ++k) {
          const std::uint32_t j = js[k];
          const Real r2 = norm2(box_.min_image(xi - x[j]));
          Real w, f;
          kern.value_and_derivative_over_r(std::sqrt(r2), w, f);
          w = NumberDensityHuAdams2006::pair(w);
          si += w;
          sig[j] += w;
          fj[c] = j;
          ff[c] = f;
          c += r2 < r2max;
        }
        fluid_pair_n_[i] = static_cast<std::uint32_t>(c - fluid_nbrs_.begin(i));
        keep_wall_pairs(i, kern, [&](Real w) { si += NumberDensityHuAdams2006::pair(w); });
        np += 2 * fluid_pair_n_[i] + wall_pair_n_[i];
        sig[i] += si;
      }
      pairs += np;
      const int nt = omp_get_num_threads();
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Real sigma = thread_sum(scalar_scratch_, nt, i);
        fluid_.rho[i] = NumberDensityHuAdams2006::density(fluid_.mass[i], sigma);
        fluid_.vol[i] = NumberDensityHuAdams2006::volume(sigma);
        fluid_.p[i] = eos_[fluid_.phase[i]].pressure(fluid_.rho[i]);
      }
    }
    pairs_ = pairs;
  }

  // Continuity form: volume and pressure from the advanced density, and the fluid–wall pairs
  // within the support (W, (dW/dr)/r, compacted as in the number-density pass) for the wall
  // and force passes.
  void state_from_density() {
    const std::size_t n = fluid_.size();
    size_wall_pairs();
    #pragma omp parallel
    {
      const Kernel kern = kernel_;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        fluid_.vol[i] = fluid_.mass[i] / fluid_.rho[i];
        fluid_.p[i] = eos_[fluid_.phase[i]].pressure(fluid_.rho[i]);
        keep_wall_pairs(i, kern, [](Real) {});
      }
    }
    pairs_ = continuity_pairs_;  // the density-rate pass of this step
  }

  void size_wall_pairs() {
    wall_pair_f_.resize(wall_nbrs_.entry_count());
    wall_pair_w_.resize(wall_nbrs_.entry_count());
    wall_pair_j_.resize(wall_nbrs_.entry_count());
    wall_pair_n_.resize(fluid_.size());
  }

  // Fluid particle i's wall neighbours within the support, compacted to the front of its list
  // slots with W and (dW/dr)/r (for the wall and force passes); on_weight(W) sees every list
  // entry in order (W = 0 beyond the support). Branch-free over the list.
  template <class OnWeight>
  void keep_wall_pairs(std::size_t i, const Kernel& kern, OnWeight&& on_weight) {
    const VecD xi = fluid_.x[i];
    const VecD* xw = walls_.x.data();
    const std::uint32_t* ws = wall_nbrs_.neighbors();
    const Real r2max = support_ * support_;
    std::uint32_t* kept_j = wall_pair_j_.data();
    Real* kept_w = wall_pair_w_.data();
    Real* kept_f = wall_pair_f_.data();
    std::size_t c = wall_nbrs_.begin(i);
    for (std::size_t k = c, e = wall_nbrs_.end(i); k < e; ++k) {
      const std::uint32_t w_idx = ws[k];
      const Real r2 = norm2(box_.min_image(xi - xw[w_idx]));
      Real w, f;
      kern.value_and_derivative_over_r(std::sqrt(r2), w, f);
      on_weight(w);
      kept_j[c] = w_idx;
      kept_w[c] = w;
      kept_f[c] = f;
      c += r2 < r2max;
    }
    wall_pair_n_[i] = static_cast<std::uint32_t>(c - wall_nbrs_.begin(i));
  }

  /// Σ_t scratch[t][i] over the first nt per-thread accumulators, in thread order.
  template <class T>
  static T thread_sum(const std::vector<std::vector<T>>& scratch, int nt, std::size_t i) {
    T sum{};
    for (int t = 0; t < nt; ++t) sum += scratch[static_cast<std::size_t>(t)][i];
    return sum;
  }

  /// Wall pressure and ghost velocity from the fluid (Adami et al. 2012). In multiphase cases
  /// the pressure is also extrapolated from each phase's own neighbours, and a fluid particle
  /// sees the wall pressure of its phase: mixing a liquid's hydrostatic head ρ_l g Δy into the
  /// pressure a gas particle sees next to a wall would accelerate it by ~ρ_l/ρ_g · g.
  /// Computed from the fluid side over the fluid–wall pairs kept by the density (or state)
  /// pass, added into per-thread wall accumulators and merged in thread order.
  void wall_pass() {
    using Acc = typename WallAdami2012<D>::Accumulator;
    const std::size_t n = fluid_.size();
    const std::size_t nw = walls_.size();
    const std::size_t nph = eos_.size();
    const std::size_t slots = nph > 1 ? nph + 1 : 1;  // [0] all phases, [1 + k] phase k
    const VecD* x = fluid_.x.data();
    const VecD* xw = walls_.x.data();
    const VecD body = gravity_.at(time_);
    wall_phase_pressure_.resize(nw * nph);
    wall_scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::uint64_t pairs = 0;
    #pragma omp parallel reduction(+ : pairs)
    {
      std::vector<Acc>& mine = wall_scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      mine.assign(nw * slots, Acc{});
      std::uint64_t np = 0;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const Real p_i = fluid_.p[i], rho_i = fluid_.rho[i];
        const VecD xi = x[i], vi = fluid_.v[i];
        const std::size_t ph = 1 + static_cast<std::size_t>(fluid_.phase[i]);
        const std::size_t b0 = wall_nbrs_.begin(i), e0 = b0 + wall_pair_n_[i];
        for (std::size_t c = b0; c < e0; ++c) {
          const std::uint32_t w = wall_pair_j_[c];
          const Real wgt = wall_pair_w_[c];
          const VecD r_wf = box_.min_image(xw[w] - xi);
          mine[w * slots].add(wgt, p_i, rho_i, r_wf, vi);
          if (slots > 1) mine[w * slots + ph].add(wgt, p_i, rho_i, r_wf, vi);
        }
        np += e0 - b0;
      }
      pairs += np;
      const int nt = omp_get_num_threads();
      #pragma omp for schedule(static)
      for (std::size_t w = 0; w < nw; ++w) {
        std::array<Acc, kMaxPhases + 1> acc{};
        for (int t = 0; t < nt; ++t)
          for (std::size_t k = 0; k < slots; ++k) acc[k].merge(wall_scratch_[static_cast<std::size_t>(t)][w * slots + k]);
        const Real p_all = WallAdami2012<D>::pressure(acc[0], body, cfg_.background_pressure);
        walls_.p[w] = p_all;
        for (std::size_t k = 0; k < nph; ++k)
          wall_phase_pressure_[w * nph + k] = nph > 1 ? WallAdami2012<D>::pressure(acc[1 + k], body, p_all) : p_all;
        walls_.v_ghost[w] = walls_.no_slip[w] ? WallAdami2012<D>::ghost_velocity(acc[0], walls_.v_wall[w])
                                              : walls_.v_wall[w];
      }
    }
    pairs_ += pairs;
  }

  // Pressure (eq. 15 or the density-weighted form) and viscous (eq. 16) forces from fluid and
  // wall neighbours, then a = F/m + g (− settling damping). Fluid pairs are visited once (half
  // list): both pair terms are antisymmetric, F_ba = −F_ab, so the pair's force is added to a
  // and subtracted from b through per-thread accumulators. With number-density summation the
  // kernel's (dW/dr)/r comes from the density pass (same positions).
  template <PressureTerm Pressure>
  void force_pass() {
    const std::size_t n = fluid_.size();
    const VecD body = gravity_.at(time_);
    const Real damping = time_ < cfg_.damping_until ? cfg_.damping_rate : 0;  // settling only
    const VecD* x = fluid_.x.data();
    const VecD* xw = walls_.x.data();
    const VecD* v = fluid_.v.data();
    const Real* p = fluid_.p.data();
    const Real* vol = fluid_.vol.data();
    const Real* rho = fluid_.rho.data();
    const std::int32_t* ph = fluid_.phase.data();
    const VecD* vg = walls_.v_ghost.data();
    const Real* pw = wall_phase_pressure_.data();
    const std::size_t nph = eos_.size();
    const Real* volw = walls_.vol.data();
    const std::int32_t* noslip = walls_.no_slip.data();
    const std::uint32_t* js = fluid_nbrs_.neighbors();
    const bool cached = cfg_.density == DensityMethod::Summation;
    const Real* ff = fluid_pair_f_.data();
    const Real* fw = wall_pair_f_.data();
    const std::uint32_t* fj = fluid_pair_j_.data();
    const std::uint32_t* fwj = wall_pair_j_.data();
    const Real r2max = support_ * support_;
    // (dW/dr)/r at r², 0 beyond the support, without a branch.
    auto kernel_f = [&](Real r2) -> Real {
      Real w, f;
      kernel_.value_and_derivative_over_r(std::sqrt(r2), w, f);
      return f;
    };
    vector_scratch_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    std::uint64_t pairs = 0;
    #pragma omp parallel reduction(+ : pairs)
    {
      std::vector<VecD>& mine = vector_scratch_[static_cast<std::size_t>(omp_get_thread_num())];
      mine.assign(n, VecD{});
      VecD* fa = mine.data();
      std::uint64_t np = 0;
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        VecD fi{};
        const VecD xi = x[i], vi = v[i];
        const Real p_i = p[i], voli = vol[i], rhoi = rho[i];
        const Real* mu_row = mu_pair_.data() + static_cast<std::size_t>(ph[i]) * nph;
        // m_a a_a contribution of a pair; r·∇W = r² (dW/dr)/r. Pairs beyond the support (in the
        // uncompacted list) have (dW/dr)/r = 0 and add exactly nothing; so do coincident ones.
        auto fluid_pair = [&](std::uint32_t j, Real f_over_r) {
          const VecD r = box_.min_image(xi - x[j]);
          const Real r2 = norm2(r);
          const VecD grad = r * f_over_r;
          VecD f;
          if constexpr (Pressure == PressureTerm::DensityWeighted)
            f = PressureDensityWeightedAdami2012::pair_force(p_i, rhoi, voli, p[j], rho[j], vol[j], grad);
          else
            f = PressureHuAdams2006::pair_force(p_i, voli, p[j], vol[j], grad);
          f += ViscousHuAdams2006::pair_force(mu_row[ph[j]], voli, vol[j], r2 * f_over_r, r2, eta2_, VecD(vi - v[j]));
          fi += f;
          fa[j] -= f;
        };
        auto wall_pair = [&](std::uint32_t w, Real f_over_r) {
          const VecD r = box_.min_image(xi - xw[w]);
          const Real r2 = norm2(r);
          const VecD grad = r * f_over_r;
          const Real p_w = pw[w * nph + static_cast<std::size_t>(ph[i])];
          VecD f;
          if constexpr (Pressure == PressureTerm::DensityWeighted)
            // Wall density for this pair from the wall pressure through a's EOS (Adami et al. 2012).
            f = PressureDensityWeightedAdami2012::pair_force(p_i, rhoi, voli, p_w, eos_[ph[i]].density(p_w), volw[w], grad);
          else
            f = PressureHuAdams2006::pair_force(p_i, voli, p_w, volw[w], grad);
          if (noslip[w]) f += ViscousHuAdams2006::pair_force(mu_[ph[i]], voli, volw[w], r2 * f_over_r, r2, eta2_, VecD(vi - vg[w]));
          fi += f;
        };
        if (cached) {
          const std::size_t b0 = fluid_nbrs_.begin(i), e0 = b0 + fluid_pair_n_[i];
          for (std::size_t c = b0; c < e0; ++c) fluid_pair(fj[c], ff[c]);
          np += 2 * fluid_pair_n_[i];
        } else {
          for (std::size_t k = fluid_nbrs_.begin(i), e = fluid_nbrs_.end(i); k < e; ++k) {
            const Real r2 = norm2(box_.min_image(xi - x[js[k]]));
            fluid_pair(js[k], kernel_f(r2));
            np += 2 * (r2 < r2max);
          }
        }
        // Fluid–wall pairs: kept by the density pass (summation) or the state pass (continuity).
        const std::size_t b1 = wall_nbrs_.begin(i), e1 = b1 + wall_pair_n_[i];
        for (std::size_t c = b1; c < e1; ++c) wall_pair(fwj[c], fw[c]);
        np += wall_pair_n_[i];
        fa[i] += fi;
      }
      pairs += np;
      const int nt = omp_get_num_threads();
      #pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        fluid_.a[i] = thread_sum(vector_scratch_, nt, i) / fluid_.mass[i] + body - damping * v[i];
      }
    }
    pairs_ += pairs;
  }

  Real compute_dt() {
    const std::size_t n = fluid_.size();
    Real vmax2 = 0, amax2 = 0;
    #pragma omp parallel for schedule(static) reduction(max : vmax2, amax2)
    for (std::size_t i = 0; i < n; ++i) {
      vmax2 = std::max(vmax2, norm2(fluid_.v[i]));
      amax2 = std::max(amax2, norm2(fluid_.a[i]));
    }
    const Real h = kernel_.h;
    Real dt = cfg_.cfl * h / (c_max_ + std::sqrt(vmax2));
    limit_ = StepLimit::Acoustic;
    if (nu_max_ > 0) {
      const Real dv = cfg_.viscous_factor * h * h / nu_max_;
      if (dv < dt) { dt = dv; limit_ = StepLimit::Viscous; }
    }
    if (amax2 > 0) {
      const Real df = cfg_.force_factor * std::sqrt(h / std::sqrt(amax2));
      if (df < dt) { dt = df; limit_ = StepLimit::BodyForce; }
    }
    if (cfg_.dt_max > 0 && cfg_.dt_max < dt) { dt = cfg_.dt_max; limit_ = StepLimit::Maximum; }
    return dt;
  }

  [[noreturn]] void fail(std::size_t i, const std::string& quantity, Real value) const {
    std::ostringstream os;
    os << "unstable at step " << step_ << ", t = " << time_ << ": particle " << fluid_.id[i]
       << " (phase '" << cfg_.phases[fluid_.phase[i]].name << "', at";
    for (int d = 0; d < D; ++d) os << ' ' << fluid_.x[i][d];
    os << "): " << quantity << " = " << value;
    throw InstabilityError(os.str());
  }

  void check_stability() const {
    const std::size_t n = fluid_.size();
    const Real vlimit = c_max_;  // a velocity reaching the sound speed is a blow-up in WCSPH
    std::size_t bad = n;
    #pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i) {
      const Real dev = std::abs(fluid_.rho[i] / eos_[fluid_.phase[i]].rho0 - 1);
      const Real v2 = norm2(fluid_.v[i]);
      bool ok = std::isfinite(dev) && std::isfinite(v2) && std::isfinite(norm2(fluid_.x[i]));
      ok = ok && dev <= cfg_.max_density_deviation && v2 <= vlimit * vlimit;
      if (!ok) bad = std::min(bad, i);
    }
    if (bad == n) {
      if (dt_initial_ > 0 && dt_ < cfg_.dt_collapse_factor * dt_initial_) {
        std::ostringstream os;
        os << "unstable at step " << step_ << ", t = " << time_ << ": time step collapsed to " << dt_
           << " (initial " << dt_initial_ << ")";
        throw InstabilityError(os.str());
      }
      return;
    }
    const std::size_t i = bad;
    if (!std::isfinite(norm2(fluid_.x[i]))) fail(i, "position (not finite)", norm2(fluid_.x[i]));
    if (!std::isfinite(fluid_.rho[i])) fail(i, "density (not finite)", fluid_.rho[i]);
    if (!std::isfinite(norm2(fluid_.v[i]))) fail(i, "velocity (not finite)", norm2(fluid_.v[i]));
    const Real dev = std::abs(fluid_.rho[i] / eos_[fluid_.phase[i]].rho0 - 1);
    if (dev > cfg_.max_density_deviation)
      fail(i, "relative density deviation |rho/rho0 - 1| (limit " + std::to_string(cfg_.max_density_deviation) + ")", dev);
    fail(i, "speed |u| (limit: sound speed " + std::to_string(vlimit) + ")", norm(fluid_.v[i]));
  }

  SimulationConfig cfg_;
  Kernel kernel_;
  Real support_, eta2_;
  std::vector<TaitEos> eos_;
  std::vector<Real> mu_;
  std::vector<Real> mu_pair_;   // harmonic-mean viscosity per phase pair [a * n_phases + b]
  Real c_max_ = 0, nu_max_ = 0;
  Gravity<D> gravity_;
  Box<D> box_{};
  CellList<D> fluid_cells_, wall_cells_;
  FluidSet<D> fluid_;
  WallSet<D> walls_;
  Real time_ = 0, dt_ = 0, dt_initial_ = 0;
  long step_ = 0;
  StepLimit limit_ = StepLimit::Acoustic;
  std::uint64_t pairs_ = 0, continuity_pairs_ = 0;
  std::vector<Real> wall_phase_pressure_;   // [wall * n_phases + phase]
  NeighborList<D> fluid_nbrs_, wall_nbrs_;  // fluid→fluid (half) and fluid→wall within list_radius_
  // Pairs within the support found by the density pass, compacted to the front of each
  // particle's list slots: neighbour, (dW/dr)/r, and the count per particle.
  std::vector<std::uint32_t> fluid_pair_j_, wall_pair_j_;
  std::vector<Real> fluid_pair_f_, wall_pair_f_, wall_pair_w_;
  std::vector<std::uint32_t> fluid_pair_n_, wall_pair_n_;
  std::vector<std::vector<typename WallAdami2012<D>::Accumulator>> wall_scratch_;
  std::vector<std::vector<Real>> scalar_scratch_;  // per-thread accumulators of the symmetric passes
  std::vector<std::vector<VecD>> vector_scratch_;
  std::vector<VecD> x_at_build_;            // positions when the lists were built
  bool lists_built_ = false;
  long list_builds_ = 0;
  Real skin_ = 0, list_radius_ = 0;
};

}  // namespace sphase
