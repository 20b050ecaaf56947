#pragma once
// Maps output field names onto particle columns for the VTK writer. The names come from the
// field lists (core/particle_set.hpp): every field with an output name can be written.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/core/particle_set.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase::io {

namespace detail {
template <class T>
constexpr VtkType vtk_type_of() {
  if constexpr (std::is_same_v<T, std::int32_t>) return VtkType::Int32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return VtkType::Int64;
  else return VtkType::Float64;
}
template <class Set>
void add_vtk_array(const Set& set, const std::string& output_name, std::vector<VtkArray>& out) {
  bool found = false;
  set.for_each_field([&](const FieldInfo& f, const auto& col) {
    if (f.output.empty() || f.output != output_name) return;
    using T = typename std::decay_t<decltype(col)>::value_type;
    out.push_back({output_name, components_of<T>(), vtk_type_of<T>(), col.data()});
    found = true;
  });
  SPHASE_REQUIRE(found, "output field '" << output_name << "' is not held by this run");
}
}  // namespace detail

/// Output field names a case may list (fluid fields with an output name, in declaration order).
inline const std::vector<std::string>& fluid_output_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    FluidParticles<2>{}.for_each_declared_field([&](const FieldInfo& f, const auto&) {
      if (!f.output.empty()) v.emplace_back(f.output);
    });
    return v;
  }();
  return names;
}

template <int D>
std::vector<VtkArray> fluid_vtk_arrays(const FluidSet<D>& f, const std::vector<std::string>& fields) {
  std::vector<VtkArray> out;
  for (const auto& name : fields) detail::add_vtk_array(f, name, out);
  return out;
}

/// Every enabled wall field with an output name, in declaration order.
template <int D>
std::vector<VtkArray> wall_vtk_arrays(const WallSet<D>& w) {
  std::vector<VtkArray> out;
  w.for_each_field([&](const FieldInfo& f, const auto&) {
    if (!f.output.empty()) detail::add_vtk_array(w, std::string(f.output), out);
  });
  return out;
}

}  // namespace sphase::io
