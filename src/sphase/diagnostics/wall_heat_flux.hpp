#pragma once
// Heat exchanged between the fluid and each wall particle, by the conduction term's wall pairs
// (physics/heat/conduction_cleary_monaghan1999.hpp), and the Nusselt number of a wall side from
// it. The wall heat flux is what the discrete energy equation actually exchanges with the wall,
// so the mean Nusselt number is consistent with the heat balance of the fluid:
//   Q_w = −Σ_a Q_aw  (heat into wall particle w) [W] (per unit depth in 2-D),
//   q(s) = Σ_{w in the bin of s} Q_w / Δs  along the side's tangential coordinate s [W/m],
//   Nu(s) = q(s) L / (k ΔT),  Nu_mean = Σ_w Q_w L / (k ΔT A_side)  (A_side: side length in 2-D).
// Corner particles, which carry the side's condition but lie beyond its extent, count in the
// mean and in no local bin.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sphase/core/particle_set.hpp"
#include "sphase/neighbors/cell_list.hpp"
#include "sphase/physics/heat/conduction_cleary_monaghan1999.hpp"

namespace sphase {

/// Heat into each wall particle from the fluid [W]; k per phase [W/(m K)], eta2 = (0.01 h)²,
/// volume_scale2 the conduction term's s0² (lattice_kernel_sum of the kernel at the spacing, squared).
template <int D, class Kernel>
std::vector<Real> wall_heat_inflow(const FluidSet<D>& f, const WallSet<D>& w, const CellList<D>& fluid_cells,
                                   const Kernel& kernel, const std::vector<Real>& k, Real eta2, Real volume_scale2) {
  std::vector<Real> q(w.size(), 0);
  #pragma omp parallel for schedule(static)
  for (std::size_t kw = 0; kw < w.size(); ++kw) {
    Real sum = 0;
    fluid_cells.for_each_neighbor(w.x[kw], f.x, kernel.support(), [&](std::uint32_t a, const Vec<D>& r_wa, Real r2) {
      Real wv, fv;
      kernel.value_and_derivative_over_r(std::sqrt(r2), wv, fv);
      const Vec<D> r = -r_wa;  // r_aw
      const Real ka = ConductionClearyMonaghan1999::pair_conductivity(k[static_cast<std::size_t>(f.phase[a])], w.conductivity[kw]);
      const Real q_aw = ConductionClearyMonaghan1999::pair_heat(ka, f.vol[a], w.vol[kw], f.T[a] - w.T[kw], r2 * fv, r2, eta2) -
                        2 * f.vol[a] * w.vol[kw] * w.q[kw] * dot(w.n_in[kw], r) * r2 * fv / (r2 + eta2);
      sum -= volume_scale2 * q_aw;
    });
    q[kw] = sum;
  }
  return q;
}

struct WallNusselt {
  std::vector<Real> s, nu;  // bin centres along the tangential axis, local Nu
  Real mean = 0;            // mean Nu over the side
  Real total = 0;           // Σ Q_w into the side's wall particles [W]
};

/// Local and mean Nusselt number of wall side `side` (2 axis + 0 min / 1 max) along axis
/// `along`: heat into the wall counts positive (a cold wall). L, k, ΔT: the reference length,
/// conductivity and temperature difference; bins of width ds over [lo, hi] of `along`; in 3-D
/// the other tangential direction is summed over (divide by its extent: `depth`).
template <int D>
WallNusselt wall_nusselt(const WallSet<D>& w, const std::vector<Real>& inflow, int side, int along, Real lo, Real hi,
                         Real ds, Real L, Real k, Real dT, Real depth = 1) {
  const int nb = std::max(1, static_cast<int>(std::lround((hi - lo) / ds)));
  std::vector<Real> q(static_cast<std::size_t>(nb), 0);
  WallNusselt out;
  for (std::size_t kw = 0; kw < w.size(); ++kw) {
    if (w.thermal_side[kw] != side) continue;
    out.total += inflow[kw];
    // Corner particles lie beyond the side's extent: in the mean, not in a local bin.
    if (w.x[kw][along] < lo || w.x[kw][along] > hi) continue;
    const int b = std::clamp(static_cast<int>(std::floor((w.x[kw][along] - lo) / ds)), 0, nb - 1);
    q[static_cast<std::size_t>(b)] += inflow[kw];
  }
  for (int b = 0; b < nb; ++b) {
    out.s.push_back(lo + (b + 0.5) * ds);
    out.nu.push_back(q[static_cast<std::size_t>(b)] / (ds * depth) * L / (k * dT));
  }
  out.mean = out.total / ((hi - lo) * depth) * L / (k * dT);
  return out;
}

}  // namespace sphase
