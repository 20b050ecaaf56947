// sphase: command-line program. Subcommands: run, check, cases, validate, bench.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>
#include <system_error>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/engine/dispatch.hpp"
#include "sphase/run/runner.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/io/checkpoint.hpp"
#include "wait_policy.hpp"
#include "sphase/io/interrupt.hpp"
#include "sphase/io/output_folder.hpp"
#include "sphase/io/system_limits.hpp"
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

/// Builds the particles; a failure or Ctrl-C before the run starts leaves no empty folder behind.
template <int D, class K>
std::unique_ptr<CaseSolver<D, K>> build_solver(const SimulationConfig& cfg, io::OutputFolder* folder) {
  try {
    auto solver = std::make_unique<CaseSolver<D, K>>(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    if (io::interrupt_requested()) throw InterruptedError("interrupted while building the particles; nothing was written");
    return solver;
  } catch (...) {
    if (folder) folder->discard_if_unused();
    throw;
  }
}

/// A phase that no region places (or that later regions cover entirely) is probably a mistake.
template <class Solver>
void warn_empty_phases(const Solver& s, const SimulationConfig& c) {
  std::vector<std::size_t> count(c.phases.size(), 0);
  for (std::size_t i = 0; i < s.fluid().size(); ++i) ++count[static_cast<std::size_t>(s.fluid().phase[i])];
  for (std::size_t k = 0; k < c.phases.size(); ++k)
    if (count[k] == 0)
      std::fprintf(stderr, "sphase: warning: phase '%s' has no particle: no region places it, or later regions "
                           "cover all of it\n", excerpt(c.phases[k].name).c_str());
}

/// Combinations that run but are known not to give the right answer.
void warn_method_limits(const SimulationConfig& c) {
  if (c.scheme == SchemeKind::ProjectionPps && c.has_surface_tension())
    std::fprintf(stderr, "sphase: warning: scheme.name = \"isph_pps\" with surface tension: the non-incremental projection "
                         "does not hold the Laplace pressure jump (square droplet 80x80: -33 %%, +13 %% with the density "
                         "correction, no closer at 120x120; docs/validation.md); \"isph_gps\" holds it to 0.3 %%\n");
}

int run_case(const std::string& name, const std::vector<std::string>& sets, std::filesystem::path out, bool quiet,
             bool overwrite) {
  const auto file = io::resolve_case(name);
  auto lc = io::load_case(file, sets);
  if (out.empty()) out = std::filesystem::path("output") / lc.config.name;
  io::check_new_run_folder(out, overwrite);
  RunOptions opt{out, quiet, true, lc.resolved_toml};
  std::printf("sphase: case %s (%s), %d-D, output to %s, %d threads\n", lc.config.name.c_str(),
              file.string().c_str(), lc.config.dim, out.string().c_str(), omp_get_max_threads());
  std::fflush(stdout);
  io::OutputFolder folder(out);
  folder.create();
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    const auto solver_ptr = build_solver<D, K>(lc.config, &folder);
    CaseSolver<D, K>& solver = *solver_ptr;
    if (lc.config.projection_scheme())
      std::printf("sphase: %zu fluid particles, %zu wall particles, dt0 = %.4g, projection scheme %s (Poisson solver %s)\n",
                  solver.fluid().size(), solver.walls().size(), solver.dt(),
                  lc.config.scheme == SchemeKind::ProjectionGps ? "isph_gps" : "isph_pps", lc.config.projection.solver.c_str());
    else
      std::printf("sphase: %zu fluid particles, %zu wall particles, dt0 = %.4g, sound speed max = %.4g\n",
                  solver.fluid().size(), solver.walls().size(), solver.dt(), solver.max_sound_speed());
    warn_empty_phases(solver, lc.config);
    warn_method_limits(lc.config);
    if (overwrite) io::clear_run_outputs(out);  // the previous run's files, now that this one can start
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
  io::check_restart_folder(out, file, lc.config);
  io::OutputFolder folder(out);
  folder.create();
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    const auto ck = [&] {
      try {
        return io::read_checkpoint<D>(file, K::name, CaseSolver<D, K>::fluid_fields(lc.config),
                                       CaseSolver<D, K>::wall_fields(lc.config));
      } catch (...) {
        folder.discard_if_unused();
        throw;
      }
    }();
    const auto solver_ptr = build_solver<D, K>(lc.config, &folder);
    CaseSolver<D, K>& solver = *solver_ptr;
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
  std::string poisson;
  const RunResult r = dispatch(lc.config, [&]<int D, class K>() {
    CaseSolver<D, K> solver(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    RunOptions opt{"", true, false, ""};
    Runner<D, K> runner(solver, opt);
    const RunResult rr = runner.run();
    if (const ProjectionStats* st = solver.projection_stats(); st && st->solves > 0) {
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "bench poisson method=%s solves=%ld unknowns=%zu nonzeros=%zu iterations_per_solve=%.1f "
                    "max_residual=%.3g assemble_s_per_solve=%.4g setup_s_per_solve=%.4g solve_s_per_solve=%.4g\n",
                    lc.config.projection.solver.c_str(), st->solves, st->last_unknowns, st->last_nonzeros,
                    double(st->iterations) / double(st->solves), st->max_residual, st->assemble_seconds / double(st->solves),
                    st->setup_seconds / double(st->solves), st->solve_seconds / double(st->solves));
      poisson = buf;
    }
    return rr;
  });
  std::printf("bench case=%s dim=%d N_fluid=%zu N_wall=%zu threads=%d steps=%ld wall_s=%.3f "
              "steps_per_s=%.4g fluid_particle_steps_per_s=%.4g pair_interactions_per_s=%.4g\n",
              lc.config.name.c_str(), lc.config.dim, r.fluid_particles, r.wall_particles, omp_get_max_threads(),
              r.steps, r.wall_seconds, r.steps / r.wall_seconds, r.particle_steps_per_second, r.pairs_per_second);
  if (!poisson.empty()) std::fputs(poisson.c_str(), stdout);
  return 0;
}

// Reads the case (every error a run would report), builds its particles, prints what the run
// would be and estimates its wall time from a few timed steps. Writes nothing.
int check_case(const std::string& name, const std::vector<std::string>& sets, long probe_steps) {
  const auto file = io::resolve_case(name);
  auto lc = io::load_case(file, sets);
  const SimulationConfig& c = lc.config;
  dispatch(c, [&]<int D, class K>() {
    const auto solver_ptr = build_solver<D, K>(c, nullptr);
    CaseSolver<D, K>& s = *solver_ptr;
    warn_empty_phases(s, c);
    warn_method_limits(c);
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
                c.projection_scheme() ? "at rho0, pressure from the Poisson equation"
                                      : (c.equilibrium_start ? "in Laplace equilibrium (enclosed drops and bubbles at their surroundings' pressure plus the jump)"
                                                             : c.hydrostatic_start ? "hydrostatic" : "at rho0 (uniform pressure)"));
    if (c.projection_scheme()) {
      std::printf("  scheme %s%s: Poisson solver %s, tolerance %.3g, at most %d iterations (no sound speed)\n",
                  c.scheme == SchemeKind::ProjectionGps ? "isph_gps (gauge projection)" : "isph_pps (pressure projection)",
                  c.projection.density_correction ? " with the density correction" : "", c.projection.solver.c_str(),
                  c.projection.tolerance, c.projection.max_iterations);
      if (c.scheme == SchemeKind::ProjectionGps)
        std::printf("  pressure filter %.3g (same-phase average, every step)\n", c.projection.pressure_filter);
    }
    else
      std::printf("  scheme wcsph (Tait equation of state)\n");
    if (c.heat.enabled) {
      const char* buoyancy = c.heat.buoyancy == HeatConfig::Buoyancy::Boussinesq
                                 ? (c.heat.weight ? "boussinesq" : "boussinesq without the weight")
                                 : (c.heat.buoyancy == HeatConfig::Buoyancy::ReferenceDensity
                                        ? (c.heat.weight ? "reference_density" : "reference_density, hydrostatic weight split off")
                                        : "none");
      std::printf("  heat transfer%s: buoyancy %s, T_ref = %.6g", c.heat.conduction_only ? " (conduction only)" : "", buoyancy,
                  c.heat.reference_temperature);
      if (!c.heat.reference_temperature_gradient.empty()) {
        std::printf(" + (");
        for (std::size_t d = 0; d < c.heat.reference_temperature_gradient.size(); ++d)
          std::printf("%s%.6g", d ? ", " : "", c.heat.reference_temperature_gradient[d]);
        std::printf(")·x");
      }
      if (c.heat.rayleigh > 0) std::printf(", Ra = %.6g, Pr = %.6g (non-dimensional)", c.heat.rayleigh, c.heat.prandtl);
      std::printf("\n");
      for (const auto& ph : c.phases)
        std::printf("  phase %-12s k = %-9.4g c = %-9.4g beta = %-9.4g a = %.4g\n", ph.name.c_str(), ph.conductivity,
                    ph.heat_capacity, ph.expansion, ph.conductivity / (ph.density * ph.heat_capacity));
    }
    if (c.steady_tolerance > 0)
      std::printf("  ends at a steady state: kinetic-energy means over windows of %.4g within %.3g\n", c.steady_window,
                  c.steady_tolerance);
    double steps = c.t_end / s.dt();
    if (c.max_steps > 0) steps = std::min(steps, static_cast<double>(c.max_steps));
    std::printf("  dt0 = %.4g (%s limit), end time %.6g: about %.3g steps%s\n", s.dt(), step_limit_name(s.step_limit()),
                c.t_end, steps, c.max_steps > 0 && steps == static_cast<double>(c.max_steps) ? " (time.max_steps)" : "");
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < probe_steps; ++k) {
      if (io::interrupt_requested()) throw InterruptedError("interrupted during the probe steps; nothing was written");
      s.step();
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double per_step = el / static_cast<double>(std::max(probe_steps, 1L));
    const double minutes = per_step * steps / 60;
    // A run that would take longer than a year is a mistake in the case, not a plan.
    if (minutes > 60 * 24 * 365)
      throw Error(lc.source + ": the run would take about " + excerpt(std::to_string(minutes / (60 * 24 * 365)), 12) +
                  " years (" + std::to_string(static_cast<long long>(std::min(steps, 9e18))) + " steps of " +
                  std::to_string(per_step) + " s on " + std::to_string(omp_get_max_threads()) +
                  " threads); reduce time.end or the resolution, or bound the run with time.max_steps");
    std::printf("  %ld probe steps: %.3g s per step on %d threads; the run would take about %.3g min "
                "(the step size changes as the flow develops)\n",
                probe_steps, per_step, omp_get_max_threads(), minutes);
    return 0;
  });
  return 0;
}

