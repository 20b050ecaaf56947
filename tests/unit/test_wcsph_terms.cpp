// Hu & Adams multiphase WCSPH terms on hand-placed particles against hand-computed values, and
// conservation of linear momentum by the pair terms.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "sphase/engine/solver.hpp"
#include "sphase/cases/lattice_fill.hpp"
#include "sphase/kernels/kernels.hpp"
#include "wcsph_test_support.hpp"

using namespace sphase;
using namespace sphase::test_support;

namespace {

// 20 × 20 lattice of spacing dx, each point jittered by up to `jitter` dx, phase by `phase_of(i, j)`.
template <class PhaseOf>
cases::FluidLattice<2> jittered_lattice(double dx, double jitter, std::mt19937& rng, PhaseOf phase_of) {
  std::uniform_real_distribution<double> u(-1, 1);
  cases::FluidLattice<2> fl;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      fl.x.push_back(Vec<2>{{(i + 0.5 + jitter * u(rng)) * dx, (j + 0.5 + jitter * u(rng)) * dx}});
      fl.phase.push_back(phase_of(i, j));
    }
  return fl;
}

}  // namespace

TEST(TaitEos, PressureDensityRoundTripAndSoundSpeed) {
  const TaitEos e{1000, 7, 1000 * 20.0 * 20.0 / 7, 100};
  EXPECT_NEAR(e.pressure(1000), 100, 1e-9);
  EXPECT_NEAR(e.pressure(1010), 1000 * 400.0 / 7 * (std::pow(1.01, 7) - 1) + 100, 1e-7);
  EXPECT_NEAR(e.density(e.pressure(1003.7)), 1003.7, 1e-9);
  EXPECT_NEAR(e.sound_speed(), 20, 1e-12);
  // A gas sharing p0 at density ratio 1000 has the larger sound speed: √(1.4 p0 / 1).
  const TaitEos gas{1, 1.4, e.p0, 100};
  EXPECT_NEAR(gas.sound_speed(), std::sqrt(1.4 * e.p0), 1e-9);
}

TEST(PressureHuAdams2006, PairForceByHand) {
  const double h = 0.1;
  const Vec<2> r{{0.06, 0.08}};  // |r| = 0.1
  const Vec<2> grad = r * (dw2(0.1, h) / 0.1);
  const Vec<2> f = PressureHuAdams2006::pair_force(2.0, 0.5, 3.0, 0.25, grad);
  const double coef = -(2.0 * 0.25 + 3.0 * 0.0625);
  EXPECT_NEAR(f[0], coef * grad[0], 1e-12);
  EXPECT_NEAR(f[1], coef * grad[1], 1e-12);
  // Repulsive for positive pressures: the force on a points along r_ab (away from b).
  EXPECT_GT(dot(f, r), 0);
}

TEST(PressureDifferenceMonaghan1992, PairForceByHand) {
  const double h = 0.1;
  const Vec<2> r{{0.06, 0.08}};
  const Vec<2> grad = r * (dw2(0.1, h) / 0.1);
  const Vec<2> f = PressureDifferenceMonaghan1992::pair_force(2.0, 0.5, 3.0, 0.25, grad);
  const double coef = -0.5 * (0.25 + 0.0625) * (3.0 - 2.0);
  EXPECT_NEAR(f[0], coef * grad[0], 1e-12);
  EXPECT_NEAR(f[1], coef * grad[1], 1e-12);
  // The higher pressure at b pushes a away from b (along r_ab), as the symmetric form does.
  EXPECT_GT(dot(f, r), 0);
  // A uniform pressure exerts no force, whatever the pair.
  const Vec<2> f0 = PressureDifferenceMonaghan1992::pair_force(7.0, 0.5, 7.0, 0.25, grad);
  EXPECT_EQ(f0[0], 0.0);
  EXPECT_EQ(f0[1], 0.0);
}

