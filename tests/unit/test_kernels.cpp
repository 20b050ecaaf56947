// Kernel properties: normalisation, zero gradient sum on a lattice, gradient = finite difference.
#include <gtest/gtest.h>

#include "sphase/kernels/kernels.hpp"

using namespace sphase;

namespace {

// ∫ W dV by the midpoint rule on a fine lattice covering the support.
template <class K, int D>
double integral(const K& k, double step) {
  const double s = k.support();
  const int n = static_cast<int>(std::ceil(s / step));
  double sum = 0;
  if constexpr (D == 2) {
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j) sum += k.value(std::hypot((i + 0.5) * step, (j + 0.5) * step));
    return sum * step * step;
  } else {
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j)
        for (int l = -n; l < n; ++l)
          sum += k.value(std::sqrt(std::pow((i + 0.5) * step, 2) + std::pow((j + 0.5) * step, 2) +
                                   std::pow((l + 0.5) * step, 2)));
    return sum * step * step * step;
  }
}

template <class K>
void check_derivative(const K& k) {
  for (double r = 0.05 * k.h; r < 2 * k.h; r += 0.037 * k.h) {
    const double e = 1e-6 * k.h;
    const double fd = (k.value(r + e) - k.value(r - e)) / (2 * e);
    EXPECT_NEAR(k.derivative(r), fd, 1e-6 * std::abs(k.value(0)) / k.h) << K::name << " r/h=" << r / k.h;
  }
  for (double r = 0.05 * k.h; r < 2 * k.h; r += 0.041 * k.h)
    EXPECT_NEAR(k.derivative_over_r(r), k.derivative(r) / r, 1e-12 * std::abs(k.derivative_over_r(r)));
  EXPECT_TRUE(std::isfinite(k.derivative_over_r(0.0)));
  EXPECT_EQ(k.value(2 * k.h), 0.0);
  EXPECT_EQ(k.derivative(2 * k.h), 0.0);
}

template <class K, int D>
void check_gradient_sum(double h_over_dx) {
  // Σ_b ∇_a W_ab over a full lattice around a vanishes by symmetry (to round-off).
  const double dx = 0.1;
  K k(h_over_dx * dx);
  const int n = static_cast<int>(std::ceil(k.support() / dx)) + 1;
  Vec<D> g{};
  double scale = 0;
  auto add = [&](Vec<D> r) {
    const double rr = norm(r);
    if (rr == 0 || rr >= k.support()) return;
    g += r * (k.derivative(rr) / rr);
    scale += std::abs(k.derivative(rr));
  };
  if constexpr (D == 2) {
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) add(Vec<2>{{i * dx, j * dx}});
  } else {
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j)
        for (int l = -n; l <= n; ++l) add(Vec<3>{{i * dx, j * dx, l * dx}});
  }
  for (int d = 0; d < D; ++d) EXPECT_NEAR(g[d], 0.0, 1e-13 * scale);
}

}  // namespace

TEST(Kernels, NormalisationIsOne2D) {
  EXPECT_NEAR((integral<WendlandC2<2>, 2>(WendlandC2<2>(0.1), 0.0025)), 1.0, 1e-4);
  EXPECT_NEAR((integral<WendlandC4<2>, 2>(WendlandC4<2>(0.1), 0.0025)), 1.0, 1e-4);
  EXPECT_NEAR((integral<CubicSpline<2>, 2>(CubicSpline<2>(0.1), 0.0025)), 1.0, 1e-4);
}

TEST(Kernels, NormalisationIsOne3D) {
  EXPECT_NEAR((integral<WendlandC2<3>, 3>(WendlandC2<3>(0.1), 0.01)), 1.0, 1e-3);
  EXPECT_NEAR((integral<WendlandC4<3>, 3>(WendlandC4<3>(0.1), 0.01)), 1.0, 1e-3);
  EXPECT_NEAR((integral<CubicSpline<3>, 3>(CubicSpline<3>(0.1), 0.01)), 1.0, 1e-3);
}

TEST(Kernels, WendlandC2MatchesPaperEquation2) {
  // eq. (2), 3-D: W = 21/(16 π h³) (1 − q/2)^4 (2q + 1); at q = 1: 21/(16π) · 3/16.
  WendlandC2<3> k(1.0);
  EXPECT_NEAR(k.value(1.0), 21.0 / (16.0 * pi) * std::pow(0.5, 4) * 3.0, 1e-15);
  EXPECT_NEAR(k.value(0.0), 21.0 / (16.0 * pi), 1e-15);
  WendlandC2<2> k2(2.0);
  EXPECT_NEAR(k2.value(0.0), 7.0 / (4.0 * pi * 4.0), 1e-15);
}

TEST(Kernels, DerivativeEqualsFiniteDifference) {
  check_derivative(WendlandC2<2>(0.3));
  check_derivative(WendlandC2<3>(0.3));
  check_derivative(WendlandC4<2>(0.3));
  check_derivative(WendlandC4<3>(0.3));
  check_derivative(CubicSpline<2>(0.3));
  check_derivative(CubicSpline<3>(0.3));
}

TEST(Kernels, GradientSumVanishesOnLattice) {
  check_gradient_sum<WendlandC2<2>, 2>(1.5);
  check_gradient_sum<WendlandC2<3>, 3>(1.73);
  check_gradient_sum<WendlandC4<2>, 2>(2.0);
  check_gradient_sum<CubicSpline<3>, 3>(1.3);
}

namespace {
template <class K>
void check_combined(const K& k) {
  // The branch-free W and (dW/dr)/r agree with the separate functions inside the support and
  // are exactly 0 at and beyond it (lists with a skin rely on that).
  for (double r = 0.0; r < 2.5 * k.h; r += 0.013 * k.h) {
    double w, f;
    k.value_and_derivative_over_r(r, w, f);
    EXPECT_NEAR(w, k.value(r), 1e-13 * k.value(0)) << K::name << " r/h=" << r / k.h;
    EXPECT_NEAR(f, k.derivative_over_r(r), 1e-13 * std::abs(k.derivative_over_r(0))) << K::name << " r/h=" << r / k.h;
    if (r >= 2 * k.h) {
      EXPECT_EQ(w, 0.0);
      EXPECT_EQ(f, 0.0);
    }
  }
}
}  // namespace

TEST(Kernels, CombinedValueAndDerivativeMatchAndVanishOutside) {
  check_combined(WendlandC2<2>(0.3));
  check_combined(WendlandC2<3>(0.3));
  check_combined(WendlandC4<2>(0.3));
  check_combined(WendlandC4<3>(0.3));
  check_combined(CubicSpline<2>(0.3));
  check_combined(CubicSpline<3>(0.3));
}
