#pragma once
// A viscosity that follows the temperature, μ(T), given as a table of points: piecewise linear
// between them, constant beyond the first and last (a fluid's property table, as engineers
// use them). Evaluated per particle whenever its temperature changes (the enthalpy kick), so
// that the viscous term and the viscous time step see each particle's own μ.
//   μ(T) = μ_k + (μ_{k+1} − μ_k) (T − T_k)/(T_{k+1} − T_k),  T_k ≤ T < T_{k+1}
// Units: T [K], μ [Pa s].
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sphase/core/types.hpp"

namespace sphase {

struct ViscosityLawPiecewiseLinear {
  /// Views of one phase's points (strictly increasing temperatures; checked when read).
  const Real* t = nullptr;
  const Real* mu = nullptr;
  std::size_t n = 0;

  SPHASE_INLINE Real at(Real temperature) const {
    if (temperature <= t[0]) return mu[0];
    if (temperature >= t[n - 1]) return mu[n - 1];
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(t, t + n, temperature) - t) - 1;
    return mu[k] + (mu[k + 1] - mu[k]) * (temperature - t[k]) / (t[k + 1] - t[k]);
  }
};

}  // namespace sphase