TEST(PressureDifferenceMonaghan1992, LinearPressureOnALatticeGivesItsGradient) {
  // p = p0 + G·x on a square lattice (V = dx², h = 1.5 dx): the centre particle's force is
  // m a = V² Σ (G·r_ab) r_ab (dW/dr)/r = −V (Σ_lattice dx² x² (dW/dr)/r) G, the lattice's
  // gradient sum 0.9974 (the same as the Laplacian's) times −V G, so a = −0.9974 G/ρ. 0.5 %.
  const double dx = 0.05, h = 1.5 * dx, V = dx * dx, rho = 1000;
  const Vec<2> G{{3.0, -5.0}};
  const double p0 = 1e4;
  Vec<2> force{};
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      if (i == 0 && j == 0) continue;
      const Vec<2> rab{{-i * dx, -j * dx}};  // r_a − r_b, a at the origin
      const double r = norm(rab);
      const Vec<2> grad = rab * (dw2(r, h) / r);
      const double pb = p0 + G[0] * i * dx + G[1] * j * dx;
      force += PressureDifferenceMonaghan1992::pair_force(p0, V, pb, V, grad);
    }
  const Vec<2> a = force / (rho * V);
  EXPECT_NEAR(a[0] / (-G[0] / rho), 1.0, 5e-3);
  EXPECT_NEAR(a[1] / (-G[1] / rho), 1.0, 5e-3);
}

TEST(CaseSolver, DifferencePressureTermIgnoresThePressureLevel) {
  // A 15 × 15 lattice of water with every particle moved at random by up to 0.2 dx, no walls:
  // raising the background pressure from 500 to 50500 Pa adds the same 5e4 Pa to every
  // particle's pressure. With the difference form the centre particle's acceleration does not
  // change (to round-off); with the symmetric Hu & Adams form it changes by
  // −Δp Σ_b (V_a² + V_b²) ∇_a W_ab / m_a, which vanishes on a lattice but not here: on an
  // arrangement deformed by less than a spacing the pressure level acts as a stiffness.
  const double dx = 0.05;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.2 * dx, 0.2 * dx);
  cases::FluidLattice<2> fl;
  const int m = 15, mid = 7;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      fl.x.push_back(Vec<2>{{0.15 + i * dx + u(rng), 0.15 + j * dx + u(rng)}});
      fl.phase.push_back(0);
    }
  auto centre_acceleration = [&](PressureTerm term, double p_bg) {
    SimulationConfig c = two_phase_open_box(dx);
    c.phases.resize(1);
    c.phases[0].viscosity = 0;
    c.pressure_term = term;
    c.background_pressure = p_bg;
    CaseSolver<2, WendlandC2<2>> s(c, fl, {});
    s.evaluate();
    const auto& f = s.fluid();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.id[i] == mid * m + mid) return f.a[i];
    return Vec<2>{};
  };
  const Vec<2> d0 = centre_acceleration(PressureTerm::Difference, 500), d1 = centre_acceleration(PressureTerm::Difference, 50500);
  const Vec<2> s0 = centre_acceleration(PressureTerm::HuAdams2006, 500), s1 = centre_acceleration(PressureTerm::HuAdams2006, 50500);
  const double scale = 5e4 / (1000 * dx);  // Δp/(ρ dx): the acceleration of that pressure over one spacing
  EXPECT_GT(norm(d0), 0.0);  // the jittered density still makes a pressure gradient
  EXPECT_LT(norm(d1 - d0), 1e-9 * scale);
  EXPECT_GT(norm(s1 - s0), 1e-3 * scale);
}

