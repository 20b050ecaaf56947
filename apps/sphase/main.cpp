// sphase: command-line program. Subcommands: run, check, cases, validate, bench.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/core/error.hpp"
#include "sphase/engine/dispatch.hpp"
#include "sphase/run/runner.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/io/checkpoint.hpp"
#include "sphase/io/interrupt.hpp"
#include "sphase/validation_cases/validations.hpp"

namespace {

using namespace sphase;

const char* kDefaultCase = "rayleigh_taylor";

std::string first_comment_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("description", 0) == 0) {
      const auto q1 = line.find('"'), q2 = line.rfind('"');
      if (q1 != std::string::npos && q2 > q1) return line.substr(q1 + 1, q2 - q1 - 1);
    }
  }
  return "";
}

int list_cases() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(io::builtin_cases_dir()))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    std::printf("%-28s %s\n", f.stem().string().c_str(), first_comment_line(f).c_str());
  return 0;
}

void print_result(const RunResult& r, const std::filesystem::path& out) {
  std::printf("sphase: %s at t=%.6g after %ld steps in %.2f s: %zu fluid + %zu wall particles, "
              "%.4g fluid particle-steps/s, %.4g pair interactions/s\n",
              r.status == RunResult::Status::Completed ? "finished" : "interrupted", r.time, r.steps,
              r.wall_seconds, r.fluid_particles, r.wall_particles, r.particle_steps_per_second,
              r.pairs_per_second);
  if (!out.empty())
    std::printf("sphase: output in %s (open fluid.pvd in ParaView; diagnostics.csv, parameters.toml)\n",
                out.string().c_str());
}

int run_case(const std::string& name, const std::vector<std::string>& sets, std::filesystem::path out, bool quiet) {
  const auto file = io::resolve_case(name);
  auto lc = io::load_case(file, sets);
  if (out.empty()) out = std::filesystem::path("output") / lc.config.name;
  RunOptions opt{out, quiet, true, lc.resolved_toml};
  std::printf("sphase: case %s (%s), %d-D, output to %s, %d threads\n", lc.config.name.c_str(),
              file.string().c_str(), lc.config.dim, out.string().c_str(), omp_get_max_threads());
  io::install_interrupt_handler();
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    WcsphSolver<D, K> solver(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    std::printf("sphase: %zu fluid particles, %zu wall particles, dt0 = %.4g, sound speed max = %.4g\n",
                solver.fluid().size(), solver.walls().size(), solver.dt(), solver.max_sound_speed());
    Runner<D, K> runner(solver, opt);
    return runner.run();
  });
  print_result(r, out);
  if (lc.config.name == "rayleigh_taylor")
    std::printf("sphase: plot the interface against Grenier et al. (2009) with `sphase validate rayleigh_taylor`\n");
  return r.status == RunResult::Status::Interrupted ? io::interrupt_exit_status() : 0;
}

// Keys --set may change on a restart: when the run stops, what it writes, and how often.
// Anything else would make the continuation a different run from the one checkpointed.
const std::vector<std::string> kRestartKeys{"time.end", "time.max_steps", "output.interval", "output.diagnostics_interval",
                                            "output.checkpoint_interval", "output.checkpoint_wall_interval",
                                            "output.fields", "output.vtk",
                                            "stability.max_density_deviation", "stability.dt_collapse_factor"};

std::string override_key(const std::string& assignment) {
  const auto eq = assignment.find('=');
  std::string key = assignment.substr(0, eq);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  return key;
}

io::LoadedCase stored_case(const io::CheckpointInfo& info, const std::filesystem::path& file,
                           const std::vector<std::string>& sets) {
  const std::string source = file.string() + " (stored parameters)";
  auto read = [&](const std::vector<std::string>& s) {
    auto doc = io::CaseDocument::from_string(info.parameters, source);
    doc.apply_overrides(s);
    io::LoadedCase lc;
    lc.config = io::read_case(doc);
    lc.resolved_toml = doc.resolved_toml();
    lc.source = source;
    return lc;
  };
  const io::LoadedCase original = read({});
  io::LoadedCase lc = read(sets);
  // A case without [output] interval has the default end / 50: keep the run's interval when the
  // end time changes.
  bool interval_set = false;
  for (const auto& s : sets) interval_set = interval_set || override_key(s) == "output.interval";
  if (!interval_set && lc.config.output_interval != original.config.output_interval) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, original.config.output_interval);
    std::vector<std::string> with{"output.interval=" + std::string(buf, res.ptr)};
    with.insert(with.end(), sets.begin(), sets.end());
    lc = read(with);
    SPHASE_REQUIRE(lc.config.output_interval == original.config.output_interval, "internal: output interval not kept");
  }
  return lc;
}

