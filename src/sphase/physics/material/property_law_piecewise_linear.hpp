#pragma once
// A material property that follows the temperature, φ(T) (the viscosity μ(T), the
// conductivity k(T)), given as a table of points: piecewise linear between them, constant
// beyond the first and last (a material's property table, as engineers use them). Evaluated
// per particle whenever its temperature changes (the enthalpy kick), so that the viscous and
// conduction terms and the time-step limits see each particle's own value.
//   φ(T) = φ_k + (φ_{k+1} − φ_k) (T − T_k)/(T_{k+1} − T_k),  T_k ≤ T < T_{k+1}
// Units: T [K], φ in the property's units (μ [Pa s], k [W/(m K)]).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sphase/core/types.hpp"

namespace sphase {

struct PropertyLawPiecewiseLinear {
  /// Views of one phase's points (strictly increasing temperatures; checked when read).
  const Real* t = nullptr;
  const Real* v = nullptr;
  std::size_t n = 0;

  SPHASE_INLINE Real at(Real temperature) const {
    if (temperature <= t[0]) return v[0];
    if (temperature >= t[n - 1]) return v[n - 1];
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(t, t + n, temperature) - t) - 1;
    return v[k] + (v[k + 1] - v[k]) * (temperature - t[k]) / (t[k + 1] - t[k]);
  }
};

}  // namespace sphase
