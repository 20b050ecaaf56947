// Hydrostatic initial density: a gas-over-liquid column against the hand-integrated weight of
// the half cells above each particle, and the errors for unsupported set-ups.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sphase/cases/hydrostatic_initial_state.hpp"
#include "sphase/cases/laplace_equilibrium_initial_state.hpp"
#include "sphase/core/error.hpp"

using namespace sphase;

namespace {

// Nearly incompressible phases (p0 = 1e9 Pa): the densities stay within 1e-6 of ρ0, so the
// hand-computed pressures with constant densities hold to that relative accuracy.
std::vector<TaitEos> two_phases() {
  const double p0 = 1e9, pb = 50;
  return {TaitEos{1000, 7, p0, pb}, TaitEos{1.2, 1.4, p0, pb}};
}

}  // namespace

TEST(HydrostaticInitialState, GasOverLiquidColumnMatchesHandIntegration) {
  const double dx = 0.1, g = 9.81, pb = 50, rl = 1000, rg = 1.2;
  // Two columns (x = 0.05, 0.15), each from the top: gas at y = 0.35, 0.25; liquid at 0.15, 0.05.
  std::vector<Vec<2>> x;
  std::vector<std::int32_t> ph;
  for (double xc : {0.05, 0.15})
    for (double y : {0.05, 0.35, 0.15, 0.25}) {  // unsorted on purpose
      x.push_back({xc, y});
      ph.push_back(y > 0.2 ? 1 : 0);
    }
  const auto eos = two_phases();
  const auto rho = cases::hydrostatic_densities<2>(x, ph, eos, {0.0, -g}, dx, pb);
  const double p_gas_top = pb + rg * g * dx / 2;
  const double p_gas_low = p_gas_top + rg * g * dx;
  const double p_liq_top = p_gas_low + (rg + rl) * g * dx / 2;
  const double p_liq_low = p_liq_top + rl * g * dx;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double y = x[i][1];
    const double expected = y > 0.3 ? p_gas_top : y > 0.2 ? p_gas_low : y > 0.1 ? p_liq_top : p_liq_low;
    const double p = eos[ph[i]].pressure(rho[i]);
    EXPECT_NEAR(p, expected, 1e-6 * expected) << "particle at y = " << y;
  }
}

TEST(HydrostaticInitialState, GravityAlongMinusXUsesXAsHeight) {
  // "Up" is +x when g points to −x: the particle at larger x carries less weight.
  const std::vector<Vec<2>> x{{0.05, 0.05}, {0.15, 0.05}};
  const std::vector<std::int32_t> ph{0, 0};
  const auto rho = cases::hydrostatic_densities<2>(x, ph, two_phases(), {-1.0, 0.0}, 0.1, 50);
  EXPECT_GT(rho[0], rho[1]);
}

TEST(HydrostaticInitialState, RejectsObliqueGravityAndCoincidentParticles) {
  const std::vector<Vec<2>> x{{0.05, 0.05}, {0.05, 0.35}};
  const std::vector<std::int32_t> ph{0, 0};
  EXPECT_THROW(cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.5, -1.0}, 0.1, 50), Error);
  EXPECT_THROW(cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.0, 0.0}, 0.1, 50), Error);
  const std::vector<Vec<2>> same{{0.05, 0.05}, {0.05, 0.05}};
  EXPECT_THROW(cases::hydrostatic_densities<2>(same, ph, two_phases(), {0.0, -1.0}, 0.1, 50), Error);
}

TEST(HydrostaticInitialState, PartBelowAGapStartsAtTheTopPressure) {
  // A column with an empty gap of two spacings: the particle below the gap carries no weight of
  // the ones above it (it has a free surface of its own).
  const double dx = 0.1, g = 1.0, pb = 50;
  const std::vector<Vec<2>> x{{0.05, 0.65}, {0.05, 0.55}, {0.05, 0.25}};
  const std::vector<std::int32_t> ph{0, 0, 0};
  const auto eos = two_phases();
  const auto rho = cases::hydrostatic_densities<2>(x, ph, eos, {0.0, -g}, dx, pb);
  const double top = pb + 1000 * g * dx / 2;
  EXPECT_NEAR(eos[0].pressure(rho[0]), top, 1e-6 * top);
  EXPECT_NEAR(eos[0].pressure(rho[1]), top + 1000 * g * dx, 1e-6 * top);
  EXPECT_NEAR(eos[0].pressure(rho[2]), top, 1e-6 * top);
}

