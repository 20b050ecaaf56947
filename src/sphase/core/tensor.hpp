#pragma once
// D × D tensor stored as D vectors, for gradients of vector fields: t.row[k] is ∂_k of the
// field, so t.row[k][i] = ∂u_i/∂x_k.
#include <array>
#include <cmath>
#include <string_view>

#include "sphase/core/types.hpp"

namespace sphase {

template <int D>
struct Tensor {
  std::array<Vec<D>, D> row{};
  constexpr Tensor& operator+=(const Tensor& o) {
    for (int k = 0; k < D; ++k) row[static_cast<std::size_t>(k)] += o.row[static_cast<std::size_t>(k)];
    return *this;
  }
  /// (s · ∇) u = Σ_k s_k ∂_k u.
  constexpr Vec<D> along(const Vec<D>& s) const {
    Vec<D> out{};
    for (int k = 0; k < D; ++k) out += s[k] * row[static_cast<std::size_t>(k)];
    return out;
  }
  /// (∇u)ᵀ · s with (∇u)_ik = ∂u_i/∂x_k: component i is Σ_k ∂u_k/∂x_i s_k = row[i] · s.
  constexpr Vec<D> transpose_along(const Vec<D>& s) const {
    Vec<D> out{};
    for (int i = 0; i < D; ++i) out[i] = dot(row[static_cast<std::size_t>(i)], s);
    return out;
  }
  /// ∇·u = Σ_k ∂_k u_k.
  constexpr Real trace() const {
    Real t = 0;
    for (int k = 0; k < D; ++k) t += row[static_cast<std::size_t>(k)][k];
    return t;
  }
};

/// x with Σ_j t.row[k][j] x_j = b_k for every k (the rows as the rows of a matrix), or 0 where
/// that matrix is singular (|det| ≤ 1e-12).
template <int D>
inline Vec<D> solve_rows(const Tensor<D>& a, const Vec<D>& b) {
  const auto& r = a.row;
  Vec<D> x{};
  if constexpr (D == 1) {
    if (std::abs(r[0][0]) > 1e-12) x[0] = b[0] / r[0][0];
  } else if constexpr (D == 2) {
    const Real det = r[0][0] * r[1][1] - r[0][1] * r[1][0];
    if (std::abs(det) > 1e-12) {
      x[0] = (b[0] * r[1][1] - r[0][1] * b[1]) / det;
      x[1] = (r[0][0] * b[1] - b[0] * r[1][0]) / det;
    }
  } else {
    const Real c00 = r[1][1] * r[2][2] - r[1][2] * r[2][1], c01 = r[1][2] * r[2][0] - r[1][0] * r[2][2],
               c02 = r[1][0] * r[2][1] - r[1][1] * r[2][0];
    const Real det = r[0][0] * c00 + r[0][1] * c01 + r[0][2] * c02;
    if (std::abs(det) > 1e-12) {
      // Cramer's rule: x = adj(A) b / det.
      const Real c10 = r[0][2] * r[2][1] - r[0][1] * r[2][2], c11 = r[0][0] * r[2][2] - r[0][2] * r[2][0],
                 c12 = r[0][1] * r[2][0] - r[0][0] * r[2][1];
      const Real c20 = r[0][1] * r[1][2] - r[0][2] * r[1][1], c21 = r[0][2] * r[1][0] - r[0][0] * r[1][2],
                 c22 = r[0][0] * r[1][1] - r[0][1] * r[1][0];
      x[0] = (c00 * b[0] + c10 * b[1] + c20 * b[2]) / det;
      x[1] = (c01 * b[0] + c11 * b[1] + c21 * b[2]) / det;
      x[2] = (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det;
    }
  }
  return x;
}

/// (u_b − u_a) ⊗ (V ∇W) as a gradient contribution: row k = V ∂_k W (u_b − u_a).
template <int D>
SPHASE_INLINE Tensor<D> outer_gradient(const Vec<D>& du, const Vec<D>& vgrad) {
  Tensor<D> t;
  for (int k = 0; k < D; ++k) t.row[static_cast<std::size_t>(k)] = vgrad[k] * du;
  return t;
}

namespace sum {
/// Σ_b V_b (u_b − u_a) ⊗ ∇_a W_ab, row k the derivative along axis k [1/s].
struct velocity_gradient { template <int D> using type = Tensor<D>; static constexpr std::string_view name = "velocity_gradient"; };
}  // namespace sum

}  // namespace sphase
