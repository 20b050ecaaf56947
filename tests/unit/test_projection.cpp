// The projection schemes: the Poisson coefficients on hand-placed pairs, the library solvers on
// a small system with a known solution, and the scheme on a closed tank at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/linear/sparse_solver.hpp"
#include "sphase/physics/projection/potential_gradient.hpp"
#include "sphase/physics/projection/pressure_filter_same_phase.hpp"
#include "sphase/kernels/kernels.hpp"
#include "sphase/physics/projection/pressure_poisson_cummins_rudman1999.hpp"
#include "wcsph_test_support.hpp"

namespace sphase {
namespace {

using test_support::dw2;

TEST(PressurePoisson, PairCoefficientByHand) {
  // Two particles 0.1 apart, h = 0.1: F = (dW/dr)/r; K = −V_a V_b (1/ρ_a + 1/ρ_b) F r²/(r² + η²).
  const double h = 0.1, r = 0.1, va = 0.01, vb = 0.02, ra = 1000, rb = 1, eta2 = 1e-4 * h * h;
  const double F = dw2(r, h) / r;
  const double expect = -va * vb * (1 / ra + 1 / rb) * F * r * r / (r * r + eta2);
  EXPECT_GT(expect, 0);
  EXPECT_NEAR(PressurePoissonCumminsRudman1999::pair_coefficient(va, vb, ra, rb, F, r * r, eta2), expect, 1e-15 * expect);
  // Symmetric in the pair.
  EXPECT_DOUBLE_EQ(PressurePoissonCumminsRudman1999::pair_coefficient(va, vb, ra, rb, F, r * r, eta2),
                   PressurePoissonCumminsRudman1999::pair_coefficient(vb, va, rb, ra, F, r * r, eta2));
  // A wall takes the fluid particle's density: −2 V_a V_w F r²/(ρ_a (r² + η²)).
  EXPECT_NEAR(PressurePoissonCumminsRudman1999::wall_coefficient(va, vb, ra, F, r * r, eta2),
              -2 * va * vb * F * r * r / (ra * (r * r + eta2)), 1e-18);
  // Density correction source: −V (ρ0 − ρ*)/(ρ0 Δt²) = −0.01 · (−10)/(1000 · 0.01) = 0.01.
  EXPECT_NEAR(DensityCorrectionSzewc2012::source(0.01, 1010, 1000, 0.1), 0.01, 1e-15);
}

TEST(PressurePoisson, HarmonicMeanOfTheDensityWeightedTerm) {
  // The density-weighted pressure term's pairing: 2κ = 4/(ρ_a + ρ_b) = 4/1001 for 1000/1,
  // against 1/1000 + 1 = 1.001 for the arithmetic mean; equal for equal densities.
  const double h = 0.1, r = 0.1, va = 0.01, vb = 0.02, eta2 = 1e-4 * h * h;
  const double F = dw2(r, h) / r;
  const double K = PressurePoissonCumminsRudman1999::pair_coefficient(va, vb, 1000, 1, F, r * r, eta2, true);
  EXPECT_NEAR(K, -va * vb * (4.0 / 1001) * F * r * r / (r * r + eta2), 1e-15 * std::abs(K));
  EXPECT_DOUBLE_EQ(K, PressurePoissonCumminsRudman1999::pair_coefficient(vb, va, 1, 1000, F, r * r, eta2, true));
  EXPECT_NEAR(PressurePoissonCumminsRudman1999::pair_coefficient(va, vb, 998, 998, F, r * r, eta2, true),
              PressurePoissonCumminsRudman1999::pair_coefficient(va, vb, 998, 998, F, r * r, eta2, false), 1e-18);
  // κ_ab (also the potential gradient's): 2/(ρ_a + ρ_b) or ½(1/ρ_a + 1/ρ_b).
  EXPECT_DOUBLE_EQ(PressurePoissonCumminsRudman1999::density_mean(1000, 1, true), 2.0 / 1001);
  EXPECT_DOUBLE_EQ(PressurePoissonCumminsRudman1999::density_mean(1000, 1, false), 0.5 * (1.0 / 1000 + 1.0));
}

// The 1-D Laplacian with a Dirichlet end, rows scaled as the scheme does: solution x_i = i + 1
// for the right-hand side that it gives.
linear::CsrMatrix laplacian_1d(std::size_t n) {
  linear::CsrMatrix a;
  a.rows = n;
  a.row_start.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) { a.col.push_back(static_cast<int>(i - 1)); a.value.push_back(-0.5); }
    a.col.push_back(static_cast<int>(i));
    a.value.push_back(1.0);
    if (i + 1 < n) { a.col.push_back(static_cast<int>(i + 1)); a.value.push_back(-0.5); }
    a.row_start.push_back(static_cast<int>(a.col.size()));
  }
  return a;
}