/// The default thread count of run and validate: one thread per core that other work leaves
/// free (measured over 0.1 s at start-up), at least one. On a shared machine a thread that
/// shares its core with another process is preempted for whole time slices, far longer than a
/// step of a small case, and every thread waits for it at the next barrier: two threads beside
/// one busy process ran at 0.84 of one thread's speed (docs/performance.md). Results are
/// deterministic for a given thread count, which is printed and stored in checkpoints;
/// --threads N (or OMP_NUM_THREADS) fixes it.
void threads_for_shared_machine() {
  const int cores = io::available_cores();
  if (cores < 2) return;
  const double busy = io::busy_cores_of_others(0.1);
  if (busy < 0) return;
  const int held = static_cast<int>(std::floor(busy + 0.4));  // a core counts as held from 60 % busy
  const int threads = std::clamp(cores - held, 1, cores);
  if (threads == cores) return;
  std::printf("sphase: note: other work keeps %.1f of the %d cores busy: running on %d thread%s (--threads N to choose)\n",
              busy, cores, threads, threads == 1 ? "" : "s");
  omp_set_num_threads(threads);
}

/// A count given on the command line ("--threads 4"), or an Error naming the option.
long parse_count(const char* option, const std::string& text, long at_least) {
  long v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e || v < at_least)
    throw Error(std::string(option) + ": expected a whole number >= " + std::to_string(at_least) + ", got '" +
                excerpt(text, 40) + "'");
  return v;
}

