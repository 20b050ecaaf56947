#pragma once
// Global conservation and stability measures of the fluid: kinetic energy, mass, momentum,
// maximum speed, maximum relative density deviation per phase, and the fluid's enthalpy.
#include <string>
#include <vector>

#include "sphase/core/particle_set.hpp"
#include "sphase/physics/eos/tait.hpp"

namespace sphase {

template <int D>
struct GlobalSummary {
  Real kinetic_energy = 0;   // Σ ½ m |u|² [J] (per unit depth in 2-D)
  Real mass = 0;             // Σ m [kg]
  Vec<D> momentum{};         // Σ m u [kg m/s]
  Real max_speed = 0;        // max |u| [m/s]
  std::vector<Real> max_density_deviation;  // per phase, max |ρ/ρ0 − 1| [-]
  Real heat = 0;             // Σ m H, the enthalpy of the fluid (heat transfer only) [J]
};

template <int D>
GlobalSummary<D> summarise(const FluidSet<D>& f, const std::vector<TaitEos>& eos) {
  GlobalSummary<D> s;
  s.max_density_deviation.assign(eos.size(), 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Real m = f.mass[i], u2 = norm2(f.v[i]);
    s.kinetic_energy += 0.5 * m * u2;
    s.mass += m;
    s.momentum += m * f.v[i];
    s.max_speed = std::max(s.max_speed, std::sqrt(u2));
    const int ph = f.phase[i];
    s.max_density_deviation[ph] = std::max(s.max_density_deviation[ph], std::abs(f.rho[i] / eos[ph].rho0 - 1));
  }
  if (f.template is_enabled<fluid_field::H>())
    for (std::size_t i = 0; i < f.size(); ++i) s.heat += f.mass[i] * f.H[i];
  return s;
}

}  // namespace sphase