TEST(PressureDensityWeightedAdami2012, DifferenceFormByHand) {
  const double h = 0.1;
  const Vec<2> r{{0.06, 0.08}};
  const Vec<2> grad = r * (dw2(0.1, h) / 0.1);
  // A gas particle a (ρ 1.2, p 2) next to a liquid particle b (ρ 1000, p 3): the symmetric form
  // takes p̃ = (ρ_b p_a + ρ_a p_b)/(ρ_a + ρ_b); the difference form p̃ − p_a = ρ_a (p_b − p_a)/(ρ_a + ρ_b).
  const double pa = 2, ra = 1.2, va = 0.5, pb = 3, rb = 1000, vb = 0.25;
  const double s = va * va + vb * vb;
  const Vec<2> sym = PressureDensityWeightedAdami2012::pair_force(pa, ra, va, pb, rb, vb, grad);
  EXPECT_NEAR(sym[0], -s * (rb * pa + ra * pb) / (ra + rb) * grad[0], 1e-12);
  const Vec<2> dif = PressureDensityWeightedAdami2012::difference_force(pa, ra, va, pb, rb, vb, grad);
  EXPECT_NEAR(dif[0], -s * ra * (pb - pa) / (ra + rb) * grad[0], 1e-15);
  EXPECT_NEAR(dif[1], -s * ra * (pb - pa) / (ra + rb) * grad[1], 1e-15);
  // The gas particle hardly feels the liquid's higher pressure (weight ρ_a/(ρ_a + ρ_b) = 0.0012);
  // the liquid particle (b seen from b) takes the difference with weight ρ_b/(ρ_a + ρ_b).
  const Vec<2> dif_b = PressureDensityWeightedAdami2012::difference_force(pb, rb, vb, pa, ra, va, Vec<2>(-grad));
  EXPECT_NEAR(dif_b[0], s * rb * (pa - pb) / (ra + rb) * grad[0], 1e-12);
  // Within one phase (equal densities) it is the single-phase difference form of Monaghan (1992).
  const Vec<2> one = PressureDensityWeightedAdami2012::difference_force(pa, 1000.0, va, pb, 1000.0, vb, grad);
  const Vec<2> mon = PressureDifferenceMonaghan1992::pair_force(pa, va, pb, vb, grad);
  EXPECT_NEAR(one[0], mon[0], 1e-15);
  EXPECT_NEAR(one[1], mon[1], 1e-15);
  // It is the symmetric form less p_a (V_a² + V_b²) ∇W.
  const Vec<2> level = -(s * pa) * grad;
  EXPECT_NEAR(dif[0], sym[0] - level[0], 1e-12);
  // A uniform pressure exerts no force across the interface either.
  const Vec<2> u = PressureDensityWeightedAdami2012::difference_force(7.0, ra, va, 7.0, rb, vb, grad);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 0.0);
}

TEST(CaseSolver, MultiphaseDifferenceTermIgnoresThePressureLevel) {
  // A jittered 20 × 20 arrangement, water in the left half and air (density ratio 833) in the
  // right: raising the background pressure by 5e4 Pa leaves every particle's acceleration
  // unchanged with the multiphase difference form (pressure_term = "difference" with two
  // phases), and changes it with the density-weighted symmetric form.
  const double dx = 0.05;
  std::mt19937 rng(5);
  const auto fl = jittered_lattice(dx, 0.2, rng, [](int i, int) { return i < 10 ? 0 : 1; });
  auto accelerations = [&](PressureTerm term, double p_bg) {
    SimulationConfig c = two_phase_open_box(dx);
    c.phases[0].viscosity = c.phases[1].viscosity = 0;
    c.pressure_term = term;
    c.background_pressure = p_bg;
    CaseSolver<2, WendlandC2<2>> s(c, fl, {});
    s.evaluate();
    std::vector<Vec<2>> a(fl.x.size());
    const auto& f = s.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) a[static_cast<std::size_t>(f.id[i])] = f.a[i];
    return a;
  };
  const auto d0 = accelerations(PressureTerm::Difference, 500), d1 = accelerations(PressureTerm::Difference, 50500);
  const auto w0 = accelerations(PressureTerm::DensityWeighted, 500), w1 = accelerations(PressureTerm::DensityWeighted, 50500);
  const double scale = 5e4 / (1.2 * dx);  // Δp/(ρ_air dx)
  double dmax = 0, wmax = 0, amax = 0;
  for (std::size_t i = 0; i < d0.size(); ++i) {
    dmax = std::max(dmax, norm(Vec<2>(d1[i] - d0[i])));
    wmax = std::max(wmax, norm(Vec<2>(w1[i] - w0[i])));
    amax = std::max(amax, norm(d0[i]));
  }
  EXPECT_GT(amax, 0.0);
  EXPECT_LT(dmax, 1e-9 * scale);
  EXPECT_GT(wmax, 1e-3 * scale);
}

