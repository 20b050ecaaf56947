#pragma once
// Structure-of-arrays particle storage. Every field is declared once in a list below (name,
// type, units, meaning). The list generates, per field: a member column, a tag type
// (`fluid_field::rho`, `wall_field::p`) that terms use to declare what they read, and the
// metadata that output and checkpoints use. A set holds only the columns a run enables (the
// union of what its scheme's terms declare, plus what the case asks to write): the others stay
// empty and are never sized, sorted, checkpointed or written.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/core/types.hpp"

namespace sphase {

// X(name, type, units, meaning). `VecD` is Vec<D>.
// X(name, type, units, output name (empty: not offered for output), meaning). `VecD` is Vec<D>.
// x comes first and id last in each list.
#define SPHASE_FLUID_FIELDS(X)                                                                   \
  X(x, VecD, "m", "", "position")                                                                \
  X(v, VecD, "m/s", "velocity", "velocity")                                                      \
  X(a, VecD, "m/s^2", "acceleration", "acceleration (all forces)")                               \
  X(mass, Real, "kg", "mass", "particle mass (per unit depth in 2-D)")                           \
  X(rho, Real, "kg/m^3", "density", "density")                                                   \
  X(drho, Real, "kg/(m^3 s)", "density_rate", "density rate (continuity form)")                  \
  X(vol, Real, "m^3", "volume", "particle volume V = m/rho = 1/sum_b W_ab")                      \
  X(p, Real, "Pa", "pressure", "pressure")                                                       \
  X(phase, std::int32_t, "-", "phase", "phase index into the case's phase list")                 \
  /* heat transfer */                                                                            \
  X(T, Real, "K", "temperature", "temperature")                                                  \
  X(H, Real, "J/kg", "enthalpy", "specific enthalpy (c T without phase change)")                 \
  X(dHdt, Real, "W/kg", "heating_rate", "rate of the specific enthalpy (conduction)")            \
  X(grad_T, VecD, "K/m", "", "temperature gradient exact for a linear field (corrected conduction)") \
  /* particle shifting (physics/shifting/particle_shifting_lind2012.hpp), per unit D = A h U dt: */ \
  X(shift, VecD, "1/m", "", "concentration gradient grad C; the drift moves the particle by -D grad C") \
  X(shift_dv, VecD, "1/(m s)", "", "velocity change of the shift per unit D: (grad C . grad) u") \
  /* viscous stress at a viscosity jump (physics/viscosity/viscosity_jump_stress.hpp): */    \
  X(viscous_jump, VecD, "N/m^3", "", "force density (grad u)^T . grad mu - (2/D) (div u) grad mu of the viscosity jump") \
  /* a viscosity that follows the temperature (physics/material/property_law_piecewise_linear.hpp): */ \
  X(mu, Real, "Pa s", "viscosity", "dynamic viscosity of the particle: its phase's viscosity_law at its temperature") \
  X(conductivity, Real, "W/(m K)", "conductivity", "thermal conductivity of the particle: its phase's conductivity_law at its temperature, or by its state") \
  X(liquid_fraction, Real, "-", "liquid_fraction", "liquid fraction f_l of a material that melts (paper eq. 50), from its enthalpy") \
  X(frozen, std::int32_t, "-", "frozen", "1: a frozen particle held in place as a wall (solid_treatment = \"frozen\"), 0: fluid") \
  /* boiling (engine/schemes/boiling.hpp, paper eqs. 51-53): */                                  \
  X(evaporated_mass, Real, "kg", "evaporated_mass", "interphase mass accumulated by a liquid particle at the interface, int mdot dt, less the vapour it has created") \
  X(interface_conductance, Real, "W/K", "interface_conductance", "k S / phi of a liquid particle at the interface (eq. 52), 0 elsewhere") \
  X(vapour_normal, VecD, "-", "vapour_normal", "unit interface normal into the vapour of a liquid particle at the interface") \
  /* Interface fields (surface tension, paper eqs. 25-27): */                                    \
  X(colour, Real, "-", "colour", "smoothed colour c~ of the surface-tension phase pair (eq. 25)") \
  X(normal, VecD, "1/m", "interface_normal", "interface normal n = grad c~ (eq. 26); 0 where unreliable (Morris 2000)") \
  X(unit_normal, VecD, "-", "unit_normal", "n / |n| where n is reliable, else 0")                   \
  X(curvature, Real, "1/m", "curvature", "interface curvature kappa = -div(unit normal) (eq. 27)")  \
  X(surface_force, VecD, "N", "", "CSF force sigma kappa n V of the particle, summed over its phase pairs (eq. 28)") \
  /* Projection schemes (engine/schemes/isph_projection.hpp): */                               \
  X(gauge, Real, "Pa", "gauge_potential", "gauge potential phi of the gauge projection: the pressure increment of the step") \
  X(correction, Real, "Pa", "", "potential of the density-correction projection (within a step)") \
  X(id, std::int64_t, "-", "id", "particle identifier, unique over the run and its restarts")

#define SPHASE_WALL_FIELDS(X)                                                                    \
  X(x, VecD, "m", "", "position")                                                                \
  X(v_wall, VecD, "m/s", "", "prescribed wall velocity")                                         \
  X(vol, Real, "m^3", "", "lattice volume")                                                      \
  X(p, Real, "Pa", "pressure", "pressure extrapolated from the fluid (Adami et al. 2012)")      \
  X(v_ghost, VecD, "m/s", "ghost_velocity", "velocity used in the viscous term (no-slip: 2 v_wall - extrapolated fluid velocity)") \
  X(no_slip, std::int32_t, "-", "no_slip", "1: no-slip wall, 0: free-slip wall")                 \
  /* heat transfer */                                                                            \
  X(T, Real, "K", "temperature", "wall temperature: fixed-temperature sides the continuation through the wall, adiabatic and fixed-flux sides the fluid temperature at the mirror image plus the side's balancing offset") \
  X(q, Real, "W/m^2", "heat_flux", "heat flux into the fluid (fixed-flux sides)")               \
  X(conductivity, Real, "W/(m K)", "", "conductivity of the fluid at the mirror image (the exchange takes its harmonic mean with the fluid particle's)") \
  X(n_in, VecD, "-", "", "unit normal of the wall side into the fluid")                          \
  X(thermal_side, std::int32_t, "-", "", "side whose thermal condition the particle carries: 2 axis + (0 min, 1 max); -1 none") \
  /* projection schemes */                                                                     \
  X(gauge, Real, "Pa", "", "gauge potential of the gauge projection") \
  X(correction, Real, "Pa", "", "potential of the density-correction projection (within a step)") \
  X(id, std::int64_t, "-", "", "particle identifier")

/// Field metadata passed to visitors.
struct FieldInfo {
  std::string_view name;
  std::string_view units;
  std::string_view output;  // name in VTK output ("": not written)
  std::string_view meaning;
};

/// Values per particle of a column of T: 1 for scalars, D for Vec<D>.
template <class T>
constexpr int components_of() {
  if constexpr (std::is_arithmetic_v<T>) return 1;
  else return static_cast<int>(sizeof(T) / sizeof(Real));
}

/// A set of fields of one particle kind, one bit per field in declaration order.
using FieldMask = std::uint64_t;

/// Compile-time list of field tags (a term's reads, a pass's writes).
template <class... Tags>
struct FieldList {
  static constexpr FieldMask mask = (FieldMask{0} | ... | (FieldMask{1} << Tags::index));
  template <class Tag>
  static constexpr bool contains = ((Tag::index == Tags::index && std::is_same_v<typename Tag::set, typename Tags::set>) || ...);
};

#define SPHASE_FIELD_INDEX(name, type, units, output, meaning) name,
#define SPHASE_FIELD_TAG(name, type_, units_, output_, meaning_)                              \
  struct name {                                                                      \
    using set = Set;                                                                 \
    static constexpr std::size_t index = static_cast<std::size_t>(Index::name);      \
    static constexpr FieldInfo info{#name, units_, output_, meaning_};                        \
    template <int D> struct value { using VecD = Vec<D>; using type = type_; };      \
    template <int D> using type = typename value<D>::type;                           \
    template <class S> static auto& column(S& s) { return s.name; }                  \
  };

namespace fluid_field {
struct Set {};
enum class Index : std::size_t { SPHASE_FLUID_FIELDS(SPHASE_FIELD_INDEX) count };
SPHASE_FLUID_FIELDS(SPHASE_FIELD_TAG)
}  // namespace fluid_field

namespace wall_field {
struct Set {};
enum class Index : std::size_t { SPHASE_WALL_FIELDS(SPHASE_FIELD_INDEX) count };
SPHASE_WALL_FIELDS(SPHASE_FIELD_TAG)
}  // namespace wall_field

#undef SPHASE_FIELD_INDEX
#undef SPHASE_FIELD_TAG

#define SPHASE_DECLARE_FIELD(name, type, units, output, meaning) std::vector<type> name;
#define SPHASE_VISIT_FIELD(name, type, units, output, meaning) f(FieldInfo{#name, units, output, meaning}, name);

/// Fluid particles of all phases.
template <int D>
struct FluidParticles {
  using VecD = Vec<D>;
  using Tags = fluid_field::Set;
  static constexpr std::size_t field_count = static_cast<std::size_t>(fluid_field::Index::count);
  SPHASE_FLUID_FIELDS(SPHASE_DECLARE_FIELD)
  template <class F> void for_each_declared_field(F&& f) { SPHASE_FLUID_FIELDS(SPHASE_VISIT_FIELD) }
  template <class F> void for_each_declared_field(F&& f) const { SPHASE_FLUID_FIELDS(SPHASE_VISIT_FIELD) }
};

/// Fixed wall particles.
template <int D>
struct WallParticles {
  using VecD = Vec<D>;
  using Tags = wall_field::Set;
  static constexpr std::size_t field_count = static_cast<std::size_t>(wall_field::Index::count);
  SPHASE_WALL_FIELDS(SPHASE_DECLARE_FIELD)
  template <class F> void for_each_declared_field(F&& f) { SPHASE_WALL_FIELDS(SPHASE_VISIT_FIELD) }
  template <class F> void for_each_declared_field(F&& f) const { SPHASE_WALL_FIELDS(SPHASE_VISIT_FIELD) }
};

#undef SPHASE_DECLARE_FIELD
#undef SPHASE_VISIT_FIELD

/// A particle set: one of the field structs above with its enabled columns, size management,
/// in-place reordering, insertion and removal. Particles [0, owned()) are this set's own;
/// [owned(), size()) are halo copies of particles owned elsewhere (periodic images or, later,
/// another rank's), refreshed by whoever fills them and never integrated, sorted or written.
template <class Fields>
struct ParticleSet : Fields {
  static constexpr FieldMask all_fields = (FieldMask{1} << Fields::field_count) - 1;