TEST(SparseSolver, EveryMethodSolvesASmallSystem) {
  const std::size_t n = 200;
  const linear::CsrMatrix a = laplacian_1d(n);
  std::vector<double> exact(n), b(n);
  for (std::size_t i = 0; i < n; ++i) exact[i] = std::sin(0.1 * static_cast<double>(i)) + 2;
  a.multiply(exact, b);
  for (auto name : linear::method_names()) {
    linear::Settings st;
    st.method = *linear::parse_method(name);
    st.tolerance = 1e-10;
    st.max_iterations = 5000;
    auto solver = linear::make_sparse_solver(st);
    std::vector<double> x(n, 0.0);
    const linear::Report r = solver->solve(a, b, x);
    EXPECT_TRUE(r.converged) << name << ": residual " << r.residual;
    EXPECT_LE(r.residual, 1e-9) << name;
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(x[i], exact[i], 1e-5) << name << " at " << i;
    EXPECT_EQ(solver->name(), std::string(name));
  }
}

// The 5-point Laplacian of an m × m grid with Neumann sides and the diagonal raised by shift.
linear::CsrMatrix laplacian_2d(int m, double shift) {
  linear::CsrMatrix a;
  a.rows = static_cast<std::size_t>(m * m);
  a.row_start.push_back(0);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int row = i * m + j;
      std::vector<int> nb;  // ascending columns, as the solvers expect
      if (i > 0) nb.push_back(row - m);
      if (j > 0) nb.push_back(row - 1);
      if (j < m - 1) nb.push_back(row + 1);
      if (i < m - 1) nb.push_back(row + m);
      const double diag = static_cast<double>(nb.size()) + shift;
      bool diag_done = false;
      for (int c : nb) {
        if (!diag_done && c > row) { a.col.push_back(row); a.value.push_back(diag); diag_done = true; }
        a.col.push_back(c);
        a.value.push_back(-1.0);
      }
      if (!diag_done) { a.col.push_back(row); a.value.push_back(diag); }
      a.row_start.push_back(static_cast<int>(a.col.size()));
    }
  return a;
}

TEST(SparseSolver, MultigridIterationsStayFewOnAFineGrid) {
  if (!linear::method_available(linear::Method::BicgstabBoomeramg)) GTEST_SKIP() << "built without hypre";
  // On a 160 × 160 grid the condition number is ~1e4 (shift 1e-3): Jacobi-preconditioned
  // BiCGSTAB needs hundreds of iterations, one multigrid V-cycle per iteration a few.
  const int m = 160;
  linear::CsrMatrix a = laplacian_2d(m, 1e-3);
  std::vector<double> exact(a.rows), b(a.rows);
  for (std::size_t k = 0; k < a.rows; ++k) exact[k] = std::cos(0.05 * double(k % m)) * std::sin(0.03 * double(k / m)) + 1;
  a.multiply(exact, b);
  linear::Settings st;
  st.tolerance = 1e-10;
  st.max_iterations = 5000;
  st.preconditioner_reuse = 2;
  int iterations[2] = {0, 0};
  for (auto method : {linear::Method::BicgstabBoomeramg, linear::Method::BicgstabJacobi}) {
    st.method = method;
    auto solver = linear::make_sparse_solver(st);
    std::vector<double> x(a.rows, 0.0);
    const linear::Report r = solver->solve(a, b, x);
    EXPECT_TRUE(r.converged) << linear::method_name(method) << ": residual " << r.residual;
    for (std::size_t k = 0; k < a.rows; k += 97) EXPECT_NEAR(x[k], exact[k], 1e-5) << linear::method_name(method);
    iterations[method == linear::Method::BicgstabJacobi] = r.iterations;
    if (method == linear::Method::BicgstabBoomeramg) {
      // A second matrix of the same size (values changed by 1 %) with the first one's hierarchy.
      for (double& v : a.value) v *= 1.01;
      a.multiply(exact, b);
      std::fill(x.begin(), x.end(), 0.0);
      const linear::Report again = solver->solve(a, b, x);
      EXPECT_FALSE(again.rebuilt);
      EXPECT_TRUE(again.converged) << "reused hierarchy: residual " << again.residual;
      EXPECT_LE(again.iterations, 20);
      for (std::size_t k = 0; k < a.rows; k += 97) EXPECT_NEAR(x[k], exact[k], 1e-5);
      for (double& v : a.value) v /= 1.01;
      a.multiply(exact, b);
    }
  }
  EXPECT_LE(iterations[0], 20);
  EXPECT_GE(iterations[1], 5 * iterations[0]);
}