TEST(ViscousHuAdams2006, PairForceByHand) {
  const double h = 0.1, r = 0.1, eta2 = 1e-4 * h * h;
  const double mu = ViscousHuAdams2006::pair_viscosity(1e-3, 1.8e-5);
  EXPECT_NEAR(mu, 2 * 1e-3 * 1.8e-5 / (1e-3 + 1.8e-5), 1e-18);
  const Vec<2> u{{1.0, -2.0}};
  const Vec<2> f = ViscousHuAdams2006::pair_force(mu, 0.01, 0.02, r * dw2(r, h), r * r, eta2, u);
  const double coef = mu * (1e-4 + 4e-4) * r * dw2(r, h) / (r * r + eta2);
  EXPECT_NEAR(f[0], coef * 1.0, 1e-15);
  EXPECT_NEAR(f[1], coef * -2.0, 1e-15);
  EXPECT_LT(dot(f, u), 0);  // opposes the relative velocity
}

TEST(WallAdami2012, PressureIncludesBodyForce) {
  // Wall particle at the origin, two fluid particles above it in a column under gravity.
  WallAdami2012<2>::Accumulator acc;
  const double h = 0.1;
  const Vec<2> xw{{0, 0}}, x1{{0, 0.05}}, x2{{0.03, 0.1}};
  acc.add(w2(norm(xw - x1), h), 100.0, 1000.0, xw - x1, Vec<2>{{1, 0}});
  acc.add(w2(norm(xw - x2), h), 50.0, 1001.0, xw - x2, Vec<2>{{3, 0}});
  const Vec<2> g{{0, -9.81}};
  const double W1 = w2(norm(xw - x1), h), W2 = w2(norm(xw - x2), h);
  const double expect = (100 * W1 + 50 * W2 + 9.81 * (1000 * 0.05 * W1 + 1001 * 0.1 * W2)) / (W1 + W2);
  EXPECT_NEAR(WallAdami2012<2>::pressure(acc, g, 0.0), expect, 1e-9);
  const Vec<2> ghost = WallAdami2012<2>::ghost_velocity(acc, Vec<2>{});
  EXPECT_NEAR(ghost[0], -(1 * W1 + 3 * W2) / (W1 + W2), 1e-12);
}

TEST(CaseSolver, TwoParticlesByHand) {
  // Two water particles 0.8 dx apart along a diagonal, with velocities; number-density summation.
  const double dx = 0.1;
  SimulationConfig c = two_phase_open_box(dx);
  const double h = 1.5 * dx;
  cases::FluidLattice<2> fl;
  fl.x = {Vec<2>{{0.5, 0.5}}, Vec<2>{{0.5 + 0.048, 0.5 + 0.064}}};
  fl.phase = {0, 0};
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  auto& f = s.fluid();
  // Hand computation.
  const double r = 0.08;
  // Mass m = ρ0 / σ_lattice (undisturbed lattice at the reference density).
  double sigma_lattice = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) sigma_lattice += w2(dx * std::hypot(i, j), h);
  const double m = 1000 / sigma_lattice;
  const double sigma = w2(0, h) + w2(r, h);
  const double rho = m * sigma, V = 1 / sigma;
  const double p0 = 1000 * 400.0 / 7;
  const double p = p0 * (std::pow(rho / 1000, 7) - 1) + 500;
  const int a = f.id[0] == 0 ? 0 : 1, b = 1 - a;
  EXPECT_NEAR(f.mass[a], m, 1e-12 * m);
  EXPECT_NEAR(f.rho[a], rho, 1e-9 * rho);
  EXPECT_NEAR(f.p[a], p, 1e-9 * std::abs(p));
  // Accelerations at rest: pressure only. r_ab = x_a − x_b points from b to a.
  const Vec<2> rab = f.x[a] - f.x[b];
  const Vec<2> grad = rab * (dw2(r, h) / r);
  const Vec<2> acc = -(2 * p * V * V) / m * grad;
  EXPECT_NEAR(f.a[a][0], acc[0], 1e-9 * norm(acc));
  EXPECT_NEAR(f.a[a][1], acc[1], 1e-9 * norm(acc));
  EXPECT_NEAR(f.a[b][0], -acc[0], 1e-9 * norm(acc));
  // Now give a a velocity and re-evaluate: the viscous term adds by hand, with the fluid
  // volumes times the lattice sum s0 = σ_lattice dx² (physics/viscosity/viscous_hu_adams2006.hpp).
  const Vec<2> a_rest = f.a[a];
  f.v[a] = Vec<2>{{0.3, -0.1}};
  s.evaluate();
  const double eta2 = 1e-4 * h * h;
  const double sV = sigma_lattice * dx * dx * V;
  const Vec<2> visc = (1e-3 * 2 * sV * sV * r * dw2(r, h) / (r * r + eta2)) / m * f.v[a];
  EXPECT_NEAR(f.a[a][0], acc[0] + visc[0], 1e-9 * norm(acc));
  EXPECT_NEAR(f.a[a][1], acc[1] + visc[1], 1e-9 * norm(acc));
  EXPECT_NEAR(f.a[a][0] - a_rest[0], visc[0], 1e-6 * norm(visc));
  EXPECT_NEAR(f.a[a][1] - a_rest[1], visc[1], 1e-6 * norm(visc));
}

