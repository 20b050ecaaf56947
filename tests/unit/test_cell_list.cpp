// Neighbour search equals brute force on random particles, periodic and not, 2-D and 3-D.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sphase/neighbors/cell_list.hpp"

using namespace sphase;

namespace {

template <int D>
Vec<D> min_image(Vec<D> r, const Box<D>& b) {
  for (int d = 0; d < D; ++d) {
    if (!b.periodic[d]) continue;
    const double L = b.length(d);
    r[d] -= L * std::round(r[d] / L);
  }
  return r;
}

template <int D>
void compare_with_brute_force(std::array<bool, D> periodic, unsigned seed) {
  Box<D> box;
  for (int d = 0; d < D; ++d) { box.lo[d] = -0.3 * (d + 1); box.hi[d] = 1.0 + 0.2 * d; }
  box.periodic = periodic;
  const double radius = 0.17;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = D == 2 ? 1500 : 2500;
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int d = 0; d < D; ++d) {
      // Non-periodic axes also get points slightly outside the box (walls, splashes).
      const double ext = periodic[d] ? 0.0 : 0.25;
      p[d] = box.lo[d] - ext + (box.length(d) + 2 * ext) * u(rng);
    }
  CellList<D> cl;
  cl.configure(box, radius, 0.1);
  const auto order = cl.build(x);
  std::vector<Vec<D>> xs(n);
  for (int k = 0; k < n; ++k) xs[k] = x[order[k]];
  cl.build(xs);
  long total = 0;
  for (int i = 0; i < n; ++i) {
    std::multiset<int> found;
    cl.for_each_neighbor(xs[i], xs, radius, [&](std::uint32_t j, const Vec<D>& r, double r2) {
      found.insert(static_cast<int>(j));
      const Vec<D> expect = min_image<D>(xs[i] - xs[j], box);
      for (int d = 0; d < D; ++d) EXPECT_NEAR(r[d], expect[d], 1e-12);
      EXPECT_NEAR(r2, norm2(expect), 1e-12);
    });
    std::multiset<int> brute;
    for (int j = 0; j < n; ++j)
      if (norm2(min_image<D>(xs[i] - xs[j], box)) < radius * radius) brute.insert(j);
    ASSERT_EQ(found, brute) << "particle " << i;
    total += static_cast<long>(brute.size());
  }
  EXPECT_GT(total, n);  // the test exercises real neighbourhoods
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) { compare_with_brute_force<2>({false, false}, 1); }
TEST(CellList, MatchesBruteForce2DPeriodicX) { compare_with_brute_force<2>({true, false}, 2); }
TEST(CellList, MatchesBruteForce2DPeriodicBoth) { compare_with_brute_force<2>({true, true}, 3); }
TEST(CellList, MatchesBruteForce3D) { compare_with_brute_force<3>({false, false, false}, 4); }
TEST(CellList, MatchesBruteForce3DPeriodicXZ) { compare_with_brute_force<3>({true, false, true}, 5); }
TEST(CellList, MatchesBruteForce3DPeriodicAll) { compare_with_brute_force<3>({true, true, true}, 6); }

TEST(CellList, SortPermutationGroupsCells) {
  Box<2> box{{{0, 0}}, {{1, 1}}, {false, false}};
  CellList<2> cl;
  cl.configure(box, 0.25, 0.0);
  std::vector<Vec<2>> x{{{0.9, 0.9}}, {{0.1, 0.1}}, {{0.6, 0.1}}, {{0.12, 0.11}}};
  const auto order = cl.build(x);
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order[0], 1u);  // cell (0,0): particles 1 and 3 in original order (stable)
  EXPECT_EQ(order[1], 3u);
  EXPECT_EQ(order[2], 2u);
  EXPECT_EQ(order[3], 0u);
}

TEST(CellList, RejectsTooShortPeriodicAxis) {
  Box<2> box{{{0, 0}}, {{0.5, 1}}, {true, false}};
  CellList<2> cl;
  EXPECT_THROW(cl.configure(box, 0.2, 0.0), Error);
}