  std::size_t size() const { return n_; }
  std::size_t owned() const { return n_ - halo_; }
  std::size_t halo() const { return halo_; }
  FieldMask enabled() const { return enabled_; }
  template <class Tag> bool is_enabled() const { return (enabled_ >> Tag::index) & 1; }

  /// Enables the columns in `mask` (x and id always) and disables the rest; newly enabled
  /// columns are sized and zero-filled, disabled ones freed.
  void enable(FieldMask mask) {
    mask |= (FieldMask{1} << 0);                          // x
    mask |= (FieldMask{1} << (Fields::field_count - 1));  // id
    enabled_ = mask;
    for_each_declared([&](std::size_t k, const FieldInfo&, auto& col) {
      if ((mask >> k) & 1) col.resize(n_);
      else { col.clear(); col.shrink_to_fit(); }
    });
  }

  /// Visits every enabled column: f(FieldInfo, std::vector<T>&).
  template <class F> void for_each_field(F&& f) {
    for_each_declared([&](std::size_t k, const FieldInfo& info, auto& col) { if ((enabled_ >> k) & 1) f(info, col); });
  }
  template <class F> void for_each_field(F&& f) const {
    for_each_declared([&](std::size_t k, const FieldInfo& info, const auto& col) { if ((enabled_ >> k) & 1) f(info, col); });
  }

