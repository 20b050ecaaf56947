#pragma once
// Uniform body acceleration g [m/s²], optionally ramped smoothly from zero over t_ramp [s]
// (g(t) = g · ½(1 − cos(π t / t_ramp)) for t < t_ramp) to let a case settle without a shock.
#include <cmath>

#include "sphase/core/types.hpp"

namespace sphase {

template <int D>
struct Gravity {
  Vec<D> g{};
  Real ramp_time = 0;

  Vec<D> at(Real t) const {
    if (ramp_time <= 0 || t >= ramp_time) return g;
    return g * (0.5 * (1 - std::cos(pi * t / ramp_time)));
  }
};

}  // namespace sphase
