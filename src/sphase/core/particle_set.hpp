#pragma once
// Structure-of-arrays particle storage. Every field is declared once in a list below (name,
// type, units, meaning); storage, reordering and output all come from that list.
#include <cstdint>
#include <string_view>
#include <vector>

#include "sphase/core/types.hpp"

namespace sphase {

// X(name, type, units, meaning). `VecD` is Vec<D>.
#define SPHASE_FLUID_FIELDS(X)                                                        \
  X(x, VecD, "m", "position")                                                         \
  X(v, VecD, "m/s", "velocity")                                                       \
  X(a, VecD, "m/s^2", "acceleration (all forces)")                                    \
  X(mass, Real, "kg", "particle mass (per unit depth in 2-D)")                        \
  X(rho, Real, "kg/m^3", "density")                                                   \
  X(drho, Real, "kg/(m^3 s)", "density rate (continuity form)")                       \
  X(vol, Real, "m^3", "particle volume V = m/rho = 1/sum_b W_ab")                     \
  X(p, Real, "Pa", "pressure")                                                        \
  X(phase, std::int32_t, "-", "phase index into the case's phase list")               \
  X(id, std::int64_t, "-", "particle identifier, stable across reordering")

#define SPHASE_WALL_FIELDS(X)                                                         \
  X(x, VecD, "m", "position")                                                         \
  X(v_wall, VecD, "m/s", "prescribed wall velocity")                                  \
  X(v_ghost, VecD, "m/s", "velocity used in the viscous term (no-slip: 2 v_wall - extrapolated fluid velocity)") \
  X(vol, Real, "m^3", "lattice volume")                                               \
  X(p, Real, "Pa", "pressure extrapolated from the fluid (Adami et al. 2012)")       \
  X(no_slip, std::int32_t, "-", "1: no-slip wall, 0: free-slip wall")                 \
  X(id, std::int64_t, "-", "particle identifier")

/// Field metadata passed to visitors.
struct FieldInfo {
  std::string_view name;
  std::string_view units;
  std::string_view meaning;
};

#define SPHASE_DECLARE_FIELD(name, type, units, meaning) std::vector<type> name;
#define SPHASE_VISIT_FIELD(name, type, units, meaning) f(FieldInfo{#name, units, meaning}, name);
#define SPHASE_VISIT_FIELD_CONST(name, type, units, meaning) f(FieldInfo{#name, units, meaning}, name);

/// Fluid particles of all phases.
template <int D>
struct FluidParticles {
  using VecD = Vec<D>;
  SPHASE_FLUID_FIELDS(SPHASE_DECLARE_FIELD)
  template <class F> void for_each_field(F&& f) { SPHASE_FLUID_FIELDS(SPHASE_VISIT_FIELD) }
  template <class F> void for_each_field(F&& f) const { SPHASE_FLUID_FIELDS(SPHASE_VISIT_FIELD_CONST) }
};

/// Fixed wall particles.
template <int D>
struct WallParticles {
  using VecD = Vec<D>;
  SPHASE_WALL_FIELDS(SPHASE_DECLARE_FIELD)
  template <class F> void for_each_field(F&& f) { SPHASE_WALL_FIELDS(SPHASE_VISIT_FIELD) }
  template <class F> void for_each_field(F&& f) const { SPHASE_WALL_FIELDS(SPHASE_VISIT_FIELD_CONST) }
};

#undef SPHASE_DECLARE_FIELD
#undef SPHASE_VISIT_FIELD
#undef SPHASE_VISIT_FIELD_CONST

/// A particle set: one of the field structs above with size management and in-place reordering.
template <class Fields>
struct ParticleSet : Fields {
  std::size_t size() const { return this->x.size(); }
  void resize(std::size_t n) {
    this->for_each_field([n](const FieldInfo&, auto& field) { field.resize(n); });
  }
  /// Reorders every field so that new index k holds old index order[k].
  void reorder(const std::vector<std::uint32_t>& order) {
    this->for_each_field([&order](const FieldInfo&, auto& field) {
      auto old = field;
      for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
    });
  }
};

template <int D> using FluidSet = ParticleSet<FluidParticles<D>>;
template <int D> using WallSet = ParticleSet<WallParticles<D>>;

}  // namespace sphase
