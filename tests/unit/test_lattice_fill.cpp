// Geometry builders: regions (box, ball, below/above a surface, union; later ones override),
// wall layers covering the kernel support, corners, periodic sides without walls.
#include <gtest/gtest.h>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/core/error.hpp"

using namespace sphase;

namespace {

SimulationConfig unit_square(double dx) {
  SimulationConfig c;
  c.dim = 2;
  c.domain_min = {0, 0};
  c.domain_max = {1, 2};
  for (auto& b : c.boundary) b = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
  c.dx = dx;
  c.h_over_dx = 2.0;
  return c;
}

RegionConfig box(int phase, std::vector<double> lo, std::vector<double> hi) {
  RegionConfig r;
  r.shape = RegionConfig::Shape::Box;
  r.phase = phase;
  r.min = std::move(lo);
  r.max = std::move(hi);
  return r;
}

}  // namespace

TEST(LatticeFill, LaterRegionsOverrideEarlierOnes) {
  SimulationConfig c = unit_square(0.1);
  RegionConfig above;
  above.shape = RegionConfig::Shape::Above;
  above.phase = 1;
  above.height = "1 - 0.15*sin(2*pi*x)";
  c.regions = {box(0, {0, 0}, {1, 2}), above};
  const auto f = cases::fill_fluid<2>(c);
  ASSERT_EQ(f.x.size(), 200u);  // 10 × 20 lattice points, all filled
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const double x = f.x[i][0], y = f.x[i][1];
    EXPECT_EQ(f.phase[i], y > 1 - 0.15 * std::sin(2 * pi * x) ? 1 : 0) << x << ' ' << y;
  }
}

TEST(LatticeFill, BallAndUnion) {
  SimulationConfig c = unit_square(0.05);
  RegionConfig ball;
  ball.shape = RegionConfig::Shape::Ball;
  ball.centre = {0.5, 0.5};
  ball.radius = 0.2;
  RegionConfig u;
  u.shape = RegionConfig::Shape::Union;
  u.phase = 1;
  u.parts = {ball, box(0, {0, 1.5}, {1, 2})};
  c.regions = {u};  // only the union is filled: the rest stays empty
  const auto f = cases::fill_fluid<2>(c);
  long in_ball = 0, in_box = 0;
  for (const auto& x : f.x) {
    if (std::hypot(x[0] - 0.5, x[1] - 0.5) <= 0.2) ++in_ball;
    else if (x[1] >= 1.5) ++in_box;
    else ADD_FAILURE() << "point outside the union";
  }
  EXPECT_EQ(in_box, 20 * 10);
  EXPECT_NEAR(in_ball * 0.05 * 0.05, pi * 0.04, 0.01);  // area of the disc
}

TEST(LatticeFill, InsideALevelSetSurface) {
  // shape = "inside": the lattice points where f(x, y) <= 0. A disc as a level set fills the
  // same points as the ball of that radius; a perturbed disc r = R (1 + 0.05 cos 2θ) holds the
  // points with r <= R (1 + 0.05 cos 2θ) and no other.
  SimulationConfig c = unit_square(0.02);
  RegionConfig ball;
  ball.shape = RegionConfig::Shape::Ball;
  ball.centre = {0.5, 0.5};
  ball.radius = 0.2;
  ball.phase = 1;
  RegionConfig disc;
  disc.shape = RegionConfig::Shape::Inside;
  disc.surface = "(x - 0.5)^2 + (y - 0.5)^2 - 0.2^2";
  disc.phase = 1;
  c.regions = {ball};
  const auto fb = cases::fill_fluid<2>(c);
  c.regions = {disc};
  const auto fd = cases::fill_fluid<2>(c);
  ASSERT_EQ(fb.x.size(), fd.x.size());
  for (std::size_t i = 0; i < fb.x.size(); ++i) EXPECT_EQ(fb.x[i], fd.x[i]);
  disc.surface = "sqrt((x - 0.5)^2 + (y - 0.5)^2) - 0.2*(1 + 0.05*cos(2*atan2(y - 0.5, x - 0.5)))";
  c.regions = {disc};
  const auto fp = cases::fill_fluid<2>(c);
  long expected = 0;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      const double x = (i + 0.5) * 0.02 - 0.5, y = (j + 0.5) * 0.02 - 0.5;
      if (std::hypot(x, y) <= 0.2 * (1 + 0.05 * std::cos(2 * std::atan2(y, x)))) ++expected;
    }
  EXPECT_EQ(static_cast<long>(fp.x.size()), expected);
  EXPECT_GT(fp.x.size(), fb.x.size() / 2);
}

