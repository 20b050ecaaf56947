// CSF surface tension (paper eqs. 25-28, Morris 2000) on hand-placed particles: the smoothed
// colour and the interface normal of a flat interface against a brute-force evaluation with the
// hand-written kernel, zero curvature and force there, the curvature and normal of a circle of
// known radius, the force of eq. (28) assembled from the fields, and the capillary time step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <numbers>
#include <vector>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/kernels/kernels.hpp"
#include "wcsph_test_support.hpp"

using namespace sphase;
using namespace sphase::test_support;

namespace {

using Solver2 = CaseSolver<2, WendlandC2<2>>;

SimulationConfig periodic_with_tension(double dx, double sigma) {
  SimulationConfig c = two_phase_open_box(dx);
  for (auto& b : c.boundary) b = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  c.phases[1].density = 1000;  // equal densities: the geometry alone decides the fields
  c.surface_tension = {SurfaceTensionConfig{0, 1, sigma}};
  return c;
}

// n × n lattice of spacing dx, phase 0 (colour 1) where inside(x) holds, else phase 1.
template <class Inside>
cases::FluidLattice<2> lattice(double dx, int n, Inside inside) {
  cases::FluidLattice<2> fl;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec<2> x{{(i + 0.5) * dx, (j + 0.5) * dx}};
      fl.x.push_back(x);
      fl.phase.push_back(inside(x) ? 0 : 1);
    }
  return fl;
}

Vec<2> min_image(Vec<2> r, double L) {
  for (int d = 0; d < 2; ++d) r[d] -= L * std::round(r[d] / L);
  return r;
}

}  // namespace

TEST(CsfMorris2000, FlatInterfaceColourAndNormalByHand) {
  // 40 rows: the two interfaces (y = 0.5 and its periodic image y = 0) are 20 rows apart, beyond
  // the reach of each other's normals (5 rows on either side: the colour's smoothing and its
  // gradient each reach one support, 3 rows).
  const double dx = 0.025, h = 1.5 * dx, L = 1.0;
  const int n = 40;
  Solver2 s(periodic_with_tension(dx, 1.0), lattice(dx, n, [](const Vec<2>& x) { return x[1] < 0.5; }), {});
  const auto& f = s.fluid();
  const std::size_t N = f.size();
  // Brute force with the kernel written out by hand: c̃_a = Σ_b c_b W_ab / Σ_b W_ab (self included),
  // V_a = 1/Σ_b W_ab, n_a = Σ_b (c̃_b − c̃_a) ∇_a W_ab V_b.
  std::vector<double> c(N), sw(N);
  for (std::size_t a = 0; a < N; ++a) {
    double num = 0, den = 0;
    for (std::size_t b = 0; b < N; ++b) {
      const double w = w2(norm(min_image(f.x[a] - f.x[b], L)), h);
      den += w;
      num += (f.phase[b] == 0 ? 1.0 : 0.0) * w;
    }
    c[a] = num / den;
    sw[a] = den;
  }
  int interface_particles = 0;
  for (std::size_t a = 0; a < N; ++a) {
    Vec<2> na{};
    for (std::size_t b = 0; b < N; ++b) {
      const Vec<2> r = min_image(f.x[a] - f.x[b], L);
      const double rr = norm(r);
      if (rr == 0) continue;
      na += (c[b] - c[a]) / sw[b] * (dw2(rr, h) / rr) * r;
    }
    EXPECT_NEAR(f.colour[a], c[a], 1e-12);
    const bool reliable = norm(na) > 0.01 / h;
    const Vec<2> expect = reliable ? na : Vec<2>{};
    EXPECT_NEAR(f.normal[a][0], expect[0], 1e-9 * (1 + norm(na)));
    EXPECT_NEAR(f.normal[a][1], expect[1], 1e-9 * (1 + norm(na)));
    // Flat: the normal is vertical, pointing into the colour-1 phase (below y = 0.5, above the
    // periodic image of the interface at y = 0), the curvature and the CSF force vanish.
    EXPECT_NEAR(f.normal[a][0], 0, 1e-9);
    EXPECT_NEAR(f.curvature[a], 0, 1e-9);
    if (reliable) {
      ++interface_particles;
      const double y = f.x[a][1];
      EXPECT_LT(f.normal[a][1] * (y < 0.25 || y > 0.75 ? -1 : 1), 0) << "at y = " << y;
      EXPECT_NEAR(norm(f.unit_normal[a]), 1, 1e-12);
    } else {
      EXPECT_EQ(norm2(f.unit_normal[a]), 0);
    }
  }
  // Two interfaces with reliable normals on whole rows of 40.
  EXPECT_GT(interface_particles, 0);
  EXPECT_EQ(interface_particles % n, 0);
  // Symmetry across the interface at y = 0.5: rows 9 and 10 have c̃ and 1 − c̃.
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = 0; b < N; ++b)
      if (std::abs(f.x[a][0] - f.x[b][0]) < 1e-12 && std::abs(f.x[a][1] - (0.5 - 0.5 * dx)) < 1e-12 &&
          std::abs(f.x[b][1] - (0.5 + 0.5 * dx)) < 1e-12) {
        EXPECT_NEAR(f.colour[a] + f.colour[b], 1, 1e-12);
      }
}

