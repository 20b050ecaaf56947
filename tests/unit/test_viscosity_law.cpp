// A viscosity that follows the temperature: the law μ(T), the viscous term with each particle's
// own μ against the phase-table term by hand, and a channel flow with a temperature gradient
// across it against the exact steady profile of d/dy(μ(y) du/dy) = −ρ g.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/kernels/kernels.hpp"
#include "sphase/physics/material/property_law_piecewise_linear.hpp"
#include "sphase/physics/viscosity/viscous_hu_adams2006.hpp"

using namespace sphase;

TEST(ViscosityLaw, PiecewiseLinearAndConstantBeyondTheEnds) {
  const Real t[] = {0, 1, 3}, mu[] = {10, 30, 20};
  const PropertyLawPiecewiseLinear law{t, mu, 3};
  EXPECT_DOUBLE_EQ(law.at(-5), 10);
  EXPECT_DOUBLE_EQ(law.at(0), 10);
  EXPECT_DOUBLE_EQ(law.at(0.25), 15);
  EXPECT_DOUBLE_EQ(law.at(1), 30);
  EXPECT_DOUBLE_EQ(law.at(2), 25);
  EXPECT_DOUBLE_EQ(law.at(3), 20);
  EXPECT_DOUBLE_EQ(law.at(7), 20);
  const Real t1[] = {0}, mu1[] = {4};
  EXPECT_DOUBLE_EQ((PropertyLawPiecewiseLinear{t1, mu1, 1}.at(123)), 4);  // a constant phase
}

TEST(ViscosityLaw, ParticleTermIsTheTableTermForTheSameViscosities) {
  // Two particles with μ_a = 1, μ_b = 3 Pa s: the pair viscosity 2·1·3/4 = 1.5 by hand, and the
  // same force as the table term whose phases carry these viscosities.
  const Vec<2> va{{1, 0}}, vb{{0, 2}};
  const Real vol_a = 0.01, vol_b = 0.012, eta2 = 1e-6;
  const PairGeometry<2> g{Vec<2>{{0.01, 0.005}}, 0.01 * 0.01 + 0.005 * 0.005, 0, -40.0};
  const ViscousHuAdams2006::ParticleTerm<2> term{eta2, 1.0};
  const auto f = term.pair({va, vol_a, 1.0}, {vb, vol_b, 3.0}, g);
  const Real r_dot_gradw = g.r2 * g.f;
  const Vec<2> by_hand = (1.5 * (vol_a * vol_a + vol_b * vol_b) * r_dot_gradw / (g.r2 + eta2)) * Vec<2>(va - vb);
  for (int d = 0; d < 2; ++d) {
    EXPECT_NEAR(f.to_a.get<sum::force>()[d], by_hand[d], 1e-15 * norm(by_hand));
    EXPECT_NEAR(f.to_b.get<sum::force>()[d], -by_hand[d], 1e-15 * norm(by_hand));
  }
  const Real mu[] = {1, 3};
  const Real pair_mu[] = {1, 1.5, 1.5, 3};
  const ViscousHuAdams2006::Term<2> table{pair_mu, mu, 2, eta2, 1.0};
  const auto ft = table.pair({va, vol_a, pair_mu, 0}, {vb, vol_b, pair_mu + 2, 1}, g);
  for (int d = 0; d < 2; ++d) EXPECT_DOUBLE_EQ(ft.to_a.get<sum::force>()[d], f.to_a.get<sum::force>()[d]);
}

namespace {

// The steady profile between plates at y = 0 and 1 driven by ρ g along x with μ(y) = 10 + 20 y:
// μ du/dy = −ρ g (y − c), u = −ρ g ∫_0^y (s − c)/μ(s) ds, c = ∫ s/μ / ∫ 1/μ (u(1) = 0),
// by Simpson's rule on 20,000 intervals (exact to ~1e-12 here).
struct SteadyProfile {
  double rho_g, c;
  static double mu(double y) { return 10 + 20 * y; }
  template <class F>
  static double simpson(F&& f, double a, double b) {
    const int n = 20000;
    const double h = (b - a) / n;
    double s = f(a) + f(b);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4 : 2) * f(a + k * h);
    return s * h / 3;
  }
  explicit SteadyProfile(double rg) : rho_g(rg) {
    c = simpson([](double s) { return s / mu(s); }, 0, 1) / simpson([](double s) { return 1 / mu(s); }, 0, 1);
  }
  double u(double y) const { return -rho_g * simpson([&](double s) { return (s - c) / mu(s); }, 0, y); }
};

}  // namespace

