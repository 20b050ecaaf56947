#pragma once
// Neighbour (Verlet) lists built from the cell list with a radius of the kernel support plus a
// skin, and reused by every pass until the particles have moved too far. Entries are stored in
// one array (CSR: the neighbours of q are entries offset(q) .. offset(q+1) − 1), so that a pass
// can keep per-entry data (kernel values) aligned with it. A half list keeps only the
// neighbours j > q of a set with itself: each pair once, for passes that add a pair's
// contribution to both particles.
#include <omp.h>

#include <cstdint>
#include <vector>

#include "sphase/neighbors/cell_list.hpp"

namespace sphase {

template <int D>
class NeighborList {
 public:
  /// Keep only j > q (the query and the source set must then be the same set).
  void set_half(bool half) { half_ = half; }
  bool half() const { return half_; }

  /// Visits the neighbours of every query point q (positions xq) among the sorted points xs with
  /// cells and records them: on_start(q), then on_pair(q, j, r_qj, r²) per recorded neighbour,
  /// then on_done(q).
  template <class S, class F, class G>
  void build(const std::vector<Vec<D>>& xq, const CellList<D>& cells, const std::vector<Vec<D>>& xs,
             Real radius, const Box<D>& box, S&& on_start, F&& on_pair, G&& on_done) {
    const std::size_t n = xq.size();
    offset_.assign(n + 1, 0);
    box_ = box;
    std::vector<std::size_t> base;
    #pragma omp parallel
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      #pragma omp single
      base.assign(static_cast<std::size_t>(nt) + 1, 0);
      // Gathered into a vector of this thread's stack frame first, then copied into place.
      std::vector<std::uint32_t> local;
      std::vector<std::size_t> counts;
      local.reserve(scratch_hint_);
      const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
      counts.reserve(hi - lo);
      for (std::size_t q = lo; q < hi; ++q) {
        const std::size_t start = local.size();
        on_start(q);
        cells.for_each_neighbor(
            xq[q], xs, radius,
            [&](std::uint32_t j, const Vec<D>& r, Real r2) {
              local.push_back(j);
              on_pair(q, j, r, r2);
            },
            half_ ? static_cast<std::uint32_t>(q + 1) : 0);  // half: only j > q is visited
        counts.push_back(local.size() - start);
        on_done(q);
      }
      base[static_cast<std::size_t>(t) + 1] = local.size();
      #pragma omp barrier
      #pragma omp single
      {
        for (int k = 0; k < nt; ++k) base[k + 1] += base[k];
        js_.resize(base[static_cast<std::size_t>(nt)]);
      }
      std::size_t pos = base[static_cast<std::size_t>(t)];
      for (std::size_t q = lo; q < hi; ++q) {
        offset_[q] = pos;
        pos += counts[q - lo];
      }
      std::copy(local.begin(), local.end(), js_.begin() + static_cast<std::ptrdiff_t>(base[static_cast<std::size_t>(t)]));
    }
    offset_[n] = js_.size();
    scratch_hint_ = js_.size() / std::max<std::size_t>(1, base.size() - 1) + 64;
  }

  /// Entries of q: indices offset(q) .. offset(q + 1) − 1 into neighbors().
  std::size_t begin(std::size_t q) const { return offset_[q]; }
  std::size_t end(std::size_t q) const { return offset_[q + 1]; }
  const std::uint32_t* neighbors() const { return js_.data(); }
  std::size_t entry_count() const { return js_.size(); }
  const Box<D>& box() const { return box_; }

  /// Calls f(j, r_qj, r²) for the recorded neighbours of q closer than √r2max, with the nearest
  /// periodic image.
  template <class F>
  void for_each(std::size_t q, const Vec<D>& xq, const std::vector<Vec<D>>& xs, Real r2max, F&& f) const {
    const std::uint32_t* js = js_.data();
    for (std::size_t k = offset_[q], e = offset_[q + 1]; k < e; ++k) {
      const std::uint32_t j = js[k];
      const Vec<D> r = box_.min_image(xq - xs[j]);
      const Real r2 = norm2(r);
      if (r2 < r2max) f(j, r, r2);
    }
  }

 private:
  std::vector<std::uint32_t> js_;
  std::vector<std::size_t> offset_;
  std::size_t scratch_hint_ = 0;
  bool half_ = false;
  Box<D> box_{};
};

}  // namespace sphase