TEST(SparseSolver, NonConvergenceIsReported) {
  const linear::CsrMatrix a = laplacian_1d(400);
  std::vector<double> b(400, 1.0), x(400, 0.0);
  linear::Settings st;
  st.method = linear::Method::BicgstabJacobi;
  st.tolerance = 1e-12;
  st.max_iterations = 2;
  const linear::Report r = linear::make_sparse_solver(st)->solve(a, b, x);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.residual, 1e-12);
  EXPECT_FALSE(linear::parse_method("conjugate_gradients").has_value());
}

SimulationConfig closed_tank(SchemeKind scheme, bool correction) {
  SimulationConfig c;
  c.dim = 2;
  c.domain_min = {0, 0};
  c.domain_max = {1, 1};
  for (auto& b : c.boundary) b = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
  c.dx = 0.05;
  c.h_over_dx = 2.0;
  c.phases = {{"liquid", 1000, 10, 7}};  // ν = 0.01
  c.gravity = {0, -1};
  c.scheme = scheme;
  c.projection.density_correction = correction;
  c.t_end = 1;
  RegionConfig r;
  r.min = {0, 0};
  r.max = {1, 1};
  c.regions = {r};
  return c;
}

// The first evaluation solves ∇·(∇p/ρ) = ∇·a* for a tank at rest: the hydrostatic pressure,
// whatever the scheme, with its minimum at the background pressure.
TEST(ProjectionScheme, StartsWithTheHydrostaticPressure) {
  for (SchemeKind k : {SchemeKind::ProjectionPps, SchemeKind::ProjectionGps}) {
    const SimulationConfig c = closed_tank(k, false);
    CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
    const auto& f = s.fluid();
    double pmin = 1e300, worst = 0;
    for (std::size_t i = 0; i < f.size(); ++i) pmin = std::min(pmin, f.p[i]);
    EXPECT_NEAR(pmin, c.background_pressure, 1e-9);
    // Top row at y = 0.975 holds p_min; the weight above a particle: ρ g (0.975 − y).
    for (std::size_t i = 0; i < f.size(); ++i) worst = std::max(worst, std::abs(f.p[i] - 1000 * (0.975 - f.x[i][1])));
    EXPECT_LT(worst / 1000, 0.01);  // within 1 % of ρ g H everywhere
    EXPECT_EQ(s.step_limit(), StepLimit::BodyForce);
    ASSERT_NE(s.projection_stats(), nullptr);
    EXPECT_EQ(s.projection_stats()->solves, 1);
  }
}

// With the density correction a tank at rest stays at rest: 200 steps of dt = 0.01.
TEST(ProjectionScheme, TankStaysAtRestWithTheDensityCorrection) {
  for (SchemeKind k : {SchemeKind::ProjectionPps, SchemeKind::ProjectionGps}) {
    SimulationConfig c = closed_tank(k, true);
    c.dt_max = 0.01;
    CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
    for (int n = 0; n < 200; ++n) s.step();
    double vmax = 0, dev = 0;
    for (std::size_t i = 0; i < s.fluid().size(); ++i) {
      vmax = std::max(vmax, norm(s.fluid().v[i]));
      dev = std::max(dev, std::abs(s.fluid().rho[i] / 1000 - 1));
    }
    EXPECT_LT(vmax, 1e-3) << "scheme " << static_cast<int>(k);  // sqrt(g H) = 1
    EXPECT_LT(dev, 2e-3);
    EXPECT_EQ(s.projection_stats()->solves, 1 + 2 * 200);
  }
}

