#pragma once
// Fields sampled at arbitrary points by SPH (Shepard) interpolation:
//   A(x) = Σ_b A_b W(x − x_b) V_b / Σ_b W(x − x_b) V_b
// over the fluid particles within the support of x (no value: NaN).
#include <cmath>
#include <limits>
#include <vector>

#include "sphase/core/particle_set.hpp"
#include "sphase/neighbors/cell_list.hpp"

namespace sphase {

template <int D>
struct Sample {
  Vec<D> x{};
  Vec<D> v{};
  Real T = std::numeric_limits<Real>::quiet_NaN();  // NaN without heat transfer
};

/// Velocity (and temperature, if the run holds it) at n points evenly spaced from p0 to p1.
template <int D, class Kernel>
std::vector<Sample<D>> sample_line(const FluidSet<D>& f, const CellList<D>& cells, const Kernel& kernel, const Vec<D>& p0,
                                   const Vec<D>& p1, int n) {
  std::vector<Sample<D>> out(static_cast<std::size_t>(n));
  const bool has_t = f.template is_enabled<fluid_field::T>();
  #pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) {
    Sample<D>& s = out[static_cast<std::size_t>(k)];
    s.x = p0 + (n > 1 ? Real(k) / (n - 1) : Real(0)) * (p1 - p0);
    Real den = 0, t = 0;
    Vec<D> v{};
    cells.for_each_neighbor(s.x, f.x, kernel.support(), [&](std::uint32_t b, const Vec<D>&, Real r2) {
      const Real wv = kernel.value(std::sqrt(r2)) * f.vol[b];
      den += wv;
      v += wv * f.v[b];
      if (has_t) t += wv * f.T[b];
    });
    if (den > 0) {
      s.v = v / den;
      if (has_t) s.T = t / den;
    } else {
      for (int d = 0; d < D; ++d) s.v[d] = std::numeric_limits<Real>::quiet_NaN();
    }
  }
  return out;
}

}  // namespace sphase