TEST(CaseSolver, ViscousTermGivesTheViscosityOnALattice) {
  // A 15 × 15 lattice of water (h = 1.5 dx, no walls, no gravity) sheared by u_x = U (y − y_c)²:
  // ν ∇²u_x = 2 ν U exactly, and the centre particle's neighbours all have full supports, so
  // its pressure force cancels. The pairwise (Brookshaw) Laplacian of a quadratic has no
  // truncation error, only the lattice sum's: with the fluid volumes normalised to dx² it gives
  // s0 · Σ_lattice dx² r² (dW/dr)/r / 2 = 1.0051 × 0.9974 = 1.0025 of ν; without, 0.9974/1.0051
  // = 0.9923 (the 1 % Poiseuille overshoot). Tolerance 0.5 %.
  const double dx = 0.05;
  SimulationConfig c = two_phase_open_box(dx);
  cases::FluidLattice<2> fl;
  const int m = 15, mid = 7;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      fl.x.push_back(Vec<2>{{0.15 + i * dx, 0.15 + j * dx}});
      fl.phase.push_back(0);
    }
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  auto& f = s.fluid();
  const double yc = 0.15 + mid * dx, U = 3.0;
  std::size_t centre = f.size();
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.v[i] = Vec<2>{{U * (f.x[i][1] - yc) * (f.x[i][1] - yc), 0.0}};
    if (f.id[i] == mid * m + mid) centre = i;
  }
  ASSERT_LT(centre, f.size());
  s.evaluate();
  const double nu = 1e-3 / 1000;
  EXPECT_NEAR(f.a[centre][0] / (2 * nu * U), 1.0, 5e-3);
  EXPECT_NEAR(f.a[centre][1], 0.0, 1e-3 * 2 * nu * U);
}

TEST(CaseSolver, ContinuityRateByHand) {
  const double dx = 0.1;
  SimulationConfig c = two_phase_open_box(dx);
  c.density = DensityMethod::Continuity;
  const double h = 1.5 * dx;
  cases::FluidLattice<2> fl;
  fl.x = {Vec<2>{{0.5, 0.5}}, Vec<2>{{0.59, 0.5}}};
  fl.phase = {0, 0};
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  auto& f = s.fluid();
  const int a = f.id[0] == 0 ? 0 : 1, b = 1 - a;
  f.v[a] = Vec<2>{{0.2, 0.05}};
  s.compute_density_rate();
  // dρ_a/dt = ρ_a u_ab·∇_a W_ab V_b with V_b = dx² (continuity: m = ρ0 dx², ρ = ρ0).
  const Vec<2> rab = f.x[a] - f.x[b];
  const double r = norm(rab);
  const double expect = 1000 * dot(f.v[a], rab * (dw2(r, h) / r)) * dx * dx;
  EXPECT_NEAR(f.drho[a], expect, 1e-12 * std::abs(expect));
  EXPECT_NEAR(f.drho[b], expect, 1e-12 * std::abs(expect));  // same ρ and V: symmetric
}

