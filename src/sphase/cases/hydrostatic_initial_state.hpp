#pragma once
// Hydrostatic initial density of a lattice at rest under gravity along one axis: each particle
// gets the density its phase's EOS gives at the weight of the column above it,
//   dp/dz = −ρ(p) |g|,  p = p_top at the top of the column,
// integrated down each lattice column cell by cell (half a cell of the upper particle's phase,
// half of the lower one's), so a gas over a liquid makes the pressure jump at the interface
// continuous. Starting from this state spares a settling transient that, at a density ratio of
// 1000, leaves a row-to-row pressure zigzag next to the interface which relaxes only slowly
// (alternating row pressures are nearly invisible to the pressure gradient operator).
// Units: p [Pa], ρ [kg/m³], g [m/s²], lengths [m].
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/core/types.hpp"
#include "sphase/physics/eos/tait.hpp"

namespace sphase::cases {

/// Densities ρ_i of particles on a lattice of spacing dx (x, phase), gravity g along one axis
/// (the other components zero), the pressure p_top at the top of every column (the lid or free
/// surface, half a spacing above the top particle). Below an empty gap in a column the integral
/// starts again from p_top (the part below has a free surface of its own).
/// With heat transfer, `weight[i]` is the factor φ_i on g of particle i (Boussinesq:
/// 1 − β (T − T_ref), or −β (T − T_ref) without the weight) and `scale[i]` the factor s_i on
/// its reference density (non-Boussinesq: ρ = s_i ρ_EOS(p)); empty: 1.
template <int D>
std::vector<Real> hydrostatic_densities(const std::vector<Vec<D>>& x, const std::vector<std::int32_t>& phase,
                                        const std::vector<TaitEos>& eos, const std::vector<Real>& g, Real dx,
                                        Real p_top, const std::vector<Real>& weight = {},
                                        const std::vector<Real>& scale = {}) {
  int axis = -1;
  for (int d = 0; d < D; ++d)
    if (g[d] != 0) {
      SPHASE_REQUIRE(axis < 0, "body_force.initial_pressure = \"hydrostatic\" needs gravity along one coordinate axis");
      axis = d;
    }
  SPHASE_REQUIRE(axis >= 0, "body_force.initial_pressure = \"hydrostatic\" needs a non-zero gravity");
  const Real g_abs = std::abs(g[axis]);
  const Real up = g[axis] < 0 ? 1 : -1;  // +1 when "up" is the +axis direction
  // Columns: particles with the same lateral lattice coordinates.
  std::map<std::array<long, D>, std::vector<std::size_t>> columns;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::array<long, D> key{};
    for (int d = 0; d < D; ++d) key[d] = d == axis ? 0 : std::lround(x[i][d] / dx * 2);
    columns[key].push_back(i);
  }
  std::vector<Real> rho(x.size());
  // ρ at pressure p of particle i; the column integral uses each half cell's own particle.
  auto rho_of = [&](std::size_t i, Real p) {
    return eos[static_cast<std::size_t>(phase[i])].density(p) * (scale.empty() ? Real(1) : scale[i]);
  };
  // Weight per unit volume and length: ρ φ |g|.
  auto weight_of = [&](std::size_t i, Real p) { return rho_of(i, p) * (weight.empty() ? Real(1) : weight[i]) * g_abs; };
  for (auto& [key, idx] : columns) {
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return up * x[a][axis] > up * x[b][axis]; });
    Real p = p_top;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k];
      // Half a cell (or, for the top particle, the half cell up to the lid) of i's own phase,
      // after the lower half cell of the particle above.
      const Real gap = k > 0 ? up * (x[idx[k - 1]][axis] - x[i][axis]) : 0;
      SPHASE_REQUIRE(k == 0 || gap > 0.5 * dx, "body_force.initial_pressure = \"hydrostatic\": two particles "
                                                   << gap << " apart in a column (lattice spacing " << dx << ")");
      if (k > 0 && gap < 1.5 * dx) {
        const std::size_t j = idx[k - 1];
        p += 0.5 * gap * weight_of(j, p);
        // Fixed-point iterations for ρ(p) over the lower half cell.
        Real pl = p;
        for (int it = 0; it < 3; ++it) pl = p + 0.5 * gap * weight_of(i, 0.5 * (p + pl));
        p = pl;
      } else {  // top of a column, or of a part below an empty gap (a free surface of its own)
        p = p_top;
        Real pl = p;
        for (int it = 0; it < 3; ++it) pl = p + 0.5 * dx * weight_of(i, 0.5 * (p + pl));
        p = pl;
      }
      rho[i] = rho_of(i, p);
    }
  }
  return rho;
}

}  // namespace sphase::cases
