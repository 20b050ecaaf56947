#pragma once
// Maps the case's output field names onto particle arrays for the VTK writer.
#include <string>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/core/particle_set.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase::io {

/// Output field names a case may list, with the particle field each one writes.
inline const std::vector<std::string>& fluid_output_field_names() {
  static const std::vector<std::string> names{"velocity", "acceleration", "pressure", "density",
                                              "volume", "mass", "phase", "id", "density_rate"};
  return names;
}

template <int D>
std::vector<VtkArray> fluid_vtk_arrays(const FluidSet<D>& f, const std::vector<std::string>& fields) {
  std::vector<VtkArray> out;
  for (const auto& name : fields) {
    if (name == "velocity") out.push_back({name, D, VtkType::Float64, f.v.data()});
    else if (name == "acceleration") out.push_back({name, D, VtkType::Float64, f.a.data()});
    else if (name == "pressure") out.push_back({name, 1, VtkType::Float64, f.p.data()});
    else if (name == "density") out.push_back({name, 1, VtkType::Float64, f.rho.data()});
    else if (name == "volume") out.push_back({name, 1, VtkType::Float64, f.vol.data()});
    else if (name == "mass") out.push_back({name, 1, VtkType::Float64, f.mass.data()});
    else if (name == "phase") out.push_back({name, 1, VtkType::Int32, f.phase.data()});
    else if (name == "id") out.push_back({name, 1, VtkType::Int64, f.id.data()});
    else if (name == "density_rate") out.push_back({name, 1, VtkType::Float64, f.drho.data()});
    else SPHASE_REQUIRE(false, "unknown output field '" << name << "'");
  }
  return out;
}

template <int D>
std::vector<VtkArray> wall_vtk_arrays(const WallSet<D>& w) {
  return {{"pressure", 1, VtkType::Float64, w.p.data()},
          {"ghost_velocity", D, VtkType::Float64, w.v_ghost.data()},
          {"no_slip", 1, VtkType::Int32, w.no_slip.data()}};
}

}  // namespace sphase::io
