#pragma once
// References of the phase-change validations, independent of the solver:
//  - Neumann's similarity solutions of the Stefan problem (Carslaw & Jaeger 1959, §11.2), equal
//    diffusivities α in both phases: front s = 2 λ √(α t), λ from
//      one-phase (solid at T_m):  λ e^{λ²} erf λ = St/√π,                    St = c (T_w − T_m)/L
//      two-phase (solid at T_i):  e^{−λ²}/erf λ − (St_s/St_l) e^{−λ²}/erfc λ = λ √π / St_l,
//                                 St_l = c (T_w − T_m)/L, St_s = c (T_m − T_i)/L
//                                 (and its form for a solid of its own k_s, α_s below),
//    liquid T = T_w − (T_w − T_m) erf η / erf λ, solid T = T_i + (T_m − T_i) erfc η / erfc λ,
//    η = x / (2 √(α t)); each λ by bisection.
//  - The 1-D enthalpy method by finite differences between two plates of fixed temperature
//    (the frozen-layer channel's growth): cells of width dy, explicit, ρ = c = 1, isothermal at
//    T_m = 0, H = T + L f_l, the plates as ghosts 2 T_w − T_0.
#include <algorithm>
#include <cmath>
#include <vector>

namespace sphase::validation {

/// The Stefan problem of evaporation (Welch & Wilson 2000): a wall at T_sat + ΔT under a vapour
/// film, saturated liquid above; δ = 2 β √(α_v t) with β e^{β²} erf β = St_v/√π, St_v = c_v ΔT/L,
/// the one-phase Stefan equation in the vapour.
inline double stefan_lambda_one_phase(double st);
inline double evaporation_beta(double c_v, double dT, double latent) { return stefan_lambda_one_phase(c_v * dT / latent); }

inline double stefan_lambda_one_phase(double st) {
  double lo = 1e-9, hi = 5;
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (lo + hi);
    (m * std::exp(m * m) * std::erf(m) < st / std::sqrt(M_PI) ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

/// Two-phase with the solid's own conductivity and diffusivity: k_ratio = k_s/k_l, a_ratio =
/// α_l/α_s, theta = (T_m − T_i)/(T_w − T_m); the solid's η_s = x/(2√(α_s t)) meets the front at
/// λ √a_ratio:
///   e^{−λ²}/erf λ − k_ratio √a_ratio θ e^{−λ² a_ratio}/erfc(λ √a_ratio) = λ √π / St_l,
/// solid T = T_i + (T_m − T_i) erfc(η_s)/erfc(λ √a_ratio).
inline double stefan_lambda_two_phase(double st_l, double k_ratio, double a_ratio, double theta) {
  auto g = [&](double m) {
    const double ms = m * std::sqrt(a_ratio);
    return std::exp(-m * m) / std::erf(m) - k_ratio * std::sqrt(a_ratio) * theta * std::exp(-ms * ms) / std::erfc(ms) -
           m * std::sqrt(M_PI) / st_l;
  };
  double lo = 1e-9, hi = 3;  // g falls from +∞
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (lo + hi);
    (g(m) > 0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

inline double stefan_lambda_two_phase(double st_l, double st_s) {
  auto g = [&](double m) {
    return std::exp(-m * m) / std::erf(m) - st_s / st_l * std::exp(-m * m) / std::erfc(m) - m * std::sqrt(M_PI) / st_l;
  };
  double lo = 1e-9, hi = 3;  // g falls from +∞
  for (int k = 0; k < 200; ++k) {
    const double m = 0.5 * (lo + hi);
    (g(m) > 0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

/// The solid thickness Σ f_s dy at each of `times` (increasing) of a layer of height `height`
/// between plates at t_lo (y = 0) and t_hi, started liquid at t_start: conductivity k
/// (α = k), latent heat L, `cells` cells.
inline std::vector<double> enthalpy_fd_solid_thickness(int cells, double height, double k, double latent, double t_lo, double t_hi,
                                                       double t_start, const std::vector<double>& times) {
  const double dy = height / cells, dt = 0.2 * dy * dy / k;
  std::vector<double> h(static_cast<std::size_t>(cells), t_start + latent), temp(h.size()), out;
  auto temperature = [&](double e) { return e <= 0 ? e : e >= latent ? e - latent : 0.0; };
  double t = 0;
  for (double target : times) {
    while (t < target - 1e-12) {
      const double step = std::min(dt, target - t);
      for (std::size_t j = 0; j < h.size(); ++j) temp[j] = temperature(h[j]);
      for (std::size_t j = 0; j < h.size(); ++j) {
        const double below = j == 0 ? 2 * t_lo - temp[0] : temp[j - 1];
        const double above = j + 1 == h.size() ? 2 * t_hi - temp[j] : temp[j + 1];
        h[j] += step * k * (below - 2 * temp[j] + above) / (dy * dy);
      }
      t += step;
    }
    double solid = 0;
    for (double e : h) solid += dy * (e <= 0 ? 1.0 : e >= latent ? 0.0 : 1 - e / latent);
    out.push_back(solid);
  }
  return out;
}

}  // namespace sphase::validation
