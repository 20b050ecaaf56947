#pragma once
// Scalar type and the fixed-size vector used for positions, velocities and gradients.
#include <array>
#include <cmath>
#include <cstddef>

/// Forces inlining of a small function called per pair from the pair loop (terms whose call
/// the compiler's heuristics would otherwise keep out of the loop).
#define SPHASE_INLINE [[gnu::always_inline]] inline

namespace sphase {

using Real = double;

/// D-component vector (D = 2 or 3) with value semantics; all arithmetic is inlined.
template <int D>
struct Vec {
  static_assert(D == 2 || D == 3, "sphase supports 2-D and 3-D");
  std::array<Real, D> c{};

  constexpr Real& operator[](int i) { return c[static_cast<std::size_t>(i)]; }
  constexpr Real operator[](int i) const { return c[static_cast<std::size_t>(i)]; }

  static constexpr Vec zero() { return Vec{}; }
  static constexpr Vec filled(Real v) {
    Vec r;
    for (int i = 0; i < D; ++i) r[i] = v;
    return r;
  }

  constexpr Vec& operator+=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] += o.c[i];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] -= o.c[i];
    return *this;
  }
  constexpr Vec& operator*=(Real s) {
    for (int i = 0; i < D; ++i) c[i] *= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator-(Vec a) {
    for (int i = 0; i < D; ++i) a.c[i] = -a.c[i];
    return a;
  }
  friend constexpr Vec operator*(Vec a, Real s) { return a *= s; }
  friend constexpr Vec operator*(Real s, Vec a) { return a *= s; }
  friend constexpr Vec operator/(Vec a, Real s) { return a *= (Real(1) / s); }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

template <int D>
constexpr Real dot(const Vec<D>& a, const Vec<D>& b) {
  Real s = 0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}
template <int D>
constexpr Real norm2(const Vec<D>& a) { return dot(a, a); }
template <int D>
inline Real norm(const Vec<D>& a) { return std::sqrt(norm2(a)); }

inline constexpr Real pi = 3.14159265358979323846;

}  // namespace sphase
