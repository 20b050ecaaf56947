// The pass structure: terms read only the fields they declare, the enabled field set follows
// the scheme and the case, the interface-sharpness term on hand-placed particles, particles
// inserted and removed during a run (ids, lists, checkpoints), and the halo fields derived
// from the declarations.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <set>

#include "io/io_test_dir.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/checkpoint.hpp"
#include "sphase/kernels/kernels.hpp"
#include "wcsph_test_support.hpp"

using namespace sphase;
using namespace sphase::test_support;

namespace {

SimulationConfig periodic_two_phase(double dx) {
  SimulationConfig c = two_phase_open_box(dx);
  for (auto& b : c.boundary) b = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  return c;
}

cases::FluidLattice<2> jittered(double dx, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  cases::FluidLattice<2> fl;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      fl.x.push_back(Vec<2>{{(i + 0.5 + u(rng)) * dx, (j + 0.5 + u(rng)) * dx}});
      fl.phase.push_back(j < n / 2 ? 0 : 1);
    }
  return fl;
}

using Solver2 = CaseSolver<2, WendlandC2<2>>;
using Scheme2 = MultiphasePasses<2, WendlandC2<2>>;

// A view offers exactly the declared fields: reading another one does not compile.
template <class View, class Tag>
concept CanRead = requires(const View& v) { v.template get<Tag>(std::size_t{0}); };

}  // namespace

TEST(PairLoop, ViewsOfferOnlyTheDeclaredFields) {
  using P = Scheme2::Pressure;
  static_assert(CanRead<FluidView<2, P::reads>, fluid_field::p>);
  static_assert(CanRead<FluidView<2, P::reads>, fluid_field::vol>);
  static_assert(!CanRead<FluidView<2, P::reads>, fluid_field::v>);
  static_assert(!CanRead<FluidView<2, P::reads>, fluid_field::rho>);
  static_assert(!CanRead<FluidView<2, Scheme2::NumberDensity::reads>, fluid_field::x>);
  static_assert(CanRead<WallView<2, Scheme2::Viscous::wall_reads>, wall_field::v_ghost>);
  static_assert(!CanRead<WallView<2, Scheme2::Viscous::wall_reads>, wall_field::p>);
  SUCCEED();
}

// Every column the passes do not read before writing is poisoned with NaN before an
// evaluation: the result must be bit-identical to an evaluation from clean columns. A term
// that read a field it does not declare, or a pass that read a field before its writer ran,
// would carry the NaN into the accelerations.
TEST(PairLoop, EvaluationReadsOnlyItsInputs) {
  for (DensityMethod density : {DensityMethod::Summation, DensityMethod::Continuity}) {
    SimulationConfig c = periodic_two_phase(0.05);
    c.density = density;
    c.interface_sharpness = 0.1;
    auto s = std::make_unique<Solver2>(c, jittered(0.05, 20, 3), cases::WallLattice<2>{});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    for (auto& v : s->fluid().v) v = Vec<2>{{u(rng), u(rng)}};
    if (density == DensityMethod::Continuity)
      for (auto& r : s->fluid().rho) r *= 1 + 0.01 * u(rng);
    s->evaluate();
    const auto clean = s->fluid().a;
    const double nan = std::nan("");
    FluidSet<2>& f = s->fluid();
    for (auto& a : f.a) a = Vec<2>{{nan, nan}};
    for (auto& p : f.p) p = nan;
    for (auto& v : f.vol) v = nan;
    if (density == DensityMethod::Summation) {
      for (auto& r : f.rho) r = nan;  // the density pass writes it
      EXPECT_FALSE(f.is_enabled<fluid_field::drho>());  // not used by the summation form
    }
    s->evaluate();
    ASSERT_EQ(f.a.size(), clean.size());
    for (std::size_t i = 0; i < clean.size(); ++i) {
      EXPECT_EQ(f.a[i][0], clean[i][0]) << i;
      EXPECT_EQ(f.a[i][1], clean[i][1]) << i;
    }
  }
}