TEST(LatticeFill, WallLayersCoverTheSupportIncludingCorners) {
  SimulationConfig c = unit_square(0.1);  // support 2h = 0.4 → 4 layers
  EXPECT_EQ(cases::wall_layer_count(c), 4);
  // h = √3 dx: 2h = 3.46 dx; a 4th layer, 3.5 dx out, is beyond the support of every fluid
  // particle inside the domain.
  SimulationConfig c3 = unit_square(0.1);
  c3.h_over_dx = std::sqrt(3.0);
  EXPECT_EQ(cases::wall_layer_count(c3), 3);
  c3.h_over_dx = 1.5;  // 2h = 3 dx: layer 3 (2.5 dx out) is needed
  EXPECT_EQ(cases::wall_layer_count(c3), 3);
  const auto w = cases::fill_walls<2>(c);
  // (10 + 8) × (20 + 8) lattice minus the 10 × 20 interior.
  EXPECT_EQ(w.x.size(), 18u * 28u - 200u);
  for (const auto& x : w.x) {
    const bool outside = x[0] < 0 || x[0] > 1 || x[1] < 0 || x[1] > 2;
    EXPECT_TRUE(outside);
    EXPECT_GE(x[0], -0.4);
    EXPECT_LE(x[1], 2.4);
  }
}

TEST(LatticeFill, PeriodicAndOpenSidesGetNoWalls) {
  SimulationConfig c = unit_square(0.1);
  c.boundary[0] = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  c.boundary[1] = {BoundaryKind::FreeSlip, BoundaryKind::Open};
  const auto w = cases::fill_walls<2>(c);
  EXPECT_EQ(w.x.size(), 10u * 4u);  // bottom only
  for (std::size_t i = 0; i < w.x.size(); ++i) {
    EXPECT_LT(w.x[i][1], 0);
    EXPECT_EQ(w.no_slip[i], 0);
  }
}

TEST(LatticeFill, DomainMustBeWholeSpacings) {
  SimulationConfig c = unit_square(0.3);
  c.regions = {box(0, {0, 0}, {1, 2})};
  EXPECT_THROW(cases::fill_fluid<2>(c), Error);
}

TEST(LatticeFill, RegionVelocityFromItsExpressionsTheLastRegionDecides) {
  SimulationConfig c = unit_square(0.1);
  RegionConfig moving = box(1, {0, 0}, {1, 1});
  moving.velocity = {"2*x", "-y + 0.5"};
  c.regions = {box(0, {0, 0}, {1, 2}), moving, box(0, {0, 0}, {0.3, 0.3})};  // the last one at rest
  const auto f = cases::fill_fluid<2>(c);
  ASSERT_EQ(f.velocity.size(), f.x.size());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const double x = f.x[i][0], y = f.x[i][1];
    const bool in_last = x <= 0.3 && y <= 0.3, in_moving = y <= 1 && !in_last;
    EXPECT_DOUBLE_EQ(f.velocity[i][0], in_moving ? 2 * x : 0.0);
    EXPECT_DOUBLE_EQ(f.velocity[i][1], in_moving ? -y + 0.5 : 0.0);
    checked += in_moving;
  }
  EXPECT_EQ(checked, 100u - 9u);  // 10 × 10 below y = 1, less the 3 × 3 corner
}