TEST(ViscosityLaw, ChannelFlowWithAViscosityThatFollowsTheTemperature) {
  // Plates at T = 0 (y = 0) and T = 1 (y = 1), T = y from the start (steady), μ(T) = 10 + 20 T:
  // the flow is fastest nearer the thinner fluid at the cold plate. Run to t = 0.25, 2.5 times
  // the diffusion time L²/ν of the thinnest fluid (the transient decays as e^(−π² ν t), below
  // 1e-10). Within 2 % of the peak speed at every particle (the Poiseuille validations of the
  // constant viscosity meet 1 %); the constant viscosity of the mean, 20 Pa s, misses by 19 %.
  const std::string text = R"(name = "channel_mu_of_T"
dimension = 2
[domain]
min = [0.0, 0.0]
max = [0.25, 1.0]
[domain.boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "no_slip"
y_max = "no_slip"
[domain.thermal]
y_min = { temperature = 0.0 }
y_max = { temperature = 1.0 }
[particles]
spacing = 0.025
smoothing_length_ratio = 1.5
[[phase]]
name = "oil"
density = 1.0
conductivity = 1.0
heat_capacity = 1.0
viscosity_law = { temperature = [0.0, 1.0], viscosity = [10.0, 30.0] }
[heat]
initial_temperature = "y"
[eos]
sound_speed = 10.0
[body_force]
gravity = [80.0, 0.0]
[[region]]
phase = "oil"
shape = "box"
min = [0.0, 0.0]
max = [0.25, 1.0]
[time]
end = 0.25
)";
  io::CaseDocument doc = io::CaseDocument::from_string(text, "channel.toml");
  const SimulationConfig c = io::read_case(doc);
  auto s = std::make_unique<CaseSolver<2, WendlandC2<2>>>(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  EXPECT_EQ(s->step_limit(), StepLimit::Viscous);
  // The viscous step follows the particles' largest μ/ρ0 (at the hot plate, T → 1 − dx/2).
  const double h = c.h_over_dx * c.dx;
  EXPECT_NEAR(s->dt(), c.viscous_factor * h * h / (10 + 20 * (1 - 0.5 * c.dx)), 1e-12);
  while (s->time() < c.t_end - 1e-12) {
    s->clip_dt_to(c.t_end);
    s->step();
  }
  const SteadyProfile ref(80.0);
  double umax = 0, ymax = 0;
  for (int k = 0; k <= 1000; ++k)
    if (ref.u(k / 1000.0) > umax) umax = ref.u(k / 1000.0), ymax = k / 1000.0;
  EXPECT_LT(ymax, 0.48);  // the law shifts the peak towards the cold plate
  double err = 0, err_mean = 0;
  const FluidSet<2>& f = s->fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double y = f.x[i][1];
    err = std::max(err, std::abs(f.v[i][0] - ref.u(y)));
    err_mean = std::max(err_mean, std::abs(f.v[i][0] - 80.0 * y * (1 - y) / (2 * 20.0)));
    EXPECT_NEAR(f.mu[i], 10 + 20 * f.T[i], 1e-12);
  }
  std::printf("channel with mu(T): peak %.5g at y = %.3f; largest error %.3g %% of the peak (constant mean mu: %.3g %%)\n",
              umax, ymax, 100 * err / umax, 100 * err_mean / umax);
  EXPECT_LT(err, 0.02 * umax);
  EXPECT_GT(err_mean, 0.05 * umax);  // the law matters at this tolerance
}

TEST(ConductivityLaw, SteadySlabWithAConductivityThatFollowsTheTemperature) {
  // Conduction only, walls at T = 0 (x = 0) and T = 1 (x = 1), periodic in y, k(T) = 1 + T: the steady profile
  // has ∫₀ᵀ k dT = T + T²/2 linear in x (Kirchhoff), T(x) = √(1 + 3x) − 1. From T = x, run to
  // t = 2, 2 diffusion times L²/α of the least conducting material (ρ c = 1). Within 1 % of the
  // wall difference at every particle; the linear profile of a constant k misses by 8 %.
  const std::string text = R"(name = "slab_k_of_T"
dimension = 2
[domain]
min = [0.0, 0.0]
max = [1.0, 0.25]
[domain.boundary]
x_min = "no_slip"
x_max = "no_slip"
y_min = "periodic"
y_max = "periodic"
[domain.thermal]
x_min = { temperature = 0.0 }
x_max = { temperature = 1.0 }
[particles]
spacing = 0.025
smoothing_length_ratio = 1.5
[[phase]]
name = "solid"
density = 1.0
heat_capacity = 1.0
conductivity_law = { temperature = [0.0, 1.0], conductivity = [1.0, 2.0] }
[heat]
conduction_only = true
initial_temperature = "x"
[[region]]
phase = "solid"
shape = "box"
min = [0.0, 0.0]
max = [1.0, 0.25]
[time]
end = 2.0
)";
  io::CaseDocument doc = io::CaseDocument::from_string(text, "slab.toml");
  const SimulationConfig c = io::read_case(doc);
  auto s = std::make_unique<CaseSolver<2, WendlandC2<2>>>(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  // The thermal step follows the particles' largest k/(ρ c), at the hot wall (T → 1 − dx/2).
  const double h = c.h_over_dx * c.dx;
  EXPECT_EQ(s->step_limit(), StepLimit::Thermal);
  EXPECT_NEAR(s->dt(), c.thermal_factor * h * h / (2 - 0.5 * c.dx), 1e-12);
  while (s->time() < c.t_end - 1e-12) {
    s->clip_dt_to(c.t_end);
    s->step();
  }
  double err = 0, err_linear = 0;
  const FluidSet<2>& f = s->fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.x[i][0], exact = std::sqrt(1 + 3 * x) - 1;
    err = std::max(err, std::abs(f.T[i] - exact));
    err_linear = std::max(err_linear, std::abs(x - exact));
    EXPECT_NEAR(f.conductivity[i], 1 + f.T[i], 1e-12);
  }
  std::printf("slab with k(T): largest error %.3g %% of the wall difference (a constant k: %.3g %%)\n", 100 * err,
              100 * err_linear);
  EXPECT_LT(err, 0.01);
  EXPECT_GT(err_linear, 0.05);
}
