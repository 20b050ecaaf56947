#pragma once
// Geometry builders: fill the domain's lattice with phases by regions (boxes, balls, regions
// below/above a surface y = f(x) or z = f(x, y), unions; later regions override earlier ones)
// and lay wall particles, as many layers as the kernel support needs, outside every wall side.
#include <cstdint>
#include <vector>

#include "sphase/core/types.hpp"
#include "sphase/core/simulation_config.hpp"

namespace sphase::cases {

template <int D>
struct FluidLattice {
  std::vector<Vec<D>> x;
  std::vector<std::int32_t> phase;
  std::vector<Real> temperature;  // initial temperature (heat transfer only; else empty) [K]
  std::vector<Vec<D>> velocity;   // initial velocity (empty: all at rest) [m/s]
};

template <int D>
struct WallLattice {
  std::vector<Vec<D>> x;
  std::vector<std::int32_t> no_slip;
  // Wall side whose thermal condition the particle carries, 2 axis + (0 min, 1 max): of the
  // sides it lies outside of, a fixed-temperature side before a fixed-flux side before an
  // adiabatic one (corners of a heated cavity belong to the isothermal wall).
  std::vector<std::int32_t> thermal_side;
};

/// Number of lattice points along each axis; the domain must be a whole number of spacings.
template <int D>
std::array<long, D> lattice_counts(const SimulationConfig& cfg);

/// Lattice points lo + (i + ½) dx inside the domain that lie in some region, with their phase
/// (the last region containing the point) and, with heat transfer, their initial temperature
/// (the last region containing the point that gives one, else heat.initial_temperature).
/// Ctrl-C or SIGTERM during the fill throws InterruptedError.
template <int D>
FluidLattice<D> fill_fluid(const SimulationConfig& cfg);

/// Number of lattice points fill_fluid keeps, counted without allocating (for a memory estimate).
template <int D>
std::size_t count_fluid(const SimulationConfig& cfg);

/// Number of wall layers: enough to cover the kernel support of any fluid particle inside the
/// domain, ceil(2h/dx − ½) (the first layer lies ½ dx outside the wall surface).
int wall_layer_count(const SimulationConfig& cfg);

/// Wall particles on the same lattice, outside each no-slip or free-slip side (corners included).
template <int D>
WallLattice<D> fill_walls(const SimulationConfig& cfg);

}  // namespace sphase::cases
