#pragma once
// Smoothing kernels with compact support 2h: value W(r) and radial derivative dW/dr.
// ∇_a W_ab = (r_ab / |r_ab|) dW/dr. Units: W in 1/m^D, dW/dr in 1/m^(D+1).
#include <cmath>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "sphase/core/types.hpp"

namespace sphase {

/// min(q, 2) as a select instruction: compilers tend to turn the comparison into a branch
/// (splitting off the q = 2 path, where the kernel is 0), which mispredicts on lists with a skin.
inline Real clamp_to_2(Real q) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(q), _mm_set_sd(2.0)));
#else
  return q < 2 ? q : Real(2);
#endif
}

/// Wendland C2, paper eq. (2): W = α_D (1 − q/2)^4 (2q + 1), q = r/h < 2,
/// α_2 = 7/(4π h²), α_3 = 21/(16π h³) (Wendland 1995).
template <int D>
struct WendlandC2 {
  static constexpr const char* name = "wendland_c2";
  Real h, inv_h, alpha;
  explicit WendlandC2(Real h_) : h(h_), inv_h(1 / h_),
      alpha(D == 2 ? 7.0 / (4.0 * pi * h_ * h_) : 21.0 / (16.0 * pi * h_ * h_ * h_)) {}
  Real support() const { return 2 * h; }
  Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q, t2 = t * t;
    return alpha * t2 * t2 * (2 * q + 1);
  }
  /// dW/dr = α (−5 q (1 − q/2)^3) / h
  Real derivative(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q;
    return -5 * alpha * q * t * t * t * inv_h;
  }
  /// (dW/dr) / r = −5 α (1 − q/2)^3 / h², finite at r = 0 and free of a division.
  Real derivative_over_r(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q;
    return -5 * alpha * t * t * t * inv_h * inv_h;
  }
  /// W and (dW/dr)/r together, both 0 at and beyond the support, without a branch (q is
  /// clamped to 2, where both vanish): for loops over lists that include a skin.
  SPHASE_INLINE void value_and_derivative_over_r(Real r, Real& w, Real& f_over_r) const {
    const Real q = clamp_to_2(r * inv_h);
    const Real t = 1 - 0.5 * q, t3 = t * t * t;
    w = alpha * t3 * t * (2 * q + 1);
    f_over_r = -5 * alpha * t3 * inv_h * inv_h;
  }
};

/// Wendland C4 with support 2h: W = α_D (1 − q/2)^6 (35/12 q² + 3q + 1),
/// α_2 = 9/(4π h²), α_3 = 495/(256π h³) (Dehnen & Aly 2012, support H = 2h).
template <int D>
struct WendlandC4 {
  static constexpr const char* name = "wendland_c4";
  Real h, inv_h, alpha;
  explicit WendlandC4(Real h_) : h(h_), inv_h(1 / h_),
      alpha(D == 2 ? 9.0 / (4.0 * pi * h_ * h_) : 495.0 / (256.0 * pi * h_ * h_ * h_)) {}
  Real support() const { return 2 * h; }
  Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q, t2 = t * t;
    return alpha * t2 * t2 * t2 * (35.0 / 12.0 * q * q + 3 * q + 1);
  }
  /// dW/dr = α (−14/3) q (1 + 5q/2)(1 − q/2)^5 / h
  Real derivative(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q, t2 = t * t;
    return -14.0 / 3.0 * alpha * q * (1 + 2.5 * q) * t2 * t2 * t * inv_h;
  }
  /// (dW/dr) / r, finite at r = 0.
  Real derivative_over_r(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    const Real t = 1 - 0.5 * q, t2 = t * t;
    return -14.0 / 3.0 * alpha * (1 + 2.5 * q) * t2 * t2 * t * inv_h * inv_h;
  }
  /// W and (dW/dr)/r together, both 0 at and beyond the support, without a branch.
  SPHASE_INLINE void value_and_derivative_over_r(Real r, Real& w, Real& f_over_r) const {
    const Real q = clamp_to_2(r * inv_h);
    const Real t = 1 - 0.5 * q, t2 = t * t, t5 = t2 * t2 * t;
    w = alpha * t5 * t * (35.0 / 12.0 * q * q + 3 * q + 1);
    f_over_r = -14.0 / 3.0 * alpha * (1 + 2.5 * q) * t5 * inv_h * inv_h;
  }
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h:
/// W = α_D {1 − 1.5 q² + 0.75 q³ (q<1); 0.25 (2 − q)³ (1≤q<2)}, α_2 = 10/(7π h²), α_3 = 1/(π h³).
template <int D>
struct CubicSpline {
  static constexpr const char* name = "cubic_spline";
  Real h, inv_h, alpha;
  explicit CubicSpline(Real h_) : h(h_), inv_h(1 / h_),
      alpha(D == 2 ? 10.0 / (7.0 * pi * h_ * h_) : 1.0 / (pi * h_ * h_ * h_)) {}
  Real support() const { return 2 * h; }
  Real value(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    if (q < 1) return alpha * (1 - 1.5 * q * q + 0.75 * q * q * q);
    const Real t = 2 - q;
    return alpha * 0.25 * t * t * t;
  }
  Real derivative(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    if (q < 1) return alpha * (-3 * q + 2.25 * q * q) * inv_h;
    const Real t = 2 - q;
    return -0.75 * alpha * t * t * inv_h;
  }
  /// (dW/dr) / r; the cubic spline's derivative vanishes linearly at r = 0, so this is finite.
  Real derivative_over_r(Real r) const {
    const Real q = r * inv_h;
    if (q >= 2) return 0;
    if (q < 1) return alpha * (-3 + 2.25 * q) * inv_h * inv_h;
    const Real t = 2 - q;
    return -0.75 * alpha * t * t * inv_h / r;
  }
  /// W and (dW/dr)/r together, both 0 at and beyond the support.
  SPHASE_INLINE void value_and_derivative_over_r(Real r, Real& w, Real& f_over_r) const {
    w = value(r);
    f_over_r = derivative_over_r(r);
  }
};

/// Σ_b W(|r_b|) dx^D over the points r_b of a square (cubic) lattice of spacing dx, the point
/// itself included: the number density σ dx^D of a particle of a uniform lattice. It is 1 in
/// the continuum limit and 1.0051 for the Wendland C2 kernel at h = 1.5 dx, so that V = 1/σ
/// under-estimates the lattice volume dx^D by 0.5 % there.
template <int D, class Kernel>
Real lattice_kernel_sum(const Kernel& kernel, Real dx) {
  const int n = static_cast<int>(std::ceil(kernel.support() / dx));
  Real sum = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = (D == 3 ? -n : 0); k <= (D == 3 ? n : 0); ++k) {
        const Real r = dx * std::sqrt(static_cast<Real>(i * i + j * j + k * k));
        sum += kernel.value(r);
      }
  return sum * std::pow(dx, D);
}

}  // namespace sphase
