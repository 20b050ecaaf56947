#pragma once
// Measures of the phases and their interfaces: per phase the centroid, the mean velocity (the
// rise velocity of a bubble or drop) and the volume (area in 2-D); the pressure jump across the
// interface (the mean pressure of the dispersed phase minus that of the continuous phase, each
// over the particles farther than `exclusion` from any particle of another phase, i.e. outside
// the smoothed interface); in 2-D the circularity of the dispersed phase (perimeter of the
// circle of its area over the length of its colour-0.5 contour, diagnostics/interface_contour).
// The micro-mixing measure is the fraction of particles whose neighbours within `exclusion` are
// mostly (more than half) of another phase. The dispersed phase is the one of smallest volume. On periodic axes the centroid is the
// circular mean, so that a drop that crosses the boundary keeps its centroid.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sphase/core/particle_set.hpp"
#include "sphase/diagnostics/interface_contour.hpp"
#include "sphase/neighbors/cell_list.hpp"

namespace sphase {

template <int D>
struct PhaseMeasures {
  Vec<D> centroid{};     // [m]
  Vec<D> velocity{};     // mass-weighted mean velocity [m/s]
  Real volume = 0;       // Σ V [m^D]
  Real interior_pressure = 0;  // mean p away from the interface [Pa]
  std::size_t interior = 0;    // particles in that mean
};

template <int D>
struct InterfaceSummary {
  std::vector<PhaseMeasures<D>> phases;
  int dispersed = 0, continuous = 0;
  Real pressure_jump = 0;    // interior pressure of the dispersed phase minus the continuous one [Pa]
  Real circularity = 0;      // 2-D; 0 in 3-D [-]
  Real contour_length = 0;   // 2-D, of the dispersed phase's colour-0.5 contour [m]
  Real mixed_fraction = 0;   // particles whose neighbours are mostly of another phase / all [-]
};

/// Measures of the fluid `f` of `phase_count` phases. `cells` must be valid for queries of radius
/// `exclusion` (the solver's fluid cell list is, for radii up to the kernel support).
template <int D, class Kernel>
InterfaceSummary<D> summarise_interface(const FluidSet<D>& f, const CellList<D>& cells, const Kernel& kernel,
                                        const Box<D>& box, int phase_count, Real exclusion, Real contour_spacing) {
  InterfaceSummary<D> s;
  const auto np = static_cast<std::size_t>(phase_count);
  s.phases.assign(np, {});
  std::vector<Real> mass(np, 0);
  std::vector<Vec<D>> cos_sum(np), sin_sum(np), plain(np);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto k = static_cast<std::size_t>(f.phase[i]);
    PhaseMeasures<D>& m = s.phases[k];
    m.volume += f.vol[i];
    m.velocity += f.mass[i] * f.v[i];
    mass[k] += f.mass[i];
    for (int d = 0; d < D; ++d) {
      const Real theta = 2 * pi * (f.x[i][d] - box.lo[d]) / box.length(d);
      cos_sum[k][d] += f.vol[i] * std::cos(theta);
      sin_sum[k][d] += f.vol[i] * std::sin(theta);
      plain[k][d] += f.vol[i] * f.x[i][d];
    }
    std::size_t same = 0, other = 0;  // neighbours (self included) of its phase and of others
    cells.for_each_neighbor(f.x[i], f.x, exclusion, [&](std::uint32_t b, const Vec<D>&, Real) {
      (f.phase[b] == f.phase[i] ? same : other) += 1;
    });
    const bool interior = other == 0;
    if (other > same) s.mixed_fraction += 1;
    if (interior) {
      m.interior_pressure += f.p[i];
      ++m.interior;
    }
  }
  if (f.size() > 0) s.mixed_fraction /= static_cast<Real>(f.size());
  for (std::size_t k = 0; k < np; ++k) {
    PhaseMeasures<D>& m = s.phases[k];
    if (mass[k] > 0) m.velocity = m.velocity / mass[k];
    if (m.interior > 0) m.interior_pressure /= static_cast<Real>(m.interior);
    for (int d = 0; d < D; ++d) {
      if (m.volume <= 0) continue;
      if (box.periodic[d]) {
        Real theta = std::atan2(sin_sum[k][d], cos_sum[k][d]);
        if (theta < 0) theta += 2 * pi;
        m.centroid[d] = box.lo[d] + theta / (2 * pi) * box.length(d);
      } else {
        m.centroid[d] = plain[k][d] / m.volume;
      }
    }
    if (m.volume > 0 && m.volume < s.phases[static_cast<std::size_t>(s.dispersed)].volume) s.dispersed = static_cast<int>(k);
    if (m.volume > s.phases[static_cast<std::size_t>(s.continuous)].volume) s.continuous = static_cast<int>(k);
  }
  if (s.phases[static_cast<std::size_t>(s.dispersed)].volume <= 0) s.dispersed = s.continuous;
  s.pressure_jump = s.phases[static_cast<std::size_t>(s.dispersed)].interior_pressure -
                    s.phases[static_cast<std::size_t>(s.continuous)].interior_pressure;
  if constexpr (D == 2) {
    const auto segs = colour_contour(f, cells, kernel, s.dispersed, box, contour_spacing);
    for (const auto& sg : segs) s.contour_length += norm(sg.b - sg.a);
    const Real area = s.phases[static_cast<std::size_t>(s.dispersed)].volume;
    s.circularity = s.contour_length > 0 ? 2 * std::sqrt(pi * area) / s.contour_length : 0;
  }
  return s;
}

/// Column names of an InterfaceSummary in diagnostics.csv, for phases named `names`.
template <int D>
std::vector<std::string> interface_columns(const std::vector<std::string>& names) {
  const char* axes[] = {"x", "y", "z"};
  std::vector<std::string> cols;
  for (const auto& n : names) {
    for (int d = 0; d < D; ++d) cols.push_back(std::string("centroid_") + axes[d] + "_" + n);
    for (int d = 0; d < D; ++d) cols.push_back(std::string("velocity_") + axes[d] + "_" + n);
    cols.push_back("volume_" + n);
    cols.push_back("interior_pressure_" + n);
  }
  cols.push_back("pressure_jump");
  if (D == 2) cols.push_back("circularity");
  cols.push_back("mixed_fraction");
  return cols;
}

/// The values of those columns.
template <int D>
void append_interface_row(const InterfaceSummary<D>& s, std::vector<double>& row) {
  for (const auto& m : s.phases) {
    for (int d = 0; d < D; ++d) row.push_back(m.centroid[d]);
    for (int d = 0; d < D; ++d) row.push_back(m.velocity[d]);
    row.push_back(m.volume);
    row.push_back(m.interior_pressure);
  }
  row.push_back(s.pressure_jump);
  if (D == 2) row.push_back(s.circularity);
  row.push_back(s.mixed_fraction);
}

}  // namespace sphase
