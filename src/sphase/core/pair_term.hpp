#pragma once
// What a pair term sees: the pair geometry, read-only views of the fields it declares, and the
// typed sums it returns (engine/pair_loop.hpp runs the terms; physics/ defines them).
#include <cstddef>
#include <tuple>

#include "sphase/core/pair_sums.hpp"
#include "sphase/core/particle_set.hpp"

namespace sphase {

/// Geometry of one pair a, b, computed once per pair.
template <int D>
struct PairGeometry {
  Vec<D> r;   // r_ab = r_a − r_b (minimum image) [m]
  Real r2;    // |r_ab|² [m²]
  Real w;     // W_ab [1/m^D] (over kept fluid–fluid pairs only for terms that need it, else 0)
  Real f;     // (dW/dr)/r [1/m^(D+2)]: ∇_a W_ab = r_ab f; 0 beyond the support and at r = 0
  Vec<D> grad() const { return r * f; }
};

/// A pair's contributions to particle a and to particle b.
template <int D, class List>
struct PairSums {
  Sums<D, List> to_a, to_b;
};

/// Read access to the declared fields of a particle set: view.get<Tag>(i). Holds the column
/// pointers, so that a copy on a thread's stack keeps them in registers.
template <class Set, int D, class Reads> class FieldView;
template <class Set, int D, class... Tags>
class FieldView<Set, D, FieldList<Tags...>> {
 public:
  explicit FieldView(const Set& s) : cols_{Tags::column(s).data()...} {}
  template <class Tag>
    requires(FieldList<Tags...>::template contains<Tag>)
  const auto& get(std::size_t i) const {
    return std::get<index_of<Tag>()>(cols_)[i];
  }

 private:
  template <class Tag> static constexpr std::size_t index_of() {
    std::size_t k = 0, found = 0;
    ((Tag::index == Tags::index ? (found = k, ++k) : ++k), ...);
    return found;
  }
  std::tuple<const typename Tags::template type<D>*...> cols_;
};

template <int D, class Reads> using FluidView = FieldView<FluidSet<D>, D, Reads>;
template <int D, class Reads> using WallView = FieldView<WallSet<D>, D, Reads>;

}  // namespace sphase
