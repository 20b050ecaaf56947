// Hydrostatic initial density: a gas-over-liquid column against the hand-integrated weight of
// the half cells above each particle, and the errors for unsupported set-ups.
#include <gtest/gtest.h>

#include "sphase/cases/hydrostatic_initial_state.hpp"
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