// Liquid (ρ 1000) under gas (ρ 1) in a closed 1 × 1.5 tank: with the density-weighted pressure
// term the first evaluation gives the two-layer hydrostatic pressure, ρ_g g (y_top − y) in the
// gas and that at the interface plus ρ_l g (1 − y) in the liquid (y_top = 1.475, the top row's
// height, holds the minimum), to 1 % of ρ_l g H_l, and nothing accelerates by more than |g|/2.
SimulationConfig gas_over_liquid(SchemeKind scheme, PressureTerm term) {
  SimulationConfig c = closed_tank(scheme, false);
  c.domain_max = {1, 1.5};
  c.phases = {{"liquid", 1000, 10, 7}, {"gas", 1, 1.28, 1.4}};
  c.pressure_term = term;
  RegionConfig gas, liquid;
  gas.phase = 1;
  gas.min = {0, 1};
  gas.max = {1, 1.5};
  liquid.min = {0, 0};
  liquid.max = {1, 1};
  c.regions = {gas, liquid};
  return c;
}

double two_layer_pressure_error(const CaseSolver<2, WendlandC2<2>>& s, double p_bg) {
  const auto& f = s.fluid();
  double worst = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double y = f.x[i][1];
    const double expect = f.phase[i] == 1 ? p_bg + 1 * (1.475 - y) : p_bg + 1 * (1.475 - 1.0) + 1000 * (1.0 - y);
    worst = std::max(worst, std::abs(f.p[i] - expect));
  }
  return worst / 1000;  // over ρ_l g H_l
}

TEST(ProjectionScheme, GasOverLiquidStartsHydrostaticWithTheDensityWeightedTerm) {
  for (SchemeKind k : {SchemeKind::ProjectionPps, SchemeKind::ProjectionGps}) {
    const SimulationConfig c = gas_over_liquid(k, PressureTerm::DensityWeighted);
    CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
    EXPECT_LT(two_layer_pressure_error(s, c.background_pressure), 0.01) << "scheme " << static_cast<int>(k);
    double amax = 0;
    for (std::size_t i = 0; i < s.fluid().size(); ++i) amax = std::max(amax, norm(s.fluid().a[i]));
    // The rows next to the interface accelerate by about 0.2 |g| (the compact Laplacian is not
    // the product of the divergence and the pressure term there); with the Hu & Adams term's
    // pairing and one wall pressure for both phases, 114 |g| and a pressure 11 % off (measured).
    EXPECT_LT(amax, 0.5) << "scheme " << static_cast<int>(k);  // |g| = 1
  }
}

