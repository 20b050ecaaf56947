#pragma once
// Cell-linked list with cell size >= kernel support. Particles are sorted by cell (stable
// counting sort) so that every cell is a contiguous index range; periodic images on any axis.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/core/types.hpp"

namespace sphase {

/// Axis-aligned domain with periodicity per axis.
template <int D>
struct Box {
  Vec<D> lo, hi;
  std::array<bool, D> periodic{};
  Real length(int d) const { return hi[d] - lo[d]; }
  /// Nearest periodic image of a separation vector (periodic axes only).
  Vec<D> min_image(Vec<D> r) const {
    for (int d = 0; d < D; ++d) {
      if (!periodic[d]) continue;
      const Real L = length(d);
      if (r[d] > 0.5 * L) r[d] -= L;
      else if (r[d] < -0.5 * L) r[d] += L;
    }
    return r;
  }
};

template <int D>
class CellList {
 public:
  /// Periodic axes get floor(L / cell_size_min) cells (at least 3 are required so that an image
  /// is never visited twice); other axes cover [lo - margin, hi + margin]. Points outside the grid
  /// are clamped into the border cells, which keeps every pair within the support in adjacent cells.
  void configure(const Box<D>& box, Real cell_size_min, Real margin) {
    box_ = box;
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) {
      if (box.periodic[d]) {
        const int n = static_cast<int>(std::floor(box.length(d) / cell_size_min));
        SPHASE_REQUIRE(n >= 3, "periodic axis " << d << " has length " << box.length(d)
                                << ", less than 3 kernel supports (" << 3 * cell_size_min
                                << "); enlarge the domain along that axis or reduce h");
        ncell_[d] = n;
        origin_[d] = box.lo[d];
        cell_size_[d] = box.length(d) / n;
      } else {
        const Real extent = box.length(d) + 2 * margin;
        ncell_[d] = std::max(1, static_cast<int>(std::ceil(extent / cell_size_min)));
        origin_[d] = box.lo[d] - margin;
        cell_size_[d] = cell_size_min;
      }
      inv_cell_[d] = 1 / cell_size_[d];
      total *= static_cast<std::size_t>(ncell_[d]);
    }
    cell_start_.assign(total + 1, 0);
  }

  int cell_coord(const Vec<D>& x, int d) const {
    const int c = static_cast<int>(std::floor((x[d] - origin_[d]) * inv_cell_[d]));
    return std::clamp(c, 0, ncell_[d] - 1);
  }
  std::size_t cell_index(const Vec<D>& x) const {
    std::size_t idx = 0;
    for (int d = D - 1; d >= 0; --d) idx = idx * ncell_[d] + static_cast<std::size_t>(cell_coord(x, d));
    return idx;
  }