int run_restart(const std::filesystem::path& file, const std::vector<std::string>& sets, std::filesystem::path out,
                bool quiet) {
  for (const auto& s : sets) {
    if (s.find('=') == std::string::npos) continue;  // malformed: reported by the case reader
    const std::string key = override_key(s);
    if (std::find(kRestartKeys.begin(), kRestartKeys.end(), key) == kRestartKeys.end()) {
      std::string allowed;
      for (const auto& k : kRestartKeys) allowed += (allowed.empty() ? "" : ", ") + k;
      throw Error("--set " + s + ": key '" + key + "' cannot be changed when restarting from '" + file.string() +
                  "' (the continuation would not be the checkpointed run); allowed: " + allowed);
    }
  }
  const io::CheckpointInfo info = io::read_checkpoint_info(file);
  if (info.parameters.empty())
    throw Error("checkpoint '" + file.string() + "' holds no case parameters, so it cannot be restarted from the command line");
  const io::LoadedCase lc = stored_case(info, file, sets);
  if (lc.config.dim != info.dim)
    throw Error("checkpoint '" + file.string() + "' holds a " + std::to_string(info.dim) + "-D run, but its stored parameters are " +
                std::to_string(lc.config.dim) + "-D (damaged file?)");
  if (out.empty()) out = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  io::install_interrupt_handler();
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    const auto ck = io::read_checkpoint<D>(file, K::name, WcsphSolver<D, K>::fluid_fields(lc.config),
                                           WcsphSolver<D, K>::wall_fields(lc.config));
    WcsphSolver<D, K> solver(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    try {
      solver.restore(ck.state);
    } catch (const Error& e) {
      throw Error("checkpoint '" + file.string() + "': " + e.what());
    }
    std::printf("sphase: case %s restarted from %s at t = %.6g (step %ld), %d-D, output to %s, %d threads\n",
                lc.config.name.c_str(), file.string().c_str(), solver.time(), solver.steps(), D, out.string().c_str(),
                omp_get_max_threads());
    if (ck.info.threads > 0 && ck.info.threads != omp_get_max_threads())
      std::printf("sphase: note: the checkpoint was written by a run with %d threads; with %d the continuation "
                  "differs from that run in the last bits (the symmetric passes sum per thread); use --threads %d "
                  "for a bit-identical continuation\n",
                  ck.info.threads, omp_get_max_threads(), ck.info.threads);
    if (solver.time() >= lc.config.t_end * (1 - 1e-9))
      std::printf("sphase: the checkpoint is at or past time.end = %.6g; continue with --set time.end=...\n",
                  lc.config.t_end);
    RunOptions opt{out, quiet, true, lc.resolved_toml, true, ck.info.next_output_index};
    Runner<D, K> runner(solver, opt);
    return runner.run();
  });
  print_result(r, out);
  return r.status == RunResult::Status::Interrupted ? io::interrupt_exit_status() : 0;
}

int bench_case(const std::string& name, std::vector<std::string> sets, long steps) {
  const auto file = io::resolve_case(name);
  sets.push_back("time.max_steps=" + std::to_string(steps));
  sets.push_back("output.vtk=false");
  auto lc = io::load_case(file, sets);
  lc.config.t_end = 1e30;
  lc.config.output_interval = 1e30;
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    WcsphSolver<D, K> solver(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    RunOptions opt{"", true, false, ""};
    Runner<D, K> runner(solver, opt);
    return runner.run();
  });
  std::printf("bench case=%s dim=%d N_fluid=%zu N_wall=%zu threads=%d steps=%ld wall_s=%.3f "
              "steps_per_s=%.4g fluid_particle_steps_per_s=%.4g pair_interactions_per_s=%.4g\n",
              lc.config.name.c_str(), lc.config.dim, r.fluid_particles, r.wall_particles, omp_get_max_threads(),
              r.steps, r.wall_seconds, r.steps / r.wall_seconds, r.particle_steps_per_second, r.pairs_per_second);
  return 0;
}

