// Checkpoint files: every field and scalar round-trips exactly, a run continued from a
// checkpoint is bit-identical to the uninterrupted run (summation and continuity, 2-D and 3-D),
// and bad files are errors naming the file.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "io/io_test_dir.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/checkpoint.hpp"
#include "sphase/kernels/kernels.hpp"

using namespace sphase;
using sphase::io::test_support::ScratchDir;

namespace {

// Closed box of side 1 (2-D) or 0.4 (3-D), heavy phase above light, gravity, no-slip walls.
template <int D>
SimulationConfig two_phase_box(DensityMethod density) {
  SimulationConfig c;
  c.dim = D;
  const double side = D == 2 ? 1.0 : 0.4;
  c.domain_min.assign(D, 0.0);
  c.domain_max.assign(D, side);
  for (auto& b : c.boundary) b = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
  c.dx = 0.05;
  c.density = density;
  c.neighbor_skin = 0.05;  // frequent list rebuilds
  c.phases = {{"light", 1000, 0.05, 7}, {"heavy", 1800, 0.05, 7}};
  c.reference_phase = 1;
  c.sound_speed = 20;
  c.background_pressure = 100;
  c.gravity.assign(D, 0.0);
  c.gravity[D - 1] = -9.81;
  RegionConfig all, top;
  all.shape = top.shape = RegionConfig::Shape::Box;
  all.min = top.min = c.domain_min;
  all.max = top.max = c.domain_max;
  top.min[D - 1] = 0.5 * side;
  all.phase = 0;
  top.phase = 1;
  c.regions = {all, top};
  return c;
}

// A solver of the case with random initial velocities (by particle id, so every solver of the
// case gets the same ones).
template <int D>
std::unique_ptr<CaseSolver<D, WendlandC2<D>>> moving_solver(const SimulationConfig& c) {
  auto s = std::make_unique<CaseSolver<D, WendlandC2<D>>>(c, cases::fill_fluid<D>(c), cases::fill_walls<D>(c));
  auto& f = s->fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::mt19937 rng(static_cast<unsigned>(f.id[i]) + 1);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int d = 0; d < D; ++d) f.v[i][d] = u(rng);
  }
  s->evaluate();
  return s;
}

// (field name, raw bytes) of every field of a particle set.
template <class Set>
std::vector<std::pair<std::string, std::string>> field_bytes(const Set& set) {
  std::vector<std::pair<std::string, std::string>> out;
  set.for_each_field([&](const FieldInfo& f, const auto& v) {
    out.emplace_back(std::string(f.name), std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0])));
  });
  return out;
}