TEST(HydrostaticInitialState, ThreeDColumnsAlongZ) {
  // Two columns at different (x, y), three liquid particles each, g along −z: every column gets
  // the same densities, increasing downwards by ρ g dx per particle.
  const double dx = 0.1, g = 9.81, pb = 50, rl = 1000;
  std::vector<Vec<3>> x;
  std::vector<std::int32_t> ph;
  for (const auto& [cx, cy] : {std::pair{0.05, 0.05}, std::pair{0.15, 0.25}})
    for (double z : {0.25, 0.05, 0.15}) {
      x.push_back({cx, cy, z});
      ph.push_back(0);
    }
  const auto eos = two_phases();
  const auto rho = cases::hydrostatic_densities<3>(x, ph, eos, {0.0, 0.0, -g}, dx, pb);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double depth = 0.3 - x[i][2];  // below the top of the column (half a spacing above the top particle)
    EXPECT_NEAR(eos[0].pressure(rho[i]), pb + rl * g * depth, 1e-6 * (pb + rl * g * depth)) << "z = " << x[i][2];
  }
}

TEST(HydrostaticInitialState, BuoyancyWeightsAndReferenceDensityScales) {
  // A uniform weight factor 0.5 is the column under g/2; a negative factor (warm fluid without
  // the weight) makes the pressure fall downwards; a scale s multiplies each density by s.
  const std::vector<Vec<2>> x{{0.05, 0.35}, {0.05, 0.25}, {0.05, 0.15}, {0.05, 0.05}};
  const std::vector<std::int32_t> ph{0, 0, 0, 0};
  const auto half = cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.0, -2.0}, 0.1, 50, {0.5, 0.5, 0.5, 0.5});
  const auto g1 = cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.0, -1.0}, 0.1, 50);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(half[i], g1[i], 1e-12 * g1[i]);
  const auto up = cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.0, -1.0}, 0.1, 50, {-1, -1, -1, -1});
  EXPECT_LT(up[3], up[2]);
  EXPECT_LT(up[2], up[0]);
  const auto scaled = cases::hydrostatic_densities<2>(x, ph, two_phases(), {0.0, -1.0}, 0.1, 50, {}, {0.9, 0.9, 0.9, 0.9});
  EXPECT_NEAR(scaled[0], 0.9 * two_phases()[0].density(50 + 0.5 * 0.1 * 1.0 * scaled[0]), 1e-6 * scaled[0]);
}

// Laplace-equilibrium start (cases/laplace_equilibrium_initial_state.hpp): hand-computed
// pressures of a bubble in a liquid under gravity, of nested bodies without gravity, and the
// bodies that are not enclosed.
namespace {

struct Lattice2 {
  std::vector<Vec<2>> x;
  std::vector<std::int32_t> phase;
};

// nx × ny sites of spacing dx from the origin; phase_at(x, y) per site (-1: empty).
template <class F>
Lattice2 lattice(int nx, int ny, double dx, F phase_at) {
  Lattice2 l;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Vec<2> p{(i + 0.5) * dx, (j + 0.5) * dx};
      const int ph = phase_at(p[0], p[1]);
      if (ph < 0) continue;
      l.x.push_back(p);
      l.phase.push_back(ph);
    }
  return l;
}

}  // namespace

TEST(LaplaceEquilibriumInitialState, BubbleInLiquidHasTheLiquidsPressureAtItsCentroidPlusTheJump) {
  const double dx = 0.05, g = 9.81, pb = 50, rl = 1000, rg = 1.2, sigma = 0.7, H = 1.0;
  // A 0.5 × 1.0 box with walls, a bubble of radius 0.12 at (0.25, 0.4).
  const auto l = lattice(10, 20, dx, [](double x, double y) { return std::hypot(x - 0.25, y - 0.4) < 0.12 ? 1 : 0; });
  const auto eos = two_phases();
  std::vector<cases::EnclosedBody> bodies;
  const auto rho = cases::laplace_equilibrium_densities<2>(
      l.x, l.phase, eos, {0.0, -g}, dx, pb, {0.0, 0.0}, {0.5, H}, {false, false},
      [&](std::int32_t a, std::int32_t b) { return (a == 0 && b == 1) || (a == 1 && b == 0) ? sigma : 0.0; }, &bodies);
  ASSERT_EQ(bodies.size(), 1u);
  std::size_t n_gas = 0;
  double y_c = 0;
  for (std::size_t i = 0; i < l.x.size(); ++i)
    if (l.phase[i] == 1) { ++n_gas; y_c += l.x[i][1]; }
  y_c /= static_cast<double>(n_gas);
  const double radius = std::sqrt(static_cast<double>(n_gas) * dx * dx / std::numbers::pi);
  const double p_centre = pb + rl * g * (H - y_c) + sigma / radius;  // the liquid's pressure is linear in y
  EXPECT_EQ(bodies[0].particles, n_gas);
  EXPECT_NEAR(bodies[0].radius, radius, 1e-12);
  EXPECT_NEAR(bodies[0].laplace_jump, sigma / radius, 1e-12);
  EXPECT_NEAR(bodies[0].pressure, p_centre, 1e-6 * p_centre);
  for (std::size_t i = 0; i < l.x.size(); ++i) {
    const double y = l.x[i][1];
    // The liquid below the bubble carries the full column: no lateral jump.
    const double expected = l.phase[i] == 0 ? pb + rl * g * (H - y) : p_centre + rg * g * (y_c - y);
    EXPECT_NEAR(eos[l.phase[i]].pressure(rho[i]), expected, 1e-6 * expected) << "particle at " << l.x[i][0] << ", " << y;
  }
}