// Reads the case (every error a run would report), builds its particles, prints what the run
// would be and estimates its wall time from a few timed steps. Writes nothing.
int check_case(const std::string& name, const std::vector<std::string>& sets, long probe_steps) {
  const auto file = io::resolve_case(name);
  auto lc = io::load_case(file, sets);
  const SimulationConfig& c = lc.config;
  dispatch(c, [&]<int D, class K>() {
    WcsphSolver<D, K> s(c, cases::fill_fluid<D>(c), cases::fill_walls<D>(c));
    std::printf("sphase: case %s (%s) is valid\n", c.name.c_str(), file.string().c_str());
    std::vector<std::size_t> count(c.phases.size(), 0);
    for (std::size_t i = 0; i < s.fluid().size(); ++i) ++count[static_cast<std::size_t>(s.fluid().phase[i])];
    std::printf("  %d-D, dx = %.6g, h = %.6g (%.3g dx), kernel %s, density %s, pressure term %s\n", D, c.dx, s.kernel().h,
                c.h_over_dx, K::name, c.density == DensityMethod::Summation ? "summation" : "continuity",
                c.pressure_term == PressureTerm::DensityWeighted ? "density_weighted" : "hu_adams2006");
    for (std::size_t k = 0; k < c.phases.size(); ++k)
      std::printf("  phase %-12s %9zu particles  rho0 = %-9.6g gamma = %-4.3g c = %-9.4g nu = %.4g\n",
                  c.phases[k].name.c_str(), count[k], c.phases[k].density, c.phases[k].gamma, s.eos()[k].sound_speed(),
                  c.phases[k].viscosity / c.phases[k].density);
    std::printf("  walls %zu particles (%d layers); start %s\n", s.walls().size(), cases::wall_layer_count(c),
                c.hydrostatic_start ? "hydrostatic" : "at rho0 (uniform pressure)");
    std::printf("  dt0 = %.4g (%s limit), end time %.6g: about %.3g steps\n", s.dt(), step_limit_name(s.step_limit()),
                c.t_end, c.t_end / s.dt());
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < probe_steps; ++k) s.step();
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double per_step = el / static_cast<double>(std::max(probe_steps, 1L));
    std::printf("  %ld probe steps: %.3g s per step on %d threads; the run would take about %.3g min "
                "(the step size changes as the flow develops)\n",
                probe_steps, per_step, omp_get_max_threads(), per_step * c.t_end / s.dt() / 60);
    return 0;
  });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphase: multiphase SPH for buoyancy-driven flows (Hu & Adams WCSPH)"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "number of OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);

  std::string case_name = kDefaultCase;
  std::vector<std::string> sets;
  std::string output;
  bool quiet = false;
  std::string restart;
  auto* run = app.add_subcommand("run", "run a case file or a built-in case (default: rayleigh_taylor)");
  run->add_option("case", case_name, "case file or built-in case name");
  run->add_option("--restart", restart,
                  "continue a run from its checkpoint file (e.g. output/<case>/checkpoint.h5); no case is given then");
  run->add_option("--set", sets, "override a case key, e.g. --set time.end=2 (repeatable)");
  run->add_option("--output,-o", output, "output folder (default: output/<case name>)");
  run->add_flag("--quiet,-q", quiet, "no progress report");
  run->add_option("--threads", threads, "number of OpenMP threads")->check(CLI::PositiveNumber);

  std::string cname;
  std::vector<std::string> csets;
  long csteps = 10;
  auto* check = app.add_subcommand("check", "read a case, build its particles, estimate the run time; writes nothing");
  check->add_option("case", cname, "case file or built-in case name")->required();
  check->add_option("--set", csets, "override a case key");
  check->add_option("--steps", csteps, "timed probe steps for the estimate (default 10)")->check(CLI::NonNegativeNumber);
  check->add_option("--threads", threads, "number of OpenMP threads")->check(CLI::PositiveNumber);

  app.add_subcommand("cases", "list the built-in cases");

  std::string vname;
  bool vlist = false;
  std::string voutput;
  std::vector<std::string> vsets;
  auto* val = app.add_subcommand("validate", "run a validation case against its reference");
  val->add_option("name", vname, "validation name (see --list)");
  val->add_flag("--list", vlist, "list the validations");
  val->add_option("--output,-o", voutput, "output folder (default: output/validate/<name>)");
  val->add_option("--set", vsets, "override a case key (e.g. particles.resolution=120)");
  val->add_option("--threads", threads, "number of OpenMP threads")->check(CLI::PositiveNumber);

  std::string bname = kDefaultCase;
  long bsteps = 50;
  std::vector<std::string> bsets;
  auto* bench = app.add_subcommand("bench", "measure throughput (particle-steps/s, pairs/s) on a case");
  bench->add_option("case", bname, "case file or built-in case name");
  bench->add_option("--steps", bsteps, "number of time steps to time")->check(CLI::PositiveNumber);
  bench->add_option("--set", bsets, "override a case key");
  bench->add_option("--threads", threads, "number of OpenMP threads")->check(CLI::PositiveNumber);

  CLI11_PARSE(app, argc, argv);
  if (threads > 0) omp_set_num_threads(threads);
  try {
    if (run->parsed() && !restart.empty()) {
      if (run->count("case") > 0)
        throw Error("give either a case or --restart CHECKPOINT, not both (the case of a restart is stored in the checkpoint)");
      return run_restart(restart, sets, output, quiet);
    }
    if (run->parsed()) return run_case(case_name, sets, output, quiet);
    if (check->parsed()) return check_case(cname, csets, csteps);
    if (app.got_subcommand("cases")) return list_cases();
    if (val->parsed()) {
      if (vlist || vname.empty()) return validation::list();
      return validation::run(vname, voutput.empty() ? std::filesystem::path("output/validate") / vname
                                                   : std::filesystem::path(voutput), vsets);
    }
    if (bench->parsed()) return bench_case(bname, bsets, bsteps);
  } catch (const InstabilityError& e) {
    std::fprintf(stderr, "\nsphase: error: %s\nsphase: the last state is in unstable_state.vtp in the output folder\n", e.what());
    return 3;
  } catch (const Error& e) {
    std::fprintf(stderr, "sphase: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sphase: error: out of memory: the case needs more memory than this machine gives the "
                         "process; reduce particles.resolution (a run takes about 1 kB per fluid particle in 2-D "
                         "and 1.5 kB in 3-D, wall particles and neighbour lists included)\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphase: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