// Names of the fields whose bytes differ (all of them if the sizes differ).
template <class Set>
std::vector<std::string> differing_fields(const Set& a, const Set& b) {
  const auto fa = field_bytes(a), fb = field_bytes(b);
  std::vector<std::string> bad;
  for (std::size_t k = 0; k < fa.size(); ++k)
    if (k >= fb.size() || fa[k].second != fb[k].second) bad.push_back(fa[k].first);
  return bad;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// N steps uninterrupted against N/2 steps, checkpoint file, restore into a new solver, N/2 steps.
template <int D>
void expect_restart_is_bit_identical(DensityMethod density, int n_steps, bool shifting = false) {
  const ScratchDir dir;
  SimulationConfig c = two_phase_box<D>(density);
  if (shifting) {  // one phase (shifting is for single-phase cases)
    c.phases.resize(1);
    c.reference_phase = 0;
    c.regions.resize(1);
    c.shifting = ShiftingKind::Fickian;
  }
  auto a = moving_solver<D>(c);
  for (int k = 0; k < n_steps; ++k) a->step();

  // Checkpoint at about half way, at a step whose lists were built at other positions than the
  // current ones (a restore that built them from the current positions would differ).
  auto b = moving_solver<D>(c);
  for (int k = 0; k < n_steps / 2; ++k) b->step();
  while (b->state().x_at_build == b->fluid().x) b->step();
  const auto at_checkpoint = b->state();
  const int first = static_cast<int>(at_checkpoint.steps);
  ASSERT_LT(first, n_steps - 5);
  // Particles changed order since the start.
  bool reordered = false;
  for (std::size_t i = 0; i < at_checkpoint.fluid.size(); ++i) reordered = reordered || at_checkpoint.fluid.id[i] != std::int64_t(i);
  EXPECT_TRUE(reordered);
  io::CheckpointInfo info;
  info.kernel = WendlandC2<D>::name;
  io::write_checkpoint<D>(dir / "checkpoint.h5", info, at_checkpoint);
  for (int k = first; k < n_steps; ++k) b->step();  // writing a checkpoint perturbs nothing

  auto r = std::make_unique<CaseSolver<D, WendlandC2<D>>>(c, cases::fill_fluid<D>(c), cases::fill_walls<D>(c));
  r->restore(io::read_checkpoint<D>(dir / "checkpoint.h5", WendlandC2<D>::name).state);
  EXPECT_EQ(r->time(), at_checkpoint.time);
  for (int k = first; k < n_steps; ++k) r->step();

  EXPECT_GT(a->list_builds(), at_checkpoint.list_builds) << "no neighbour-list rebuild after the checkpoint";
  for (const auto* s : {b.get(), r.get()}) {
    const char* which = s == b.get() ? "run that wrote the checkpoint" : "restored run";
    EXPECT_EQ(differing_fields(a->fluid(), s->fluid()), std::vector<std::string>{})
        << which << ": fluid fields differ: " << joined(differing_fields(a->fluid(), s->fluid()));
    EXPECT_EQ(differing_fields(a->walls(), s->walls()), std::vector<std::string>{}) << which << ": wall fields differ";
    EXPECT_EQ(a->time(), s->time()) << which;
    EXPECT_EQ(a->dt(), s->dt()) << which;
    EXPECT_EQ(a->steps(), s->steps()) << which;
    EXPECT_EQ(a->list_builds(), s->list_builds()) << which;
    EXPECT_EQ(a->step_limit(), s->step_limit()) << which;
  }

  // Control: the comparison sees a change of one velocity by 1e-12 of itself at the checkpoint.
  auto perturbed_state = at_checkpoint;
  perturbed_state.fluid.v[0][0] *= 1 + 1e-12;
  auto p = std::make_unique<CaseSolver<D, WendlandC2<D>>>(c, cases::fill_fluid<D>(c), cases::fill_walls<D>(c));
  p->restore(perturbed_state);
  for (int k = first; k < n_steps; ++k) p->step();
  EXPECT_FALSE(differing_fields(a->fluid(), p->fluid()).empty());
}

}  // namespace

TEST(Checkpoint, EveryFieldAndScalarRoundTripsExactly) {
  const ScratchDir dir;
  SimulationConfig c = two_phase_box<2>(DensityMethod::Continuity);
  auto s = moving_solver<2>(c);
  for (int k = 0; k < 7; ++k) s->step();
  auto st = s->state();
  ASSERT_GT(st.walls.size(), 0u);
  // Values a lossy format would change.
  st.fluid.drho[0] = -0.0;
  st.fluid.p[1] = 5e-324;
  st.fluid.rho[2] = 1.0 / 3.0;
  st.fluid.id[3] = std::int64_t(1) << 62;
  st.limit = StepLimit::BodyForce;
  io::CheckpointInfo info;
  info.kernel = "wendland_c2";
  info.parameters = "# parameters\nname = \"box \\\"1\\\"\"\n[time]\nend = 0.1\n\xc3\xa9\n";
  info.next_output_index = 17;
  info.threads = 3;
  io::write_checkpoint<2>(dir / "c.h5", info, st);
  EXPECT_EQ(io::test_support::count_temporary_files(dir.path()), 0);

  const auto back = io::read_checkpoint<2>(dir / "c.h5", "wendland_c2");
  EXPECT_EQ(field_bytes(back.state.fluid), field_bytes(st.fluid));
  EXPECT_EQ(field_bytes(back.state.walls), field_bytes(st.walls));
  EXPECT_EQ(back.state.x_at_build, st.x_at_build);
  EXPECT_EQ(back.state.time, st.time);
  EXPECT_EQ(back.state.dt, st.dt);
  EXPECT_EQ(back.state.dt_initial, st.dt_initial);
  EXPECT_EQ(back.state.steps, st.steps);
  EXPECT_EQ(back.state.list_builds, st.list_builds);
  EXPECT_EQ(back.state.limit, StepLimit::BodyForce);
  EXPECT_EQ(back.info.parameters, info.parameters);
  EXPECT_EQ(back.info.kernel, "wendland_c2");
  EXPECT_EQ(back.info.dim, 2);
  EXPECT_EQ(back.info.version, io::kCheckpointVersion);
  EXPECT_EQ(back.info.next_output_index, 17);
  EXPECT_EQ(back.info.threads, 3);
  const auto header = io::read_checkpoint_info(dir / "c.h5");
  EXPECT_EQ(header.parameters, info.parameters);

  // A second write keeps the first as the previous checkpoint.
  auto st2 = st;
  st2.time = 99;
  io::write_checkpoint<2>(dir / "c.h5", info, st2, dir / "c_prev.h5");
  EXPECT_EQ(io::read_checkpoint<2>(dir / "c.h5", "wendland_c2").state.time, 99);
  EXPECT_EQ(io::read_checkpoint<2>(dir / "c_prev.h5", "wendland_c2").state.time, st.time);
  EXPECT_EQ(io::test_support::count_temporary_files(dir.path()), 0);
}