const std::vector<std::string> kSubcommands{"run", "check", "cases", "validate", "bench"};

std::string subcommand_list() {
  std::string out;
  for (const auto& c : kSubcommands) out += (out.empty() ? "" : ", ") + c;
  return out;
}

/// The first word that is not an option must be a subcommand: name it if it is not one.
void check_subcommand(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads") {
      ++i;
      continue;
    }
    if (!a.empty() && a[0] == '-') continue;
    if (std::find(kSubcommands.begin(), kSubcommands.end(), a) == kSubcommands.end())
      throw Error("unknown subcommand '" + excerpt(a, 40) + "'; the subcommands are " + subcommand_list() +
                  " (see sphase --help)");
    return;
  }
}

/// Prints an error in at most three short lines: a message listing many problems shows the first.
void print_error(const std::string& message, const char* prefix = "sphase: error: ") {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= message.size()) {
    const auto nl = message.find('\n', start);
    const std::string line = message.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    if (!line.empty()) lines.push_back(line);
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  if (lines.empty()) lines.push_back("(no message)");
  std::size_t total = 0;
  for (const auto& l : lines) total += l.size() + 16;
  if (lines.size() <= 2 && total <= 460) {
    for (const auto& l : lines) std::fprintf(stderr, "%s%s\n", prefix, excerpt(l, 400).c_str());
    return;
  }
  std::fprintf(stderr, "%s%s\n", prefix, excerpt(lines[0], 380).c_str());
  if (lines.size() > 1)
    std::fprintf(stderr, "sphase: and %zu more problem%s like it; fix this one first\n", lines.size() - 1,
                 lines.size() > 2 ? "s" : "");
}

