#pragma once
// Shared by the solver tests: the 2-D Wendland C2 written out by hand, and a two-phase
// (water/air) configuration on the unit square.
#include <cmath>

#include "sphase/core/simulation_config.hpp"
#include "sphase/core/types.hpp"

namespace sphase::test_support {

// Wendland C2 in 2-D written out by hand (paper eq. 2 with the 2-D factor 7/(4π h²)).
inline double w2(double r, double h) {
  const double q = r / h;
  return q >= 2 ? 0 : 7.0 / (4.0 * pi * h * h) * std::pow(1 - q / 2, 4) * (2 * q + 1);
}
inline double dw2(double r, double h) {
  const double q = r / h;
  return q >= 2 ? 0 : 7.0 / (4.0 * pi * h * h) * (-5.0 * q * std::pow(1 - q / 2, 3)) / h;
}

inline SimulationConfig two_phase_open_box(double dx) {
  SimulationConfig c;
  c.dim = 2;
  c.domain_min = {0, 0};
  c.domain_max = {1, 1};
  for (auto& b : c.boundary) b = {BoundaryKind::Open, BoundaryKind::Open};
  c.dx = dx;
  c.h_over_dx = 1.5;
  c.phases = {{"water", 1000, 1e-3, 7}, {"air", 1.2, 1.8e-5, 1.4}};
  c.reference_phase = 0;
  c.sound_speed = 20;
  c.background_pressure = 500;
  c.gravity = {0, 0};
  return c;
}

}  // namespace sphase::test_support
