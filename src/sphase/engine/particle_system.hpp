#pragma once
// The particles of a run with their neighbour search: fluid and wall sets, the box, the cell
// lists, the Verlet lists and the pairs kept by the last listing pass, and the clock. Schemes
// advance it; the solver owns it.
#include <omp.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "sphase/core/simulation_config.hpp"
#include "sphase/engine/pair_loop.hpp"
#include "sphase/engine/solver_state.hpp"
#include "sphase/neighbors/cell_list.hpp"
#include "sphase/neighbors/neighbor_list.hpp"

namespace sphase {

template <int D, class Kernel>
struct ParticleSystem {
  using VecD = Vec<D>;

  SimulationConfig cfg;
  Kernel kernel;
  Real support;
  Box<D> box{};
  FluidSet<D> fluid;
  WallSet<D> walls;
  CellList<D> fluid_cells, wall_cells;
  NeighborList<D> fluid_nbrs, wall_nbrs;  // fluid→fluid (half) and fluid→wall within list_radius
  KeptPairs kept;
  PassScratch scratch;                    // per-thread accumulators of the passes
  std::vector<VecD> x_at_build;           // positions when the lists were built
  bool lists_built = false;
  long list_builds = 0;
  Real skin = 0, list_radius = 0;

  Real time = 0, dt = 0, dt_initial = 0;
  long steps = 0;
  StepLimit limit = StepLimit::Acoustic;
  std::uint64_t pairs = 0;  // pair interactions of the last step (all passes)
  // Heat transfer: Σ_i m_i dH_i/dt of the last evaluation [W], and the heat the kicks have added
  // with it since t = 0, Σ_kicks Δt_kick Σ_i m_i dH_i/dt [J]: the fluid pairs of the conduction
  // term exchange heat in equal and opposite amounts, so this is the heat through the walls.
  Real heat_rate = 0, heat_in = 0;
  BoilingTally boiling{};  // what boiling has done since t = 0 (engine/schemes/boiling.hpp)

  /// Σ_i m_i dH_i/dt in particle order (the same digits on any thread count) [W].
  Real sum_heat_rate() const {
    Real rate = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i) rate += fluid.mass[i] * fluid.dHdt[i];
    return rate;
  }

  /// The particle changes of one step, applied together (apply_changes): copies of particles
  /// (each with a new id; `edit(f, k, i)` sets the fields of the k-th copy, at index i) and
  /// removals (`remove`: empty, or one flag per particle as they were before the copies).
  struct Changes {
    std::vector<std::size_t> copy_from;
    std::vector<std::uint8_t> remove;
    std::function<void(FluidSet<D>&, std::size_t, std::size_t)> edit;
    bool empty() const { return copy_from.empty() && remove.empty(); }
  };
  Changes pending;  // applied by the next step after its drift, before its force evaluation

  explicit ParticleSystem(const SimulationConfig& c) : cfg(c), kernel(c.h_over_dx * c.dx), support(c.support()) {}

  /// What the passes run over (call outside a parallel region).
  PairLoopContext<D, Kernel> pair_context() {
    scratch.prepare(omp_get_max_threads());
    return {&fluid, &walls, &fluid_nbrs, &wall_nbrs, &kept, &scratch, box, kernel, support};
  }

  void wrap_periodic(VecD& x) const {
    for (int d = 0; d < D; ++d) {
      if (!box.periodic[d]) continue;
      const Real L = box.length(d);
      if (x[d] < box.lo[d]) x[d] += L;
      else if (x[d] >= box.hi[d]) x[d] -= L;
    }
  }

  /// Squared distance particle i has moved since the last list build.
  Real moved2(std::size_t i) const { return norm2(box.min_image(fluid.x[i] - x_at_build[i])); }

  /// Whether a particle that moved sqrt(max_moved2) since the last build may have a pair
  /// within the support missing from the lists (moved more than half the skin).
  bool lists_stale(Real max_moved2) const { return !lists_built || 4 * max_moved2 > skin * skin; }

  // Verlet lists: neighbours within the support plus a skin, rebuilt (with the sort by cell)
  // only when some particle has moved more than half the skin since the last build, so that
  // no pair within the support can be missing. The cell size is the support plus the skin,
  // which keeps the cell list valid for support-radius queries (walls, diagnostics) meanwhile.
  void rebuild_lists() {
    const auto& order = fluid_cells.build(fluid.x);
    bool identity = true;
    for (std::size_t k = 0; k < order.size() && identity; ++k) identity = order[k] == k;
    if (!identity) {
      fluid.reorder(order);
      fluid_cells.build(fluid.x);
    }
    const auto none = [](std::size_t) {};
    const auto none4 = [](std::size_t, std::uint32_t, const VecD&, Real) {};
    fluid_nbrs.build(fluid.x, fluid_cells, fluid.x, list_radius, box, none, none4, none);
    wall_nbrs.build(fluid.x, wall_cells, walls.x, list_radius, box, none, none4, none);
    x_at_build = fluid.x;
    lists_built = true;
    ++list_builds;
  }

  /// Applies the pending changes as one batch: the copies appended and edited, the marked
  /// particles removed, and the lists marked for one rebuild (the next update or step).
  void apply_changes() {
    if (pending.empty()) return;
    const std::size_t n0 = fluid.size();
    SPHASE_REQUIRE(pending.remove.empty() || pending.remove.size() == n0,
                   "internal: a removal mask of " << pending.remove.size() << " for " << n0 << " particles");
    const std::size_t first = fluid.append_copies(pending.copy_from);
    if (pending.edit)
      for (std::size_t k = 0; k < pending.copy_from.size(); ++k) pending.edit(fluid, k, first + k);
    if (!pending.remove.empty()) {
      pending.remove.resize(fluid.size(), 0);
      fluid.remove_marked(pending.remove);
      SPHASE_REQUIRE(fluid.size() > 0, "every fluid particle was removed");
    }
    pending = Changes{};
    lists_built = false;
  }

  /// Rebuilds the lists if they may miss a pair (one parallel scan of the displacements).
  void update_lists() {
    if (lists_built) {
      Real max_d2 = 0;
      const std::size_t n = fluid.size();
      #pragma omp parallel for schedule(static) reduction(max : max_d2)
      for (std::size_t i = 0; i < n; ++i) max_d2 = std::max(max_d2, moved2(i));
      if (!lists_stale(max_d2)) return;
    }
    rebuild_lists();
  }
};

}  // namespace sphase