TEST(PairLoop, EnabledFieldsFollowTheSchemeAndTheCase) {
  SimulationConfig c = periodic_two_phase(0.05);
  const FieldMask summation = Solver2::fluid_fields(c);
  EXPECT_FALSE(summation & FieldList<fluid_field::drho>::mask);
  c.output_fields.push_back("density_rate");  // a case that writes it enables it
  EXPECT_TRUE(Solver2::fluid_fields(c) & FieldList<fluid_field::drho>::mask);
  c.output_fields.pop_back();
  c.density = DensityMethod::Continuity;
  EXPECT_TRUE(Solver2::fluid_fields(c) & FieldList<fluid_field::drho>::mask);
  // Disabled columns hold nothing.
  c.density = DensityMethod::Summation;
  Solver2 s(c, jittered(0.05, 10, 1), {});
  EXPECT_TRUE(s.fluid().drho.empty());
  EXPECT_EQ(s.fluid().rho.size(), s.fluid().size());
}

TEST(InterfaceSharpnessGrenier2009, TwoParticlesByHand) {
  // Water a and air b, 0.8 dx apart: the sharpness force is the difference of the accelerations
  // with and without it, −ε (|p_a| V_a² + |p_b| V_b²) ∇_a W_ab / m.
  const double dx = 0.1, h = 1.5 * dx, eps = 0.08;
  SimulationConfig c = periodic_two_phase(dx);
  for (auto& b : c.boundary) b = {BoundaryKind::Open, BoundaryKind::Open};
  cases::FluidLattice<2> fl;
  fl.x = {Vec<2>{{0.5, 0.5}}, Vec<2>{{0.5 + 0.048, 0.5 + 0.064}}};
  fl.phase = {0, 1};
  Solver2 without(c, fl, {});
  c.interface_sharpness = eps;
  Solver2 with(c, fl, {});
  const auto& f = with.fluid();
  const int a = f.id[0] == 0 ? 0 : 1, b = 1 - a;
  const Vec<2> rab = f.x[a] - f.x[b];
  const double r = norm(rab);
  const Vec<2> grad = rab * (dw2(r, h) / r);
  const double coef = eps * (std::abs(f.p[a]) * f.vol[a] * f.vol[a] + std::abs(f.p[b]) * f.vol[b] * f.vol[b]);
  const Vec<2> expect_a = -coef / f.mass[a] * grad;
  const Vec<2> got_a = f.a[a] - without.fluid().a[a];
  ASSERT_GT(norm(expect_a), 0);
  EXPECT_NEAR(got_a[0], expect_a[0], 1e-9 * norm(expect_a));
  EXPECT_NEAR(got_a[1], expect_a[1], 1e-9 * norm(expect_a));
  // Repulsive: a is pushed away from b.
  EXPECT_GT(dot(got_a, rab), 0);
  // Antisymmetric: m_b Δa_b = −m_a Δa_a.
  const Vec<2> got_b = f.a[b] - without.fluid().a[b];
  EXPECT_NEAR(f.mass[b] * got_b[0], -f.mass[a] * got_a[0], 1e-9 * f.mass[a] * norm(got_a));
  // Pairs of one phase feel nothing.
  fl.phase = {0, 0};
  Solver2 same_off(c, fl, {});
  c.interface_sharpness = 0;
  Solver2 same_none(c, fl, {});
  EXPECT_EQ(same_off.fluid().a[0][0], same_none.fluid().a[0][0]);
  EXPECT_EQ(same_off.fluid().a[0][1], same_none.fluid().a[0][1]);
}

TEST(InterfaceSharpnessGrenier2009, ConservesMomentum) {
  SimulationConfig c = periodic_two_phase(0.05);
  c.interface_sharpness = 0.5;
  Solver2 s(c, jittered(0.05, 20, 11), {});
  Vec<2> total{};
  double scale = 0;
  for (std::size_t i = 0; i < s.fluid().size(); ++i) {
    total += s.fluid().mass[i] * s.fluid().a[i];
    scale += s.fluid().mass[i] * norm(s.fluid().a[i]);
  }
  ASSERT_GT(scale, 0);
  EXPECT_LT(norm(total), 1e-13 * scale);
}

