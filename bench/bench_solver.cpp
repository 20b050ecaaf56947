// Google Benchmark of one WCSPH time step on built-in cases; items/s = fluid particle-steps/s.
// Pair interactions per second are reported as the counter "pairs/s".
#include <benchmark/benchmark.h>

#include "sphase/engine/dispatch.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/case_config.hpp"

namespace {

using namespace sphase;

void step_case(benchmark::State& state, const char* name, std::vector<std::string> sets) {
  auto lc = io::load_case(io::resolve_case(name), sets);
  dispatch(lc.config, [&]<int D, class K>() {
    CaseSolver<D, K> s(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    for (int i = 0; i < 3; ++i) s.step();  // warm up
    std::uint64_t pairs = 0;
    for (auto _ : state) {
      s.step();
      pairs += s.pair_count();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * s.fluid().size()));
    state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
    state.counters["N_fluid"] = static_cast<double>(s.fluid().size());
    return 0;
  });
}

void BM_RayleighTaylor_60x120(benchmark::State& s) { step_case(s, "rayleigh_taylor", {}); }

// RT 60x120 with 1 % of the particles inserted and 1 % removed in every step, as one queued
// batch (each copied particle's original removed, so the flow is that of the plain case): the
// cost of particles that come and go, against BM_RayleighTaylor_60x120.
void BM_RayleighTaylor_60x120_Insert1pc(benchmark::State& state) {
  auto lc = io::load_case(io::resolve_case("rayleigh_taylor"), {});
  CaseSolver<2, WendlandC2<2>> s(lc.config, cases::fill_fluid<2>(lc.config), cases::fill_walls<2>(lc.config));
  for (int i = 0; i < 3; ++i) s.step();
  const std::size_t n = s.fluid().size(), k = n / 100;
  std::uint64_t pairs = 0, step = 0;
  for (auto _ : state) {
    auto& batch = s.queued_changes();
    batch.remove.assign(n, 0);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = (j * 97 + step * 13) % n;
      if (batch.remove[i]) continue;
      batch.copy_from.push_back(i);
      batch.remove[i] = 1;
    }
    s.step();
    ++step;
    pairs += s.pair_count();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
  state.counters["list_builds"] = static_cast<double>(s.list_builds());
}
void BM_RayleighTaylor_120x240(benchmark::State& s) { step_case(s, "rayleigh_taylor", {"particles.resolution=120"}); }
void BM_DamBreak3D(benchmark::State& s) { step_case(s, "dam_break_3d", {}); }

// The square droplet (6400 particles, 80 x 80) with CSF surface tension, with the capillary
// stress, and without surface tension (the same passes as any case without it).
void BM_SquareDroplet_Csf(benchmark::State& s) { step_case(s, "square_droplet", {}); }
void BM_SquareDroplet_CapillaryStress(benchmark::State& s) {
  step_case(s, "square_droplet", {"interface.surface_tension_model=capillary_stress_hu_adams2006"});
}
void BM_SquareDroplet_NoTension(benchmark::State& s) { step_case(s, "square_droplet", {"interface.surface_tension[0].coefficient=0"}); }

BENCHMARK(BM_SquareDroplet_Csf)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SquareDroplet_CapillaryStress)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SquareDroplet_NoTension)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RayleighTaylor_60x120)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RayleighTaylor_60x120_Insert1pc)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RayleighTaylor_120x240)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DamBreak3D)->Unit(benchmark::kMillisecond)->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
