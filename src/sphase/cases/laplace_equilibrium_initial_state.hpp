#pragma once
// Initial density of a lattice holding drops and bubbles: each enclosed body starts at the
// pressure of the fluid around it plus its Laplace jump, the fluid around it hydrostatic as if
// the body were not there (body_force.initial_pressure = "equilibrium").
//
// A body is a connected set of lattice sites of one phase (face neighbours, periodic axes
// wrapped) that touches no wall and no empty site, does not span a periodic axis, and whose
// other-phase face neighbours all belong to one other body, its surroundings S. Bodies nest
// (a bubble in a drop in a gas). The pressure is
//   continuous fluid:  dp/dz = −ρ(p) |g| down each column (cases/hydrostatic_initial_state.hpp),
//                      every enclosed site counted as the phase of the outermost continuous
//                      fluid around it, so that the fluid below a bubble carries the full weight
//                      of the column above it (the column integral through the gas would leave it
//                      ρ_l g 2R low beside its neighbours: a lateral jump that starts pressure
//                      waves across the domain);
//   enclosed body B:   p_B(x) = p̄_S + σ_SB (D − 1)/R + ρ0_B |g| (z_B − z),
//                      p̄_S the mean over B's sites of the pressure its surroundings would have
//                      there (for a linear field the value at B's centroid z_B), σ_SB the
//                      surface-tension coefficient of the pair (0 when the case sets none),
//                      R the radius of the disc (2-D) or sphere (3-D) of B's lattice volume
//                      N dx^D, and ρ0_B the reference density of B's phase (its own weight over
//                      a body a few spacings tall changes ρ by a fraction of the EOS's
//                      compressibility, far below the round-off of the jump).
// The jump is that of a circle or sphere of B's volume: a perturbed drop starts at its mean
// curvature's jump. Without gravity the continuous fluid is at p_top.
// Each particle's density is its phase's EOS at its pressure, ρ = ρ_EOS(p).
// Units: p [Pa], ρ [kg/m³], g [m/s²], σ [N/m], lengths [m].
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <numeric>
#include <set>
#include <unordered_map>
#include <vector>

#include "sphase/cases/hydrostatic_initial_state.hpp"
#include "sphase/core/error.hpp"
#include "sphase/core/types.hpp"
#include "sphase/physics/eos/tait.hpp"