TEST(LaplaceEquilibriumInitialState, NestedBodiesWithoutGravityAddTheirJumps) {
  // Periodic 1 × 1: a gas bubble (phase 1, R ~ 0.3) holding a liquid drop (phase 2, R ~ 0.1),
  // in a liquid (phase 0); σ 1 for 0-1, 2 for 1-2.
  const double dx = 0.02, pb = 50;
  const auto l = lattice(50, 50, dx, [](double x, double y) {
    const double r = std::hypot(x - 0.5, y - 0.5);
    return r < 0.1 ? 2 : r < 0.3 ? 1 : 0;
  });
  const double p0 = 1e9;
  const std::vector<TaitEos> eos{TaitEos{1000, 7, p0, pb}, TaitEos{1.2, 1.4, p0, pb}, TaitEos{800, 7, p0, pb}};
  std::vector<cases::EnclosedBody> bodies;
  const auto rho = cases::laplace_equilibrium_densities<2>(
      l.x, l.phase, eos, {0.0, 0.0}, dx, pb, {0.0, 0.0}, {1.0, 1.0}, {true, true},
      [](std::int32_t a, std::int32_t b) { return a + b == 1 ? 1.0 : a + b == 3 ? 2.0 : 0.0; }, &bodies);
  ASSERT_EQ(bodies.size(), 2u);
  std::size_t n1 = 0, n2 = 0;
  for (auto ph : l.phase) {
    if (ph == 1) ++n1;
    if (ph == 2) ++n2;
  }
  // The bubble's volume is its own sites only (the drop's are another body).
  const double r1 = std::sqrt(static_cast<double>(n1) * dx * dx / std::numbers::pi);
  const double r2 = std::sqrt(static_cast<double>(n2) * dx * dx / std::numbers::pi);
  const double p1 = pb + 1.0 / r1, p2 = p1 + 2.0 / r2;
  for (std::size_t i = 0; i < l.x.size(); ++i) {
    const double expected = l.phase[i] == 0 ? pb : l.phase[i] == 1 ? p1 : p2;
    EXPECT_NEAR(eos[l.phase[i]].pressure(rho[i]), expected, 1e-9 * p0) << "phase " << l.phase[i];
  }
}

TEST(LaplaceEquilibriumInitialState, LayersStripesAndBodiesOnAWallOrFreeSurfaceAreNotEnclosed) {
  const double dx = 0.1, g = 9.81, pb = 50;
  const auto eos = two_phases();
  auto none = [](std::int32_t, std::int32_t) { return 1.0; };
  // Gas over liquid in a box with walls: the column integral exactly.
  {
    const auto l = lattice(4, 8, dx, [](double, double y) { return y > 0.5 ? 1 : 0; });
    std::vector<cases::EnclosedBody> bodies;
    const auto rho = cases::laplace_equilibrium_densities<2>(l.x, l.phase, eos, {0.0, -g}, dx, pb, {0.0, 0.0}, {0.4, 0.8},
                                                             {false, false}, none, &bodies);
    EXPECT_TRUE(bodies.empty());
    const auto ref = cases::hydrostatic_densities<2>(l.x, l.phase, eos, {0.0, -g}, dx, pb);
    for (std::size_t i = 0; i < rho.size(); ++i) EXPECT_DOUBLE_EQ(rho[i], ref[i]);
  }
  // A stripe across a periodic box (it spans the periodic axis x), and a bubble on the bottom wall.
  {
    const auto l = lattice(6, 6, dx, [](double, double y) { return y > 0.2 && y < 0.4 ? 1 : 0; });
    std::vector<cases::EnclosedBody> bodies;
    cases::laplace_equilibrium_densities<2>(l.x, l.phase, eos, {0.0, 0.0}, dx, pb, {0.0, 0.0}, {0.6, 0.6}, {true, true}, none, &bodies);
    EXPECT_TRUE(bodies.empty());
    const auto w = lattice(6, 6, dx, [](double x, double y) { return std::hypot(x - 0.3, y) < 0.2 ? 1 : 0; });
    cases::laplace_equilibrium_densities<2>(w.x, w.phase, eos, {0.0, -g}, dx, pb, {0.0, 0.0}, {0.6, 0.6}, {false, false}, none, &bodies);
    EXPECT_TRUE(bodies.empty());
  }
  // A drop whose top is an empty site (a free surface) is open too.
  {
    const auto l = lattice(6, 6, dx, [](double x, double y) { return y > 0.5 ? -1 : std::hypot(x - 0.3, y - 0.35) < 0.15 ? 1 : 0; });
    std::vector<cases::EnclosedBody> bodies;
    cases::laplace_equilibrium_densities<2>(l.x, l.phase, eos, {0.0, -g}, dx, pb, {0.0, 0.0}, {0.6, 0.6}, {false, false}, none, &bodies);
    EXPECT_TRUE(bodies.empty());
  }
}