  void resize(std::size_t n) {
    n_ = n;
    halo_ = 0;
    for_each_field([n](const FieldInfo&, auto& field) { field.resize(n); });
  }
  /// Reorders every enabled field so that new index k holds old index order[k] (owned particles).
  void reorder(const std::vector<std::uint32_t>& order) {
    SPHASE_REQUIRE(halo_ == 0 && order.size() == n_, "internal: reorder of " << order.size() << " for " << n_ << " particles");
    for_each_field([&order](const FieldInfo&, auto& field) {
      auto old = field;
      for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
    });
  }

  /// Appends owned particles (before any halo): k copies of particle `from`, to be edited by
  /// the caller, each with a new id. Returns the index of the first.
  std::size_t insert_copies(std::size_t from, std::size_t k) {
    SPHASE_REQUIRE(halo_ == 0, "internal: insert with halo particles present");
    SPHASE_REQUIRE(from < n_, "internal: insert from particle " << from << " of " << n_);
    const std::size_t first = n_;
    for_each_field([&](const FieldInfo&, auto& field) {
      const auto src = field[from];
      field.insert(field.end(), k, src);
    });
    n_ += k;
    for (std::size_t i = first; i < n_; ++i) this->id[i] = next_id_++;
    return first;
  }

  /// Appends one copy of particle from[k] per entry, each with a new id, in one pass per field;
  /// returns the index of the first copy.
  std::size_t append_copies(const std::vector<std::size_t>& from) {
    SPHASE_REQUIRE(halo_ == 0, "internal: insert with halo particles present");
    for (std::size_t f : from) SPHASE_REQUIRE(f < n_, "internal: insert from particle " << f << " of " << n_);
    const std::size_t first = n_;
    for_each_field([&](const FieldInfo&, auto& field) {
      field.reserve(n_ + from.size());
      for (std::size_t f : from) field.push_back(field[f]);
    });
    n_ += from.size();
    for (std::size_t i = first; i < n_; ++i) this->id[i] = next_id_++;
    return first;
  }