TEST(Checkpoint, RestartIsBitIdentical2DSummation) { expect_restart_is_bit_identical<2>(DensityMethod::Summation, 80); }
TEST(Checkpoint, RestartIsBitIdentical2DContinuity) { expect_restart_is_bit_identical<2>(DensityMethod::Continuity, 80); }
TEST(Checkpoint, RestartIsBitIdentical2DShifting) { expect_restart_is_bit_identical<2>(DensityMethod::Summation, 80, true); }
TEST(Checkpoint, RestartIsBitIdentical3DContinuity) { expect_restart_is_bit_identical<3>(DensityMethod::Continuity, 40); }

namespace {

// The error message of f(), or "" if it does not throw sphase::Error.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint, BadFilesAreErrorsNamingTheFile) {
  const ScratchDir dir;
  const SimulationConfig c = two_phase_box<2>(DensityMethod::Summation);
  CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  io::CheckpointInfo info;
  info.kernel = "wendland_c2";
  const auto good = dir / "good.h5";
  io::write_checkpoint<2>(good, info, s.state());

  auto expect_error = [&](const std::filesystem::path& file, const std::string& msg, const std::string& needle) {
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  };
  const auto missing = dir / "missing.h5";
  expect_error(missing, error_of([&] { io::read_checkpoint_info(missing); }), "does not exist");

  const auto text = dir / "text.h5";
  std::ofstream(text) << "not a checkpoint\n";
  expect_error(text, error_of([&] { io::read_checkpoint_info(text); }), "not an HDF5 file");

  const auto truncated = dir / "truncated.h5";
  {
    const std::string bytes = io::test_support::read_text(good);
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  expect_error(truncated, error_of([&] { (void)io::read_checkpoint<2>(truncated, "wendland_c2"); }), "checkpoint");

  expect_error(good, error_of([&] { (void)io::read_checkpoint<3>(good, "wendland_c2"); }), "2-D run, but the case is 3-D");
  expect_error(good, error_of([&] { (void)io::read_checkpoint<2>(good, "cubic_spline"); }), "kernel 'wendland_c2'");

  // Another format version, and a file lacking a field.
  const auto st = s.state();
  std::vector<io::detail::ArrayRef> arrays;
  io::detail::add_arrays(arrays, "fluid", st.fluid);
  arrays.push_back({"fluid", "x_at_build", io::detail::Element::Float64, 2, st.x_at_build.size(), st.x_at_build.data()});
  io::detail::add_arrays(arrays, "walls", st.walls);
  io::CheckpointInfo v2 = info;
  v2.version = 2;
  v2.dim = 2;
  const auto newer = dir / "newer.h5";
  io::detail::write_checkpoint_file(newer, {}, v2, io::detail::Scalars{0, 1, 1, 0, 1, "acoustic"}, arrays);
  expect_error(newer, error_of([&] { io::read_checkpoint_info(newer); }), "format version 2");

  v2.version = io::kCheckpointVersion;
  std::erase_if(arrays, [](const io::detail::ArrayRef& a) { return a.group == "fluid" && a.name == "rho"; });
  const auto lacking = dir / "lacking.h5";
  io::detail::write_checkpoint_file(lacking, {}, v2, io::detail::Scalars{0, 1, 1, 0, 1, "acoustic"}, arrays);
  expect_error(lacking, error_of([&] { (void)io::read_checkpoint<2>(lacking, "wendland_c2", s.fluid().enabled()); }), "fluid/rho");
}