TEST(CaseSolver, PairTermsConserveLinearMomentum) {
  // Random two-phase cloud in a fully periodic box: Σ m_a a_a = 0 to round-off.
  const double dx = 0.05;
  SimulationConfig c = two_phase_open_box(dx);
  for (auto& b : c.boundary) b = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto fl = jittered_lattice(dx, 0.2, rng, [](int, int j) { return j < 10 ? 0 : 1; });
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  auto& f = s.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) f.v[i] = Vec<2>{{u(rng), u(rng)}};
  s.evaluate();
  Vec<2> total{};
  double scale = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    total += f.mass[i] * f.a[i];
    scale += f.mass[i] * norm(f.a[i]);
  }
  ASSERT_GT(scale, 0);
  EXPECT_LT(std::abs(total[0]), 1e-13 * scale);
  EXPECT_LT(std::abs(total[1]), 1e-13 * scale);
}

TEST(CaseSolver, UndisturbedLatticeHasReferenceDensity) {
  SimulationConfig c = two_phase_open_box(0.05);
  for (auto& b : c.boundary) b = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  RegionConfig all;
  all.shape = RegionConfig::Shape::Box;
  all.min = {0, 0};
  all.max = {1, 1};
  all.phase = 1;
  c.regions = {all};
  CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  for (std::size_t i = 0; i < s.fluid().size(); ++i) {
    EXPECT_NEAR(s.fluid().rho[i], 1.2, 1e-12);
    // One pair contributes ~3e3 m/s² here (background pressure 500 Pa); the lattice sum cancels
    // it to round-off.
    EXPECT_NEAR(s.fluid().a[i][0], 0.0, 1e-7);
    EXPECT_NEAR(s.fluid().a[i][1], 0.0, 1e-7);
  }
}

TEST(CaseSolver, VerletSkinGivesTheSameMotionAsRebuildingEveryStep) {
  // Moving two-phase cloud in a periodic box, no walls: 300 steps with a skin of 0.3
  // support (lists reused between rebuilds) against skin 0 (rebuilt every step).
  const double dx = 0.05;
  SimulationConfig c = two_phase_open_box(dx);
  for (auto& b : c.boundary) b = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto fl = jittered_lattice(dx, 0.1, rng, [](int i, int j) { return (i + j) % 3 == 0 ? 1 : 0; });
  std::vector<Vec<2>> v0(fl.x.size());
  for (auto& v : v0) v = Vec<2>{{2 * u(rng), 2 * u(rng)}};
  auto run = [&](double skin) {
    SimulationConfig cs = c;
    cs.neighbor_skin = skin;
    auto s = std::make_unique<CaseSolver<2, WendlandC2<2>>>(cs, fl, cases::WallLattice<2>{});
    for (std::size_t i = 0; i < s->fluid().size(); ++i) s->fluid().v[i] = v0[static_cast<std::size_t>(s->fluid().id[i])];
    s->evaluate();
    for (int k = 0; k < 300; ++k) s->step();
    return s;
  };
  const auto a = run(0.3), b = run(0.0);
  EXPECT_GT(a->list_builds(), 1);                  // lists were rebuilt during the run
  EXPECT_LT(a->list_builds(), b->list_builds());  // and reused in between
  std::vector<Vec<2>> xa(a->fluid().size()), xb(b->fluid().size());
  for (std::size_t i = 0; i < xa.size(); ++i) xa[static_cast<std::size_t>(a->fluid().id[i])] = a->fluid().x[i];
  for (std::size_t i = 0; i < xb.size(); ++i) xb[static_cast<std::size_t>(b->fluid().id[i])] = b->fluid().x[i];
  for (std::size_t i = 0; i < xa.size(); ++i) {
    EXPECT_NEAR(xa[i][0], xb[i][0], 1e-9);
    EXPECT_NEAR(xa[i][1], xb[i][1], 1e-9);
  }
}