/// std::filesystem errors carry the library's wording: say which path and the system's reason.
std::string describe(const std::filesystem::filesystem_error& e) {
  std::string msg = "cannot use '" + excerpt(e.path1().string(), 100) + "'";
  if (!e.path2().empty()) msg += " or '" + excerpt(e.path2().string(), 100) + "'";
  return msg + ": " + e.code().message();
}

}  // namespace

int main(int argc, char** argv) {
  sphase::app::use_short_spin_by_default(argv);
  CLI::App app{"sphase: multiphase SPH for buoyancy-driven flows (Hu & Adams WCSPH)"};
  app.require_subcommand(1);
  std::string threads_arg;
  app.add_option("--threads", threads_arg, "number of OpenMP threads (default: all cores)");

  std::string case_name = kDefaultCase;
  std::vector<std::string> sets;
  std::string output;
  bool quiet = false;
  bool overwrite = false;
  std::string restart;
  auto* run = app.add_subcommand("run", "run a case file or a built-in case (default: rayleigh_taylor)");
  run->add_option("case", case_name, "case file or built-in case name");
  run->add_option("--restart", restart,
                  "continue a run from its checkpoint file (e.g. output/<case>/checkpoint.h5); no case is given then");
  run->add_option("--set", sets, "override a case key, e.g. --set time.end=2 (repeatable)");
  run->add_option("--output,-o", output, "output folder (default: output/<case name>)");
  run->add_flag("--overwrite", overwrite,
                "the output folder may hold an earlier run's results: delete its files (sphase's names only) first");
  run->add_flag("--quiet,-q", quiet, "no progress report");
  run->add_option("--threads", threads_arg, "number of OpenMP threads");

  std::string cname;
  std::vector<std::string> csets;
  std::string csteps_arg = "10";
  auto* check = app.add_subcommand("check", "read a case, build its particles, estimate the run time; writes nothing");
  check->add_option("case", cname, "case file or built-in case name")->required();
  check->add_option("--set", csets, "override a case key");
  check->add_option("--steps", csteps_arg, "timed probe steps for the estimate (default 10)");
  check->add_option("--threads", threads_arg, "number of OpenMP threads");

  app.add_subcommand("cases", "list the built-in cases");

  std::string vname;
  bool vlist = false;
  bool voverwrite = false;
  std::string voutput;
  std::vector<std::string> vsets;
  auto* val = app.add_subcommand("validate", "run a validation case against its reference");
  val->add_option("name", vname, "validation name (see --list)");
  val->add_flag("--list", vlist, "list the validations");
  val->add_option("--output,-o", voutput, "output folder (default: output/validate/<name>)");
  val->add_flag("--overwrite", voverwrite, "the output folder may hold an earlier run's results: delete them first");
  val->add_option("--set", vsets, "override a case key (e.g. particles.resolution=120)");
  val->add_option("--threads", threads_arg, "number of OpenMP threads");

  std::string bname = kDefaultCase;
  std::string bsteps_arg = "50";
  std::vector<std::string> bsets;
  auto* bench = app.add_subcommand("bench", "measure throughput (particle-steps/s, pairs/s) on a case");
  bench->add_option("case", bname, "case file or built-in case name");
  bench->add_option("--steps", bsteps_arg, "number of time steps to time");
  bench->add_option("--set", bsets, "override a case key");
  bench->add_option("--threads", threads_arg, "number of OpenMP threads");

  try {
    check_subcommand(argc, argv);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::RequiredError& e) {
      if (app.get_subcommands().empty())
        throw Error("a subcommand is required: one of " + subcommand_list() + " (see sphase --help)");
      throw Error(excerpt(e.what(), 200) + " (see sphase --help)");
    } catch (const CLI::ParseError& e) {
      throw Error(excerpt(e.what(), 200) + " (see sphase --help)");
    }
    if (!threads_arg.empty()) {
      long threads = parse_count("--threads", threads_arg, 1);
      const int cores = io::available_cores();
      if (threads > cores) {
        std::fprintf(stderr, "sphase: warning: --threads %ld is more than the %d cores this process may use; using %d\n",
                     threads, cores, cores);
        threads = cores;
      }
      omp_set_num_threads(static_cast<int>(threads));
    }
    else if ((run->parsed() || val->parsed()) && std::getenv("OMP_NUM_THREADS") == nullptr)
      threads_for_shared_machine();
    // run and check stop at Ctrl-C/SIGTERM themselves (state written, or nothing written during
    // the particle build); the other subcommands keep the default (the process ends).
    if (run->parsed() || check->parsed()) io::install_interrupt_handler();
    if ((run->parsed() && run->count("--output") > 0 && output.empty()) ||
        (val->parsed() && val->count("--output") > 0 && voutput.empty()))
      throw Error("--output: the folder name is empty");
    if (run->parsed() && !restart.empty()) {
      if (run->count("case") > 0)
        throw Error("give either a case or --restart CHECKPOINT, not both (the case of a restart is stored in the checkpoint)");
      if (overwrite)
        throw Error("--overwrite cannot be combined with --restart: a restart continues the folder of its checkpoint");
      return run_restart(restart, sets, output, quiet);
    }
    if (run->parsed()) return run_case(case_name, sets, output, quiet, overwrite);
    if (check->parsed()) return check_case(cname, csets, parse_count("--steps", csteps_arg, 0));
    if (app.got_subcommand("cases")) return list_cases();
    if (val->parsed()) {
      if (vlist || vname.empty()) return validation::list();
      const std::filesystem::path vout =
          voutput.empty() ? std::filesystem::path("output/validate") / vname : std::filesystem::path(voutput);
      io::check_new_run_folder(vout, voverwrite);
      if (voverwrite) io::clear_run_outputs(vout);
      return validation::run(vname, vout, vsets);
    }
    if (bench->parsed()) return bench_case(bname, bsets, parse_count("--steps", bsteps_arg, 1));
  } catch (const InterruptedError& e) {
    std::fprintf(stderr, "\nsphase: %s\n", e.what());
    return io::interrupt_exit_status();
  } catch (const InstabilityError& e) {
    std::fprintf(stderr, "\nsphase: error: %s\nsphase: the last state is in unstable_state.vtp in the output folder\n", e.what());
    return 3;
  } catch (const Error& e) {
    print_error(e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sphase: error: out of memory: the case needs more memory than this machine gives the "
                         "process; reduce particles.resolution (a run takes about 1 kB per fluid particle in 2-D "
                         "and 1.5 kB in 3-D, wall particles and neighbour lists included)\n");
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    print_error(describe(e));
    return 2;
  } catch (const std::exception& e) {
    print_error(std::string("internal error: ") + e.what());
    return 2;
  }
  return 0;
}