// Particles inserted and removed during a run: ids stay unique, the lists are rebuilt (the
// new particles interact), and a checkpoint of the changed set restarts bit for bit.
TEST(ParticlesComeAndGo, InsertAndRemoveInTheMiddleOfARun) {
  const io::test_support::ScratchDir dir;
  SimulationConfig c = periodic_two_phase(0.05);
  c.phases.pop_back();                 // water only
  c.max_density_deviation = 5;         // the inserted copies start 1/3 spacing apart
  auto lattice = jittered(0.05, 20, 21);
  for (auto& ph : lattice.phase) ph = 0;
  auto s = std::make_unique<Solver2>(c, lattice, cases::WallLattice<2>{});
  for (int k = 0; k < 5; ++k) s->step();
  const std::size_t n0 = s->fluid().size();
  const std::int64_t next0 = s->fluid().next_id();
  EXPECT_EQ(next0, static_cast<std::int64_t>(n0));
  const long builds0 = s->list_builds();
  // Three copies of particle 7, each moved a third of a spacing along x.
  int k = 0;
  s->insert_particles(7, 3, [&](std::size_t i) { s->fluid().x[i][0] += (++k) * 0.05 / 3; });
  EXPECT_EQ(s->fluid().size(), n0 + 3);
  EXPECT_EQ(s->list_builds(), builds0 + 1);
  EXPECT_EQ(s->fluid().next_id(), next0 + 3);
  std::set<std::int64_t> ids(s->fluid().id.begin(), s->fluid().id.end());
  EXPECT_EQ(ids.size(), n0 + 3);
  EXPECT_TRUE(ids.count(next0) && ids.count(next0 + 2));
  for (auto r : s->fluid().rho) EXPECT_TRUE(std::isfinite(r));
  for (int j = 0; j < 5; ++j) s->step();
  // Remove every particle of id ≡ 0 mod 10.
  std::vector<std::uint8_t> remove(s->fluid().size());
  std::size_t removed = 0;
  for (std::size_t i = 0; i < remove.size(); ++i) removed += remove[i] = s->fluid().id[i] % 10 == 0;
  s->remove_particles(remove);
  EXPECT_EQ(s->fluid().size(), n0 + 3 - removed);
  EXPECT_EQ(s->fluid().next_id(), next0 + 3);  // ids are never reused
  for (int j = 0; j < 5; ++j) s->step();

  // Checkpoint the changed set, continue both, compare bit for bit.
  io::CheckpointInfo info;
  info.kernel = WendlandC2<2>::name;
  io::write_checkpoint<2>(dir / "c.h5", info, s->state());
  const auto back = io::read_checkpoint<2>(dir / "c.h5", WendlandC2<2>::name, Solver2::fluid_fields(c));
  EXPECT_EQ(back.state.fluid.size(), s->fluid().size());
  EXPECT_EQ(back.state.fluid.next_id(), next0 + 3);
  auto r = std::make_unique<Solver2>(c, lattice, cases::WallLattice<2>{});
  r->restore(back.state);
  for (int j = 0; j < 20; ++j) {
    s->step();
    r->step();
  }
  ASSERT_EQ(r->fluid().size(), s->fluid().size());
  EXPECT_EQ(r->fluid().id, s->fluid().id);
  EXPECT_EQ(r->fluid().x, s->fluid().x);
  EXPECT_EQ(r->fluid().v, s->fluid().v);
  // A new insertion after the restart continues the ids.
  r->insert_particles(0, 1, [](std::size_t) {});
  EXPECT_EQ(r->fluid().next_id(), next0 + 4);
}