TEST(CsfMorris2000, CurvatureAndNormalOfACircle) {
  // A disc of radius R on concentric rings of spacing dx (a lattice disc has a staircase edge,
  // whose corners are not a circle's curvature): κ = 1/R and n̂ = −r̂ (into the disc) at the
  // interface. Open box, rings out to R + 5 supports.
  const double R = 0.25;
  const Vec<2> centre{{0.5, 0.5}};
  for (const double dx : {0.02, 0.01, 0.005}) {
    SimulationConfig c = periodic_with_tension(dx, 1.0);
    for (auto& b : c.boundary) b = {BoundaryKind::Open, BoundaryKind::Open};
    cases::FluidLattice<2> fl;
    for (int k = 0; (k + 0.5) * dx < R + 15 * dx; ++k) {
      const double r = (k + 0.5) * dx;
      const int m = std::max(1, static_cast<int>(std::lround(2 * pi * r / dx)));
      for (int q = 0; q < m; ++q) {
        const double phi = 2 * pi * (q + 0.5 * (k % 2)) / m;
        fl.x.push_back(centre + r * Vec<2>{{std::cos(phi), std::sin(phi)}});
        fl.phase.push_back(r < R ? 0 : 1);
      }
    }
    Solver2 s(c, fl, {});
    const auto& f = s.fluid();
    double sum = 0, worst = 0, worst_angle = 0;
    int count = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Vec<2> r = f.x[i] - centre;
      if (std::abs(norm(r) - R) > 0.51 * dx) continue;  // the two rings beside the interface
      ASSERT_GT(norm(f.unit_normal[i]), 0);
      worst_angle = std::max(worst_angle, 1 + dot(f.unit_normal[i], r / norm(r)));  // 1 − cos(angle to −r̂)
      sum += f.curvature[i] * norm(r);
      worst = std::max(worst, std::abs(f.curvature[i] * norm(r) - 1));
      ++count;
    }
    ASSERT_GT(count, 0);
    const double mean = sum / count;
    std::printf("circle R/h = %.1f: %d particles, mean kappa r = %.5f, worst |kappa r - 1| = %.4f, worst 1 - cos = %.2e\n",
                R / (1.5 * dx), count, mean, worst, worst_angle);
    // Measured: mean 0.991-0.993, worst 1.6-2.7 %, 1 − cos below 6e-7 (R/h = 8 to 33, h = 1.5 dx).
    EXPECT_NEAR(mean, 1, 0.015);
    EXPECT_LT(worst, 0.04);
    EXPECT_LT(worst_angle, 1e-5);
  }
}