namespace sphase::cases {

/// One enclosed body of the initial lattice.
struct EnclosedBody {
  std::int32_t phase = 0, surrounding_phase = 0;
  std::size_t particles = 0;
  Real radius = 0;        // radius of the disc / sphere of its lattice volume [m]
  Real laplace_jump = 0;  // σ (D − 1)/R [Pa]
  Real pressure = 0;      // p_B at its centroid [Pa]
};

/// Densities of the particles (x, phase) on a lattice of spacing dx filling cells of the box
/// [lo, hi] (periodic[d]: axis d wraps), gravity g (zero, or along one axis), the pressure
/// p_top at the top of the columns (or everywhere without gravity), sigma(a, b) the
/// surface-tension coefficient of a phase pair. `bodies` (optional) receives the enclosed bodies.
template <int D>
std::vector<Real> laplace_equilibrium_densities(const std::vector<Vec<D>>& x, const std::vector<std::int32_t>& phase,
                                                const std::vector<TaitEos>& eos, const std::vector<Real>& g, Real dx, Real p_top,
                                                const std::vector<Real>& lo, const std::vector<Real>& hi,
                                                const std::array<bool, D>& periodic,
                                                const std::function<Real(std::int32_t, std::int32_t)>& sigma,
                                                std::vector<EnclosedBody>* bodies = nullptr) {
  const std::size_t n = x.size();
  std::array<long, D> cells{};
  for (int d = 0; d < D; ++d) cells[d] = std::lround((hi[d] - lo[d]) / dx);
  std::vector<std::array<long, D>> site(n);
  std::unordered_map<long long, std::size_t> at;  // linear site index -> particle
  auto linear = [&](const std::array<long, D>& s) {
    long long k = 0;
    for (int d = D - 1; d >= 0; --d) k = k * cells[d] + s[d];
    return k;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      site[i][d] = std::lround((x[i][d] - lo[d]) / dx - 0.5);
      SPHASE_REQUIRE(site[i][d] >= 0 && site[i][d] < cells[d] && std::abs(lo[d] + (site[i][d] + 0.5) * dx - x[i][d]) < 1e-6 * dx,
                     "body_force.initial_pressure = \"equilibrium\" needs the particles on the domain's lattice");
    }
    SPHASE_REQUIRE(at.emplace(linear(site[i]), i).second, "body_force.initial_pressure = \"equilibrium\": two particles on one lattice site");
  }
  // Face neighbours of particle i: -1 for an empty site, -2 outside a wall.
  auto neighbours = [&](std::size_t i, auto&& visit) {
    for (int d = 0; d < D; ++d)
      for (int s : {-1, 1}) {
        std::array<long, D> o = site[i];
        o[d] += s;
        if (o[d] < 0 || o[d] >= cells[d]) {
          if (!periodic[d]) { visit(-2L); continue; }
          o[d] = (o[d] + cells[d]) % cells[d];
        }
        const auto it = at.find(linear(o));
        visit(it == at.end() ? -1L : static_cast<long>(it->second));
      }
  };
  // Connected components of one phase (union-find).
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&](std::size_t i) {  // iterative with path halving: a lattice row can make a chain as long as the lattice
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    neighbours(i, [&](long j) {
      if (j >= 0 && phase[static_cast<std::size_t>(j)] == phase[i]) root[find(i)] = find(static_cast<std::size_t>(j));
    });
  std::unordered_map<std::size_t, int> body_of_root;
  std::vector<std::vector<std::size_t>> members;
  std::vector<int> body(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, added] = body_of_root.emplace(find(i), static_cast<int>(members.size()));
    if (added) members.emplace_back();
    body[i] = it->second;
    members[static_cast<std::size_t>(it->second)].push_back(i);
  }
  const std::size_t nb = members.size();
  // Enclosure: parent[b] = the one body around b, or -1 for a continuous fluid. A closed body's
  // other-phase neighbours are its surroundings and the bodies inside it; those are found first
  // (innermost outward: a body none of whose neighbours but one is outside it).
  std::vector<char> closed(nb, 0);
  std::vector<std::set<int>> around(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    bool open = false;
    std::array<std::vector<char>, D> covered;
    for (int d = 0; d < D; ++d) covered[d].assign(static_cast<std::size_t>(cells[d]), 0);
    for (std::size_t i : members[b]) {
      for (int d = 0; d < D; ++d) covered[d][static_cast<std::size_t>(site[i][d])] = 1;
      neighbours(i, [&](long j) {
        if (j < 0) open = true;
        else if (body[static_cast<std::size_t>(j)] != static_cast<int>(b)) around[b].insert(body[static_cast<std::size_t>(j)]);
      });
    }
    for (int d = 0; d < D; ++d)
      if (periodic[d] && std::all_of(covered[d].begin(), covered[d].end(), [](char c) { return c != 0; })) open = true;
    closed[b] = !open;
  }
  std::vector<int> parent(nb, -1);
  std::vector<std::vector<std::size_t>> children(nb);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t b = 0; b < nb; ++b) {
      if (!closed[b] || parent[b] >= 0) continue;
      std::set<int> outside = around[b];
      for (std::size_t c : children[b]) outside.erase(static_cast<int>(c));
      // Not the one body inside b that made b its parent (two bodies each around the other).
      if (outside.size() == 1 && parent[static_cast<std::size_t>(*outside.begin())] != static_cast<int>(b)) {
        parent[b] = *outside.begin();
        children[static_cast<std::size_t>(parent[b])].push_back(b);
        changed = true;
      }
    }
  }
  std::vector<int> depth(nb, 0), outer(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    int o = static_cast<int>(b), k = 0;
    while (parent[static_cast<std::size_t>(o)] >= 0) {
      o = parent[static_cast<std::size_t>(o)];
      SPHASE_REQUIRE(++k <= static_cast<int>(nb), "internal: enclosed bodies that enclose each other");
    }
    depth[b] = k;
    outer[b] = o;
  }
  // The continuous fluid's pressure at every site, enclosed sites counted as the outer fluid.
  std::vector<std::int32_t> carrier(n);
  for (std::size_t i = 0; i < n; ++i) carrier[i] = phase[members[static_cast<std::size_t>(outer[static_cast<std::size_t>(body[i])])].front()];
  int axis = -1;
  for (int d = 0; d < D; ++d)
    if (g[d] != 0) {
      SPHASE_REQUIRE(axis < 0, "body_force.initial_pressure = \"equilibrium\" needs gravity along one coordinate axis, or none");
      axis = d;
    }
  std::vector<Real> p(n, p_top);
  if (axis >= 0) {
    const std::vector<Real> rho_c = hydrostatic_densities<D>(x, carrier, eos, g, dx, p_top);
    for (std::size_t i = 0; i < n; ++i) p[i] = eos[static_cast<std::size_t>(carrier[i])].pressure(rho_c[i]);
  }
  const Real g_abs = axis >= 0 ? std::abs(g[axis]) : 0;
  const Real up = axis >= 0 && g[axis] > 0 ? -1 : 1;
  // Enclosed bodies from the outside in: each one's pressure field replaces, on its own sites and
  // on those of the bodies inside it, the pressure of the fluid around it.
  std::vector<std::size_t> order(nb);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  std::vector<EnclosedBody> found;
  for (std::size_t b : order) {
    if (parent[b] < 0) continue;
    const auto& m = members[b];
    const std::int32_t ph = phase[m.front()];
    const std::int32_t ps = phase[members[static_cast<std::size_t>(parent[b])].front()];
    Real p_mean = 0, z_mean = 0;
    for (std::size_t i : m) {
      p_mean += p[i];
      z_mean += axis >= 0 ? x[i][axis] : 0;
    }
    p_mean /= static_cast<Real>(m.size());
    z_mean /= static_cast<Real>(m.size());
    const Real volume = static_cast<Real>(m.size()) * std::pow(dx, D);
    const Real radius = D == 2 ? std::sqrt(volume / std::numbers::pi) : std::cbrt(3 * volume / (4 * std::numbers::pi));
    const Real jump = sigma(ps, ph) * (D - 1) / radius;
    const Real p_centre = p_mean + jump;
    found.push_back({ph, ps, m.size(), radius, jump, p_centre});
    // Every site inside b (b's own and those of bodies nested in it) takes b's field.
    std::vector<std::size_t> stack{b};
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      for (std::size_t i : members[c])
        p[i] = p_centre + eos[static_cast<std::size_t>(ph)].rho0 * g_abs * up * (z_mean - (axis >= 0 ? x[i][axis] : 0));
      for (std::size_t k : children[c]) stack.push_back(k);
    }
  }
  std::vector<Real> rho(n);
  for (std::size_t i = 0; i < n; ++i) rho[i] = eos[static_cast<std::size_t>(phase[i])].density(p[i]);
  if (bodies) *bodies = std::move(found);
  return rho;
}

}  // namespace sphase::cases