TEST(ProjectionScheme, FreeSurfaceIsRefused) {
  SimulationConfig c = closed_tank(SchemeKind::ProjectionPps, false);
  c.regions[0].max = {1, 0.5};
  try {
    CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
    FAIL() << "a half-full tank was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("free surface"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sphase

namespace sphase {
namespace {

// The gauge projection's pressure filter on hand-placed particles: same-phase sums, and
// p ← p + θ (p̄ − p) with the linearly corrected average.
TEST(PressureFilter, SamePhaseSumsByHand) {
  const double h = 0.1, r = 0.1;
  const WendlandC2<2> kernel(h);
  using Term = PressureFilterSamePhase::Term<2, WendlandC2<2>>;
  const Term term{kernel, test_support::w2(0, h)};
  const Term::Particle a{10.0, 0.01, 0}, b{20.0, 0.02, 0}, c{1000.0, 0.01, 1};
  const double f = test_support::dw2(r, h) / r;  // (dW/dr)/r
  const PairGeometry<2> g{{r, 0.0}, r * r, 0.0, f};  // r_a − r_b = (0.1, 0)
  const double w = test_support::w2(r, h);
  const auto ab = term.pair(a, b, g);
  EXPECT_NEAR(ab.to_a.get<sum::phase_pressure_weight>(), 20 * w, 1e-12 * w);
  EXPECT_NEAR(ab.to_a.get<sum::phase_weight>(), w, 1e-12 * w);
  EXPECT_NEAR(ab.to_b.get<sum::phase_pressure_weight>(), 10 * w, 1e-12 * w);
  // M_a = W (r_b − r_a) = (−0.1 w, 0); M_b = (+0.1 w, 0).
  EXPECT_NEAR(ab.to_a.get<sum::phase_weight_moment>()[0], -0.1 * w, 1e-12 * w);
  EXPECT_NEAR(ab.to_b.get<sum::phase_weight_moment>()[0], 0.1 * w, 1e-12 * w);
  // Σ V_b (p_b − p_a) ∇_a W_ab = 0.02 · 10 · (0.1 f, 0); for b: V_a (p_a − p_b) ∇_b W_ba = 0.01 · (−10) · (−0.1 f).
  EXPECT_NEAR(ab.to_a.get<sum::phase_pressure_gradient>()[0], 0.02 * 10 * 0.1 * f, 1e-12 * std::abs(f));
  EXPECT_NEAR(ab.to_b.get<sum::phase_pressure_gradient>()[0], 0.01 * 10 * 0.1 * f, 1e-12 * std::abs(f));
  // A_xx of a: V_b ∂_x W (r_b − r_a)_x = 0.02 · (0.1 f) · (−0.1).
  EXPECT_NEAR(ab.to_a.get<sum::phase_moment_matrix>().row[0][0], -0.02 * 0.01 * f, 1e-12 * std::abs(f));
  // Another phase: nothing, so the liquid's pressure is not pulled to the gas's.
  const auto ac = term.pair(a, c, g);
  EXPECT_EQ(ac.to_a.get<sum::phase_weight>(), 0.0);
  EXPECT_EQ(ac.to_b.get<sum::phase_pressure_weight>(), 0.0);
  // Two particles only: A is singular in y, g = 0, so p̄ is the plain average (10 w0 + 20 w)/(w0 + w).
  auto sa = term.self(a);
  sa += ab.to_a;
  const double w0 = test_support::w2(0, h), pbar = (10 * w0 + 20 * w) / (w0 + w);
  EXPECT_NEAR(PressureFilterSamePhase::filtered<2>(10, sa, 0.25), 10 + 0.25 * (pbar - 10), 1e-12);
  EXPECT_DOUBLE_EQ(PressureFilterSamePhase::filtered<2>(10, Sums<2, Term::sums>(), 0.25), 10.0);  // no weight
}

// On a lattice a linear pressure is unchanged, on a full support and on a half one (next to a
// wall or an interface), and the particle-to-particle sawtooth is damped.
TEST(PressureFilter, KeepsALinearFieldAndDampsTheSawtooth) {
  const double dx = 0.1, h = 1.5 * dx, vol = dx * dx;
  const WendlandC2<2> kernel(h);
  using Term = PressureFilterSamePhase::Term<2, WendlandC2<2>>;
  const Term term{kernel, test_support::w2(0, h)};
  auto filtered = [&](auto field, int j_min) {  // at the lattice point (0, 0), neighbours with j ≥ j_min
    const Term::Particle a{field(0, 0), vol, 0};
    auto s = term.self(a);
    for (int i = -4; i <= 4; ++i)
      for (int j = j_min; j <= 4; ++j) {
        if (i == 0 && j == 0) continue;
        const double x = i * dx, y = j * dx, r = std::sqrt(x * x + y * y);
        const PairGeometry<2> g{{-x, -y}, r * r, 0.0, test_support::dw2(r, h) / r};
        s += term.pair(a, Term::Particle{field(i, j), vol, 0}, g).to_a;
      }
    return PressureFilterSamePhase::filtered<2>(a.p, s, 1.0);
  };
  const auto linear = [&](int i, int j) { return 100 + 3 * i * dx - 7 * j * dx; };
  EXPECT_NEAR(filtered(linear, -4), 100.0, 1e-10);
  EXPECT_NEAR(filtered(linear, 0), 100.0, 1e-10);  // one-sided: the plain average would be off by O(h ∇p)
  const double saw = filtered([](int i, int) { return (i % 2 == 0) ? 1.0 : -1.0; }, -4);
  EXPECT_LT(std::abs(saw), 0.5);  // θ = 1: the sawtooth's amplitude at least halved in one step
}

// The 3-D solve of the filter's moment system (core/tensor.hpp, Cramer's rule) against a hand-made system.
TEST(PressureFilter, SolvesTheMomentSystemIn3D) {
  Tensor<3> a;
  a.row[0] = {2, 1, 0};
  a.row[1] = {0, 3, 1};
  a.row[2] = {1, 0, 4};
  const Vec<3> x{1, -2, 0.5};
  const Vec<3> b{2 * 1 + 1 * -2 + 0, 0 + 3 * -2 + 0.5, 1 + 0 + 4 * 0.5};
  const Vec<3> got = solve_rows(a, b);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], x[k], 1e-12);
}

}  // namespace
}  // namespace sphase