TEST(CsfMorris2000, ForceIsSigmaKappaNormalOverDensity) {
  // The acceleration with surface tension minus the one without is σ κ_a n_a / ρ_a (eq. 28).
  const double dx = 0.02, sigma = 2.5;
  const Vec<2> centre{{0.5, 0.5}};
  auto fl = lattice(dx, 50, [&](const Vec<2>& x) { return norm(x - centre) < 0.2; });
  SimulationConfig c = periodic_with_tension(dx, sigma);
  Solver2 with(c, fl, {});
  c.surface_tension.clear();
  Solver2 without(c, fl, {});
  const auto& f = with.fluid();
  int checked = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Vec<2> expect = sigma * f.curvature[i] / f.rho[i] * f.normal[i];
    const Vec<2> got = f.a[i] - without.fluid().a[i];
    EXPECT_NEAR(got[0], expect[0], 1e-9 * (1 + norm(expect)));
    EXPECT_NEAR(got[1], expect[1], 1e-9 * (1 + norm(expect)));
    if (norm(expect) > 0) {
      ++checked;
      EXPECT_LT(dot(expect, f.x[i] - centre), 0);  // towards the centre of curvature
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CsfMorris2000, CapillaryTimeStepLimit) {
  const double dx = 0.02, sigma = 1e4;
  SimulationConfig c = periodic_with_tension(dx, sigma);
  c.phases[0].density = 2.0;
  c.phases[1].density = 1.0;
  c.sound_speed = 1;
  Solver2 s(c, lattice(dx, 50, [](const Vec<2>& x) { return x[0] < 0.5; }), {});
  const double h = 1.5 * dx;
  EXPECT_EQ(s.step_limit(), StepLimit::Capillary);
  EXPECT_STREQ(step_limit_name(s.step_limit()), "capillary");
  EXPECT_NEAR(s.dt(), 0.25 * std::sqrt(1.0 * h * h * h / (2 * pi * sigma)), 1e-15);
}

TEST(CapillaryStressHuAdams2006, ForceByHandAndMomentum) {
  // The force with the stress model minus the one without it is Σ_b (S_a V_a² + S_b V_b²)·∇_a W_ab / m_a,
  // S = σ |n| (I/2 − n̂ n̂), summed here over all pairs with the kernel written out by hand; the
  // pair forces are equal and opposite, so Σ m a = 0.
  const double dx = 0.02, h = 1.5 * dx, L = 1.0, sigma = 2.5;
  const Vec<2> centre{{0.5, 0.5}};
  auto fl = lattice(dx, 50, [&](const Vec<2>& x) { return norm(x - centre) < 0.2; });
  SimulationConfig c = periodic_with_tension(dx, sigma);
  c.surface_tension_model = SurfaceTensionModel::CapillaryStressHuAdams2006;
  Solver2 with(c, fl, {});
  c.surface_tension.clear();
  Solver2 without(c, fl, {});
  const auto& f = with.fluid();
  const std::size_t N = f.size();
  auto stress_dot = [&](std::size_t i, const Vec<2>& g) {
    const double an = norm(f.normal[i]);
    const Vec<2> u = an > 0 ? f.normal[i] / an : Vec<2>{};
    return sigma * an * (0.5 * g - dot(u, g) * u);
  };
  Vec<2> total{};
  double scale = 0, largest = 0;
  std::vector<Vec<2>> expected, measured;
  for (std::size_t a = 0; a < N; ++a) {
    Vec<2> fa{};
    for (std::size_t b = 0; b < N; ++b) {
      const Vec<2> r = min_image(f.x[a] - f.x[b], L);
      const double rr = norm(r);
      if (rr == 0 || rr >= 2 * h) continue;
      const Vec<2> g = (dw2(rr, h) / rr) * r;
      fa += f.vol[a] * f.vol[a] * stress_dot(a, g) + f.vol[b] * f.vol[b] * stress_dot(b, g);
    }
    const Vec<2> got = f.mass[a] * (f.a[a] - without.fluid().a[a]);
    expected.push_back(fa);
    measured.push_back(got);
    largest = std::max(largest, norm(fa));
    total += got;
    scale += norm(got);
  }
  ASSERT_GT(scale, 0);
  // The difference of two runs carries the rounding of the other forces: 1e-9 of the largest.
  for (std::size_t a = 0; a < N; ++a) {
    EXPECT_NEAR(measured[a][0], expected[a][0], 1e-9 * largest);
    EXPECT_NEAR(measured[a][1], expected[a][1], 1e-9 * largest);
  }
  EXPECT_LT(norm(total), 1e-12 * scale);
  // The curvature is not computed by this model.
  for (std::size_t a = 0; a < N; ++a) EXPECT_EQ(f.curvature[a], 0);
}

TEST(NoPenetrationDasDas2009, TwoParticlesByHand) {
  // Two particles of different phases 0.6 h apart: the force of eq. (30) on a is
  // ε (P_d⁶ − P_d⁴) r_ab / r², P_d = h/r, equal and opposite on b; nothing beyond r = h or for
  // particles of one phase.
  const double dx = 0.1, h = 1.5 * dx, eps = 1e-3;
  SimulationConfig c = two_phase_open_box(dx);
  const Vec<2> xa{{0.5, 0.5}}, rab{{0.6 * h * 0.6, 0.6 * h * 0.8}};
  cases::FluidLattice<2> fl;
  fl.x = {xa, xa - rab};
  fl.phase = {0, 1};
  Solver2 without(c, fl, {});
  c.interface_sharpness = eps;
  c.sharpness_model = SimulationConfig::SharpnessModel::DasDas2009;
  Solver2 with(c, fl, {});
  const auto& f = with.fluid();
  const int a = f.id[0] == 0 ? 0 : 1, b = 1 - a;
  const double r = norm(f.x[a] - f.x[b]), pd = h / r;
  const Vec<2> expect = eps * (std::pow(pd, 6) - std::pow(pd, 4)) / (r * r) * (f.x[a] - f.x[b]);
  const Vec<2> got_a = f.mass[a] * (f.a[a] - without.fluid().a[a]);
  const Vec<2> got_b = f.mass[b] * (f.a[b] - without.fluid().a[b]);
  ASSERT_GT(norm(expect), 0);
  for (int d = 0; d < 2; ++d) {
    EXPECT_NEAR(got_a[d], expect[d], 1e-9 * norm(expect));
    EXPECT_NEAR(got_b[d], -expect[d], 1e-9 * norm(expect));
  }
  EXPECT_NEAR(NoPenetrationDasDas2009::pair_force(eps, h * h, Vec<2>{{1.01 * h, 0}}, 1.01 * h * 1.01 * h)[0], 0, 0);
  fl.phase = {0, 0};
  Solver2 same(c, fl, {});
  c.interface_sharpness = 0;
  Solver2 same_none(c, fl, {});
  EXPECT_EQ(same.fluid().a[0][0], same_none.fluid().a[0][0]);
  EXPECT_EQ(same.fluid().a[0][1], same_none.fluid().a[0][1]);
}

// body_force.initial_pressure = "equilibrium" through the solver: its surface-tension pair and
// periodic axes reach the start, and the drop's particles begin at p_bg + σ/R (R of the drop's
// lattice area), the rest at p_bg, once the first evaluation has recomputed ρ by summation and
// p from the EOS.
TEST(LaplaceEquilibriumStart, DropStartsAtItsLaplaceJumpInTheSolver) {
  const double dx = 0.025, sigma = 2.0;
  SimulationConfig c = periodic_with_tension(dx, sigma);
  c.equilibrium_start = true;
  c.t_end = 1;
  const auto fl = lattice(dx, 40, [](const Vec<2>& x) { return std::hypot(x[0] - 0.5, x[1] - 0.5) < 0.2; });
  std::size_t n_drop = 0;
  for (auto ph : fl.phase) n_drop += ph == 0;
  const double radius = std::sqrt(static_cast<double>(n_drop) * dx * dx / std::numbers::pi);
  Solver2 s(c, fl, {});
  const auto& f = s.fluid();
  const double pb = c.background_pressure, jump = sigma / radius;
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_NEAR(f.p[i], f.phase[i] == 0 ? pb + jump : pb, 1e-9 * (pb + jump)) << "phase " << f.phase[i];
  // Without the key the same lattice starts at p_bg everywhere.
  c.equilibrium_start = false;
  Solver2 u(c, fl, {});
  for (std::size_t i = 0; i < u.fluid().size(); ++i) EXPECT_NEAR(u.fluid().p[i], pb, 1e-9 * pb);
}

// Three phases, one surface-tension coefficient per phase pair: two drops of different liquids
// (σ = 1 and 0.5 N/m against the gas, R = 0.15) in a gas, densities and viscosities equal,
// periodic box 1.2 × 0.6 at 80 particles per unit. Each drop's pressure jump (the mean over
// its inner half minus the gas far from both, averaged over t ∈ [1.5, 2]) within 2 % of its own
// σ/R (the square droplet's Laplace jump is within 0.6 % at this resolution).
TEST(SurfaceTension, EachDropOfAThreePhaseCaseMeetsItsOwnLaplaceJump) {
  const std::string text = R"(name = "two_drops"
dimension = 2
[domain]
min = [0.0, 0.0]
max = [1.2, 0.6]
[domain.boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "periodic"
y_max = "periodic"
[particles]
spacing = 0.0125
smoothing_length_ratio = 1.5
[[phase]]
name = "gas"
density = 1.0
kinematic_viscosity = 0.1414
[[phase]]
name = "oil"
density = 1.0
kinematic_viscosity = 0.1414
[[phase]]
name = "water"
density = 1.0
kinematic_viscosity = 0.1414
[eos]
sound_speed = 20.0
background_pressure = 10.0
[interface]
[[interface.surface_tension]]
phases = ["oil", "gas"]
coefficient = 1.0
[[interface.surface_tension]]
phases = ["water", "gas"]
coefficient = 0.5
[[region]]
phase = "gas"
shape = "box"
min = [0.0, 0.0]
max = [1.2, 0.6]
[[region]]
phase = "oil"
shape = "ball"
centre = [0.3, 0.3]
radius = 0.15
[[region]]
phase = "water"
shape = "ball"
centre = [0.9, 0.3]
radius = 0.15
[time]
end = 2.0
)";
  io::CaseDocument doc = io::CaseDocument::from_string(text, "two_drops.toml");
  const SimulationConfig c = io::read_case(doc);
  auto s = std::make_unique<CaseSolver<2, WendlandC2<2>>>(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  const double radius = 0.15;
  const Vec<2> centre[2] = {Vec<2>{{0.3, 0.3}}, Vec<2>{{0.9, 0.3}}};
  const double sigma[2] = {1.0, 0.5};
  double jump[2] = {0, 0};
  int samples = 0;
  while (s->time() < c.t_end - 1e-12) {
    s->clip_dt_to(c.t_end);
    s->step();
    if (s->time() < 1.5) continue;
    const FluidSet<2>& f = s->fluid();
    double p_in[2] = {0, 0}, p_gas = 0;
    int n_in[2] = {0, 0}, n_gas = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double r0 = norm(s->box().min_image(f.x[i] - centre[0])), r1 = norm(s->box().min_image(f.x[i] - centre[1]));
      if (r0 < 0.5 * radius) { p_in[0] += f.p[i]; ++n_in[0]; }
      if (r1 < 0.5 * radius) { p_in[1] += f.p[i]; ++n_in[1]; }
      if (r0 > 1.6 * radius && r1 > 1.6 * radius) { p_gas += f.p[i]; ++n_gas; }
    }
    ASSERT_GT(n_gas, 50);
    for (int k = 0; k < 2; ++k) jump[k] += p_in[k] / n_in[k] - p_gas / n_gas;
    ++samples;
  }
  for (int k = 0; k < 2; ++k) {
    jump[k] /= samples;
    std::printf("drop %d: pressure jump %.5g against sigma/R = %.5g (%+.2f %%)\n", k, jump[k], sigma[k] / radius,
                100 * (jump[k] / (sigma[k] / radius) - 1));
    EXPECT_NEAR(jump[k], sigma[k] / radius, 0.02 * sigma[k] / radius) << "drop " << k;
  }
  // Each drop stays a drop of its own liquid: no particle changed phase, the drops' centroids stay.
  for (int k = 0; k < 2; ++k) {
    Vec<2> sum{};
    int n = 0;
    for (std::size_t i = 0; i < s->fluid().size(); ++i)
      if (s->fluid().phase[i] == k + 1) { sum += s->fluid().x[i]; ++n; }
    EXPECT_LT(norm(Vec<2>(sum / static_cast<double>(n) - centre[k])), 0.01) << "drop " << k;
  }
}
