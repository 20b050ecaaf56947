#pragma once
// Neighbour (Verlet) lists built from the cell list with a radius of the kernel support plus a
// skin, and reused by every pass until the particles have moved too far. Storage is per thread, for the static partition of particles the
// passes use, so building it needs no synchronisation.
#include <omp.h>

#include <cstdint>
#include <vector>

#include "sphase/neighbors/cell_list.hpp"

namespace sphase {

template <int D>
class NeighborList {
 public:
  /// Visits the neighbours of every query point q (positions xq) among the sorted points xs with
  /// cells and records them: on_start(q), then on_pair(q, j, r_qj, r²) per neighbour, then
  /// on_done(q).
  template <class S, class F, class G>
  void build(const std::vector<Vec<D>>& xq, const CellList<D>& cells, const std::vector<Vec<D>>& xs,
             Real radius, const Box<D>& box, S&& on_start, F&& on_pair, G&& on_done) {
    const std::size_t n = xq.size();
    begin_.resize(n);
    count_.resize(n);
    box_ = box;
    #pragma omp parallel
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      #pragma omp single
      store_.resize(static_cast<std::size_t>(nt));
      // Work on a vector owned by this thread's stack frame: the vector headers in store_ share a
      // cache line, and updating them on every push_back would serialise the threads.
      std::vector<std::uint32_t> local;
      local.swap(store_[static_cast<std::size_t>(t)]);
      local.clear();
      std::vector<std::size_t> start;
      const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
      start.reserve(hi - lo);
      for (std::size_t q = lo; q < hi; ++q) {
        start.push_back(local.size());
        on_start(q);
        cells.for_each_neighbor(xq[q], xs, radius, [&](std::uint32_t j, const Vec<D>& r, Real r2) {
          local.push_back(j);
          on_pair(q, j, r, r2);
        });
        count_[q] = static_cast<std::uint32_t>(local.size() - start.back());
        on_done(q);
      }
      for (std::size_t q = lo; q < hi; ++q) begin_[q] = local.data() + start[q - lo];
      store_[static_cast<std::size_t>(t)].swap(local);  // the data pointer survives the swap
    }
  }

  /// Calls f(j, r_qj, r²) for the recorded neighbours of q closer than √r2max, with the nearest
  /// periodic image.
  template <class F>
  void for_each(std::size_t q, const Vec<D>& xq, const std::vector<Vec<D>>& xs, Real r2max, F&& f) const {
    const std::uint32_t* js = begin_[q];
    const std::uint32_t c = count_[q];
    for (std::uint32_t k = 0; k < c; ++k) {
      const std::uint32_t j = js[k];
      const Vec<D> r = box_.min_image(xq - xs[j]);
      const Real r2 = norm2(r);
      if (r2 < r2max) f(j, r, r2);
    }
  }

 private:
  std::vector<std::vector<std::uint32_t>> store_;
  std::vector<const std::uint32_t*> begin_;
  std::vector<std::uint32_t> count_;
  Box<D> box_{};
};

}  // namespace sphase