  /// Bins the points and returns the sorting permutation (new index k holds old index order[k]).
  /// The caller reorders its particle fields with it; afterwards the cell ranges refer to the
  /// sorted order.
  const std::vector<std::uint32_t>& build(const std::vector<Vec<D>>& x) {
    const std::size_t n = x.size(), ncells = cell_start_.size() - 1;
    cell_of_.resize(n);
    std::fill(cell_start_.begin(), cell_start_.end(), 0u);
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) cell_of_[i] = static_cast<std::uint32_t>(cell_index(x[i]));
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
    order_.resize(n);
    cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    return order_;
  }

  /// Calls f(j, r_ij, r²) for every point j ≥ first (in sorted order) with |r_ij| < radius,
  /// where r_ij = xi − x_j (nearest periodic image). `xs` are the sorted positions. With
  /// first = i + 1 (half lists) the cells before i's own are skipped as empty ranges.
  template <class F>
  void for_each_neighbor(const Vec<D>& xi, const std::vector<Vec<D>>& xs, Real radius, F&& f,
                         std::uint32_t first = 0) const {
    const Real r2max = radius * radius;
    std::array<int, D> ci;
    for (int d = 0; d < D; ++d) ci[d] = cell_coord(xi, d);
    if constexpr (D == 2) {
      for (int oy = -1; oy <= 1; ++oy) {
        Real sy; int cy;
        if (!neighbour_cell(1, ci[1] + oy, cy, sy)) continue;
        const std::size_t row = static_cast<std::size_t>(cy) * ncell_[0];
        if (contiguous_x(ci[0])) {  // the three cells of the row are one index range
          visit_range(row + std::max(ci[0] - 1, 0), row + std::min(ci[0] + 1, ncell_[0] - 1),
                      Vec<D>{{xi[0], xi[1] - sy}}, xs, r2max, f, first);
          continue;
        }
        for (int ox = -1; ox <= 1; ++ox) {
          Real sx; int cx;
          if (!neighbour_cell(0, ci[0] + ox, cx, sx)) continue;
          visit_cell(row + cx, Vec<D>{{xi[0] - sx, xi[1] - sy}}, xs, r2max, f, first);
        }
      }
    } else {
      for (int oz = -1; oz <= 1; ++oz) {
        Real sz; int cz;
        if (!neighbour_cell(2, ci[2] + oz, cz, sz)) continue;
        for (int oy = -1; oy <= 1; ++oy) {
          Real sy; int cy;
          if (!neighbour_cell(1, ci[1] + oy, cy, sy)) continue;
          const std::size_t row = (static_cast<std::size_t>(cz) * ncell_[1] + cy) * ncell_[0];
          if (contiguous_x(ci[0])) {
            visit_range(row + std::max(ci[0] - 1, 0), row + std::min(ci[0] + 1, ncell_[0] - 1),
                        Vec<D>{{xi[0], xi[1] - sy, xi[2] - sz}}, xs, r2max, f, first);
            continue;
          }
          for (int ox = -1; ox <= 1; ++ox) {
            Real sx; int cx;
            if (!neighbour_cell(0, ci[0] + ox, cx, sx)) continue;
            visit_cell(row + cx, Vec<D>{{xi[0] - sx, xi[1] - sy, xi[2] - sz}}, xs, r2max, f, first);
          }
        }
      }
    }
  }

  const Box<D>& box() const { return box_; }
  std::size_t cell_count() const { return cell_start_.size() - 1; }

 private:
  // Maps a possibly out-of-range cell coordinate to a valid one and the image shift to subtract
  // from the query position; false when there is no such cell (non-periodic edge).
  bool neighbour_cell(int d, int c, int& out, Real& shift) const {
    shift = 0;
    if (c >= 0 && c < ncell_[d]) { out = c; return true; }
    if (!box_.periodic[d]) return false;
    if (c < 0) { out = c + ncell_[d]; shift = -box_.length(d); }
    else { out = c - ncell_[d]; shift = box_.length(d); }
    return true;
  }

  // Along x the neighbouring cells are consecutive in memory unless a periodic wrap is needed.
  bool contiguous_x(int cx) const { return !box_.periodic[0] || (cx >= 1 && cx + 1 < ncell_[0]); }

  template <class F>
  void visit_range(std::size_t c0, std::size_t c1, const Vec<D>& xq, const std::vector<Vec<D>>& xs, Real r2max, F& f,
                   std::uint32_t first) const {
    const std::uint32_t end = cell_start_[c1 + 1];
    for (std::uint32_t j = std::max(cell_start_[c0], first); j < end; ++j) {
      const Vec<D> r = xq - xs[j];
      const Real r2 = norm2(r);
      if (r2 < r2max) f(j, r, r2);
    }
  }

  template <class F>
  void visit_cell(std::size_t c, const Vec<D>& xq, const std::vector<Vec<D>>& xs, Real r2max, F& f,
                  std::uint32_t first) const {
    const std::uint32_t end = cell_start_[c + 1];
    for (std::uint32_t j = std::max(cell_start_[c], first); j < end; ++j) {
      const Vec<D> r = xq - xs[j];
      const Real r2 = norm2(r);
      if (r2 < r2max) f(j, r, r2);
    }
  }

  Box<D> box_{};
  std::array<int, D> ncell_{};
  Vec<D> origin_{}, cell_size_{}, inv_cell_{};
  std::vector<std::uint32_t> cell_start_, cell_of_, order_, cursor_;
};

}  // namespace sphase