// Changes queued for the next step are applied in one batch inside it: one list build per step,
// no extra evaluation. Each step 1 % of the particles are copied and their originals removed
// (each particle moves to the end of the arrays with a new id), which must leave the flow as it
// was, to round-off (the order of the sums changes), against a run without changes.
TEST(ParticlesComeAndGo, QueuedChangesAreOneBatchInTheNextStep) {
  SimulationConfig c = periodic_two_phase(0.05);
  auto lattice = jittered(0.05, 20, 21);
  auto ref = std::make_unique<Solver2>(c, lattice, cases::WallLattice<2>{});
  auto s = std::make_unique<Solver2>(c, lattice, cases::WallLattice<2>{});
  const std::size_t n = s->fluid().size();
  const std::size_t k = n / 100;
  for (int step = 0; step < 10; ++step) {
    auto& batch = s->queued_changes();
    batch.remove.assign(n, 0);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = (j * 97 + static_cast<std::size_t>(step) * 13) % n;
      if (batch.remove[i]) continue;
      batch.copy_from.push_back(i);
      batch.remove[i] = 1;
    }
    const std::size_t copies = batch.copy_from.size();
    const std::int64_t next = s->fluid().next_id();
    const long builds = s->list_builds();
    s->step();
    ref->step();
    EXPECT_EQ(s->fluid().size(), n);
    EXPECT_EQ(s->fluid().next_id(), next + static_cast<std::int64_t>(copies));
    EXPECT_EQ(s->list_builds(), builds + 1);  // once, whatever the displacements
    EXPECT_TRUE(s->queued_changes().empty());
  }
  std::set<std::int64_t> ids(s->fluid().id.begin(), s->fluid().id.end());
  EXPECT_EQ(ids.size(), n);
  // The same flow: kinetic energy, momentum and the sorted positions' centroid per phase.
  auto summary = [](const FluidSet<2>& f) {
    std::array<double, 4> out{};
    for (std::size_t i = 0; i < f.size(); ++i) {
      out[0] += f.mass[i] * norm2(f.v[i]);
      out[1] += f.mass[i] * f.v[i][1];
      out[2] += f.phase[i] == 1 ? f.x[i][1] : 0;
      out[3] += f.rho[i];
    }
    return out;
  };
  const auto a = summary(s->fluid()), b = summary(ref->fluid());
  EXPECT_NEAR(a[0], b[0], 1e-9 * std::abs(b[0]));
  EXPECT_NEAR(a[1], b[1], 1e-9 * std::sqrt(b[0]));
  EXPECT_NEAR(a[2], b[2], 1e-10 * std::abs(b[2]));
  EXPECT_NEAR(a[3], b[3], 1e-12 * b[3]);
  // A copy and a removal of different particles in one batch: n + 1 − 2 particles, and the
  // copy (moved a quarter spacing) interacts at once.
  auto& batch = s->queued_changes();
  batch.copy_from = {5};
  batch.edit = [](FluidSet<2>& f, std::size_t, std::size_t i) { f.x[i][0] += 0.0125; };
  batch.remove.assign(n, 0);
  batch.remove[1] = batch.remove[2] = 1;
  s->step();
  EXPECT_EQ(s->fluid().size(), n - 1);
  for (auto r : s->fluid().rho) EXPECT_TRUE(std::isfinite(r));
}

TEST(PairLoop, HaloFieldsFollowFromTheDeclarations) {
  // What a rank must receive from its neighbours before each pass: the fields written by the
  // passes before it that it reads (MPI ranks will exchange exactly these).
  SimulationConfig c = periodic_two_phase(0.05);
  const auto h = Scheme2::halo_fields(c);
  ASSERT_EQ(h.size(), 3u);  // before the density, wall and force passes
  // The force pass reads the pressure, volume and velocity of its neighbours; p and vol are
  // written by the density pass.
  EXPECT_TRUE(h[2].fluid & FieldList<fluid_field::p>::mask);
  EXPECT_TRUE(h[2].fluid & FieldList<fluid_field::vol>::mask);
  EXPECT_TRUE(h[2].fluid & FieldList<fluid_field::v>::mask);
  EXPECT_FALSE(h[2].fluid & FieldList<fluid_field::a>::mask);
  // The density pass needs only positions.
  EXPECT_EQ(h[0].fluid, FieldList<fluid_field::x>::mask);
}
