// Sorting reorders every field of a particle set together; gravity ramps smoothly.
#include <gtest/gtest.h>

#include "sphase/core/particle_set.hpp"
#include "sphase/physics/body_force/gravity.hpp"

using namespace sphase;

TEST(ParticleSet, ReorderMovesEveryFieldTogether) {
  FluidSet<2> f;
  f.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    const double k = static_cast<double>(i);
    f.x[i] = Vec<2>{{k, -k}};
    f.v[i] = Vec<2>{{10 * k, 0}};
    f.a[i] = Vec<2>{{0, 20 * k}};
    f.mass[i] = 1 + k;
    f.rho[i] = 2 + k;
    f.drho[i] = 3 + k;
    f.vol[i] = 4 + k;
    f.p[i] = 5 + k;
    f.phase[i] = static_cast<std::int32_t>(i % 2);
    f.T[i] = 6 + k;
    f.H[i] = 7 + k;
    f.dHdt[i] = 8 + k;
    f.grad_T[i] = Vec<2>{{15 + k, 0}};
    f.shift[i] = Vec<2>{{12 + k, 0}};
    f.shift_dv[i] = Vec<2>{{0, 13 + k}};
    f.viscous_jump[i] = Vec<2>{{14 + k, 0}};
    f.mu[i] = 16 + k;
    f.conductivity[i] = 18 + k;
    f.liquid_fraction[i] = 19 + k;
    f.frozen[i] = static_cast<std::int32_t>(i % 3);
    f.evaporated_mass[i] = 20 + k;
    f.interface_conductance[i] = 21 + k;
    f.vapour_normal[i] = Vec<2>{{0, 22 + k}};
    f.colour[i] = 6 + k;
    f.normal[i] = Vec<2>{{7 + k, 0}};
    f.unit_normal[i] = Vec<2>{{0, 8 + k}};
    f.curvature[i] = 9 + k;
    f.surface_force[i] = Vec<2>{{0, 17 + k}};
    f.gauge[i] = 10 + k;
    f.correction[i] = 11 + k;
    f.id[i] = static_cast<std::int64_t>(100 + i);
  }
  f.reorder({2, 0, 3, 1});
  const std::size_t old_of[4] = {2, 0, 3, 1};
  for (std::size_t k = 0; k < 4; ++k) {
    const double o = static_cast<double>(old_of[k]);
    EXPECT_EQ(f.x[k][0], o);
    EXPECT_EQ(f.v[k][0], 10 * o);
    EXPECT_EQ(f.a[k][1], 20 * o);
    EXPECT_EQ(f.mass[k], 1 + o);
    EXPECT_EQ(f.rho[k], 2 + o);
    EXPECT_EQ(f.drho[k], 3 + o);
    EXPECT_EQ(f.vol[k], 4 + o);
    EXPECT_EQ(f.p[k], 5 + o);
    EXPECT_EQ(f.phase[k], static_cast<std::int32_t>(old_of[k] % 2));
    EXPECT_EQ(f.T[k], 6 + o);
    EXPECT_EQ(f.H[k], 7 + o);
    EXPECT_EQ(f.dHdt[k], 8 + o);
    EXPECT_EQ(f.grad_T[k][0], 15 + o);
    EXPECT_EQ(f.shift[k][0], 12 + o);
    EXPECT_EQ(f.shift_dv[k][1], 13 + o);
    EXPECT_EQ(f.viscous_jump[k][0], 14 + o);
    EXPECT_EQ(f.mu[k], 16 + o);
    EXPECT_EQ(f.conductivity[k], 18 + o);
    EXPECT_EQ(f.liquid_fraction[k], 19 + o);
    EXPECT_EQ(f.frozen[k], static_cast<std::int32_t>(old_of[k] % 3));
    EXPECT_EQ(f.evaporated_mass[k], 20 + o);
    EXPECT_EQ(f.interface_conductance[k], 21 + o);
    EXPECT_EQ(f.vapour_normal[k][1], 22 + o);
    EXPECT_EQ(f.colour[k], 6 + o);
    EXPECT_EQ(f.normal[k][0], 7 + o);
    EXPECT_EQ(f.unit_normal[k][1], 8 + o);
    EXPECT_EQ(f.curvature[k], 9 + o);
    EXPECT_EQ(f.surface_force[k][1], 17 + o);
    EXPECT_EQ(f.gauge[k], 10 + o);
    EXPECT_EQ(f.correction[k], 11 + o);
    EXPECT_EQ(f.id[k], static_cast<std::int64_t>(100 + old_of[k]));
  }
  int fields = 0;
  f.for_each_field([&](const FieldInfo&, auto&) { ++fields; });
  EXPECT_EQ(fields, 31);  // the test covers every declared field
}

TEST(Gravity, RampsFromZeroToFullValue) {
  Gravity<2> g{Vec<2>{{0, -9.81}}, 2.0};
  EXPECT_EQ(g.at(0)[1], 0.0);
  EXPECT_NEAR(g.at(1.0)[1], -9.81 * 0.5, 1e-12);  // ½(1 − cos(π/2))
  EXPECT_EQ(g.at(2.0)[1], -9.81);
  EXPECT_EQ(g.at(5.0)[1], -9.81);
  Gravity<2> no_ramp{Vec<2>{{1, 2}}, 0.0};
  EXPECT_EQ(no_ramp.at(0)[0], 1.0);
}