namespace {

// Straightforward O(N²) gathers of the solver's state after evaluate(): density (summation),
// volume and pressure, the wall pressures and ghost velocities, and the accelerations. The
// solver's passes (half lists, per-thread accumulators, kept pairs, wall pass from the fluid
// side) must reproduce them to round-off.
template <int D>
void check_against_brute_force(DensityMethod density, PressureTerm pressure, int threads) {
  // 2-D: 20 × 20 particles, periodic in x, a no-slip floor and a free-slip lid. 3-D: 10³
  // particles, periodic in x and z.
  const double dx = D == 2 ? 0.05 : 0.1;
  SimulationConfig c = two_phase_open_box(dx);
  c.dim = D;
  c.domain_min.assign(D, 0.0);
  c.domain_max.assign(D, 1.0);
  c.boundary[0] = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  c.boundary[1] = {BoundaryKind::NoSlip, BoundaryKind::FreeSlip};
  if (D == 3) c.boundary[2] = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  c.gravity = D == 2 ? std::vector<double>{0.3, -1.0} : std::vector<double>{0.3, -1.0, 0.2};
  c.density = density;
  c.pressure_term = pressure;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  cases::FluidLattice<D> fl;
  const int m = D == 2 ? 20 : 10;
  for (int l = 0; l < (D == 2 ? 1 : m); ++l)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        Vec<D> x{};
        x[0] = (i + 0.5 + 0.15 * u(rng)) * dx;
        x[1] = (j + 0.5 + 0.15 * u(rng)) * dx;
        if constexpr (D == 3) x[2] = (l + 0.5 + 0.15 * u(rng)) * dx;
        fl.x.push_back(x);
        fl.phase.push_back((i * 7 + j * 3 + l) % 5 == 0 ? 1 : 0);
      }
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  CaseSolver<D, WendlandC2<D>> s(c, fl, cases::fill_walls<D>(c));
  auto& f = s.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (int d = 0; d < D; ++d) f.v[i][d] = u(rng);
    if (density == DensityMethod::Continuity) f.rho[i] *= 1 + 0.01 * u(rng);
  }
  s.evaluate();
  omp_set_num_threads(saved);

  const auto& k = s.kernel();
  const auto& w = s.walls();
  const auto& eos = s.eos();
  const Real support = k.support();
  const std::size_t n = f.size(), nw = w.size(), nph = c.phases.size();
  auto sep = [&](const Vec<D>& a, const Vec<D>& b) { return s.box().min_image(Vec<D>(a - b)); };
  // Density, volume, pressure.
  std::vector<double> rho(n), vol(n), p(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (density == DensityMethod::Summation) {
      double sigma = 0;
      for (std::size_t j = 0; j < n; ++j) sigma += k.value(norm(sep(f.x[i], f.x[j])));
      for (std::size_t b = 0; b < nw; ++b) sigma += k.value(norm(sep(f.x[i], w.x[b])));
      rho[i] = f.mass[i] * sigma;
      vol[i] = 1 / sigma;
    } else {
      rho[i] = f.rho[i];
      vol[i] = f.mass[i] / f.rho[i];
    }
    p[i] = eos[f.phase[i]].pressure(rho[i]);
    EXPECT_NEAR(f.rho[i], rho[i], 1e-12 * rho[i]);
    EXPECT_NEAR(f.vol[i], vol[i], 1e-12 * vol[i]);
  }
  // Walls: all phases and per phase.
  Vec<D> g{};
  for (int d = 0; d < D; ++d) g[d] = c.gravity[d];
  std::vector<double> pw(nw), pw_phase(nw * nph);
  std::vector<Vec<D>> ghost(nw);
  double p_scale = 0;
  for (std::size_t b = 0; b < nw; ++b) {
    typename WallAdami2012<D>::Accumulator all;
    std::vector<typename WallAdami2012<D>::Accumulator> by_phase(nph);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<D> r = sep(w.x[b], f.x[i]);
      if (norm(r) >= support) continue;
      const double wgt = k.value(norm(r));
      all.add(wgt, p[i], rho[i], r, f.v[i]);
      by_phase[f.phase[i]].add(wgt, p[i], rho[i], r, f.v[i]);
    }
    pw[b] = WallAdami2012<D>::pressure(all, g, c.background_pressure);
    for (std::size_t q = 0; q < nph; ++q) pw_phase[b * nph + q] = WallAdami2012<D>::pressure(by_phase[q], g, pw[b]);
    ghost[b] = w.no_slip[b] ? WallAdami2012<D>::ghost_velocity(all, w.v_wall[b]) : w.v_wall[b];
    p_scale = std::max(p_scale, std::abs(pw[b]));
  }
  for (std::size_t b = 0; b < nw; ++b) {
    EXPECT_NEAR(w.p[b], pw[b], 1e-12 * p_scale) << "wall " << b;
    for (int d = 0; d < D; ++d) EXPECT_NEAR(w.v_ghost[b][d], ghost[b][d], 1e-12);
  }
  // Accelerations.
  const double eta2 = 1e-4 * k.h * k.h;
  // The viscous term takes the fluid volumes times the lattice kernel sum s0 (its header).
  const double s0 = lattice_kernel_sum<D>(k, c.dx);
  double a_scale = 0;
  std::vector<Vec<D>> acc(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> force{};
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<D> r = sep(f.x[i], f.x[j]);
      const double rr = norm(r);
      if (j == i || rr >= support) continue;
      const Vec<D> grad = r * k.derivative_over_r(rr);
      force += pressure == PressureTerm::DensityWeighted
                   ? PressureDensityWeightedAdami2012::pair_force(p[i], rho[i], vol[i], p[j], rho[j], vol[j], grad)
                   : PressureHuAdams2006::pair_force(p[i], vol[i], p[j], vol[j], grad);
      const double mu = ViscousHuAdams2006::pair_viscosity(c.phases[f.phase[i]].viscosity, c.phases[f.phase[j]].viscosity);
      force += ViscousHuAdams2006::pair_force(mu, s0 * vol[i], s0 * vol[j], rr * rr * k.derivative_over_r(rr), rr * rr, eta2,
                                              Vec<D>(f.v[i] - f.v[j]));
    }
    for (std::size_t b = 0; b < nw; ++b) {
      const Vec<D> r = sep(f.x[i], w.x[b]);
      const double rr = norm(r);
      if (rr >= support) continue;
      const Vec<D> grad = r * k.derivative_over_r(rr);
      const double pb = pw_phase[b * nph + static_cast<std::size_t>(f.phase[i])];
      force += pressure == PressureTerm::DensityWeighted
                   ? PressureDensityWeightedAdami2012::pair_force(p[i], rho[i], vol[i], pb, eos[f.phase[i]].density(pb), w.vol[b], grad)
                   : PressureHuAdams2006::pair_force(p[i], vol[i], pb, w.vol[b], grad);
      if (w.no_slip[b])
        force += ViscousHuAdams2006::pair_force(c.phases[f.phase[i]].viscosity, s0 * vol[i], w.vol[b], rr * rr * k.derivative_over_r(rr),
                                                rr * rr, eta2, Vec<D>(f.v[i] - ghost[b]));
    }
    acc[i] = force / f.mass[i] + g;
    a_scale = std::max(a_scale, norm(acc[i]));
  }
  ASSERT_GT(a_scale, 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) EXPECT_NEAR(f.a[i][d], acc[i][d], 1e-11 * a_scale) << "particle " << f.id[i];
  }
}

}  // namespace

TEST(CaseSolver, PassesEqualBruteForceGathersSummation) {
  for (int threads : {1, 2, 3}) {
    check_against_brute_force<2>(DensityMethod::Summation, PressureTerm::HuAdams2006, threads);
    check_against_brute_force<2>(DensityMethod::Summation, PressureTerm::DensityWeighted, threads);
  }
}

TEST(CaseSolver, PassesEqualBruteForceGathersContinuity) {
  for (int threads : {1, 2}) {
    check_against_brute_force<2>(DensityMethod::Continuity, PressureTerm::HuAdams2006, threads);
    check_against_brute_force<2>(DensityMethod::Continuity, PressureTerm::DensityWeighted, threads);
  }
}

TEST(CaseSolver, PassesEqualBruteForceGathers3D) {
  for (int threads : {1, 2}) {
    check_against_brute_force<3>(DensityMethod::Summation, PressureTerm::HuAdams2006, threads);
    check_against_brute_force<3>(DensityMethod::Continuity, PressureTerm::DensityWeighted, threads);
  }
}