  /// Removes the owned particles whose `remove[i]` is non-zero, keeping the others in order.
  void remove_marked(const std::vector<std::uint8_t>& remove) {
    SPHASE_REQUIRE(halo_ == 0 && remove.size() == n_, "internal: remove mask of " << remove.size() << " for " << n_);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n_; ++i) kept += !remove[i];
    for_each_field([&](const FieldInfo&, auto& field) {
      std::size_t c = 0;
      for (std::size_t i = 0; i < n_; ++i)
        if (!remove[i]) field[c++] = field[i];
      field.resize(kept);
    });
    n_ = kept;
  }

  /// The id the next inserted particle gets; part of a checkpoint, so that ids stay unique
  /// across restarts.
  std::int64_t next_id() const { return next_id_; }
  void set_next_id(std::int64_t next) { next_id_ = next; }

 private:
  template <class F> void for_each_declared(F&& f) {
    std::size_t k = 0;
    this->for_each_declared_field([&](const FieldInfo& info, auto& col) { f(k++, info, col); });
  }
  template <class F> void for_each_declared(F&& f) const {
    std::size_t k = 0;
    this->for_each_declared_field([&](const FieldInfo& info, const auto& col) { f(k++, info, col); });
  }

  std::size_t n_ = 0, halo_ = 0;
  FieldMask enabled_ = all_fields;
  std::int64_t next_id_ = 0;
};

/// The fields written under the given output names; false if a name is not an output name.
template <class Fields>
bool output_mask(const std::vector<std::string>& names, FieldMask& mask) {
  Fields probe;
  for (const auto& name : names) {
    bool found = false;
    std::size_t k = 0;
    probe.for_each_declared_field([&](const FieldInfo& f, const auto&) {
      if (!f.output.empty() && f.output == name) { mask |= FieldMask{1} << k; found = true; }
      ++k;
    });
    if (!found) return false;
  }
  return true;
}

template <int D> using FluidSet = ParticleSet<FluidParticles<D>>;
template <int D> using WallSet = ParticleSet<WallParticles<D>>;

}  // namespace sphase
