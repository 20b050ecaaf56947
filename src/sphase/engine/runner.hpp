#pragma once
// Drives a solver to its end time: output series (.vtp + .pvd), diagnostics.csv, progress,
// Ctrl-C (writes the state, reports Interrupted) and instabilities (writes the last state,
// then rethrows with the diagnostic).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "sphase/diagnostics/global_summary.hpp"
#include "sphase/engine/wcsph_solver.hpp"
#include "sphase/io/atomic_file.hpp"
#include "sphase/io/csv_log.hpp"
#include "sphase/io/interrupt.hpp"
#include "sphase/io/particle_output.hpp"
#include "sphase/io/progress.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase {

struct RunOptions {
  std::filesystem::path output_dir;
  bool quiet = false;
  bool write_files = true;
  std::string resolved_parameters;   // written to parameters.toml in the output folder
};

struct RunResult {
  enum class Status { Completed, Interrupted } status = Status::Completed;
  Real time = 0;
  long steps = 0;
  double wall_seconds = 0;
  std::size_t fluid_particles = 0, wall_particles = 0;
  double particle_steps_per_second = 0;   // fluid particles × steps / wall time
  double pairs_per_second = 0;            // neighbour pairs visited in all passes / wall time
};

template <int D, class Kernel>
class Runner {
 public:
  using Solver = WcsphSolver<D, Kernel>;
  using Observer = std::function<void(const Solver&)>;

  Runner(Solver& solver, RunOptions options) : s_(solver), opt_(std::move(options)) {}

  /// Runs to the case's end time; `on_output` sees the solver at t = 0 and every output time.
  RunResult run(const Observer& on_output = {}) {
    const SimulationConfig& cfg = s_.config();
    if (opt_.write_files) open_outputs();
    io::Progress progress(cfg.t_end, opt_.quiet);
    const Real out_dt = cfg.output_interval;
    const Real diag_dt = cfg.diagnostics_interval > 0 ? cfg.diagnostics_interval : out_dt;
    long out_index = 0, diag_index = 0;
    auto output_now = [&] {
      if (opt_.write_files) write_state(out_index);
      if (diag_) diag_->flush();
      if (on_output) on_output(s_);
      ++out_index;
    };
    output_now();
    write_diagnostics();
    ++diag_index;

    const auto start = std::chrono::steady_clock::now();
    const long first_step = s_.steps();
    std::uint64_t pairs = 0;
    RunResult r;
    const Real eps = 1e-9 * cfg.t_end;
    try {
      while (s_.time() < cfg.t_end - eps && (cfg.max_steps <= 0 || s_.steps() - first_step < cfg.max_steps)) {
        const Real next_out = std::min(cfg.t_end, out_index * out_dt);
        const Real next_diag = std::min(cfg.t_end, diag_index * diag_dt);
        s_.clip_dt_to(std::min(next_out, next_diag));
        s_.step();
        pairs += s_.pair_count();
        const bool at_diag = s_.time() >= next_diag - eps;
        const bool at_out = s_.time() >= next_out - eps;
        if (at_out) output_now();
        if (at_diag || at_out) {
          write_diagnostics();
          if (at_diag) ++diag_index;
        }
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress.update(s_.time(), s_.steps(), s_.dt(),
                        el > 0 ? double(s_.fluid().size()) * double(s_.steps() - first_step) / el : 0);
        if (io::interrupt_requested()) {
          if (!at_out) {
            if (!at_diag) write_diagnostics();
            output_now();
          }
          r.status = RunResult::Status::Interrupted;
          break;
        }
      }
    } catch (const InstabilityError&) {
      progress.finish();
      if (opt_.write_files) {
        write_vtp(opt_.output_dir / "unstable_state.vtp");  // written even with vtk = false
        write_diagnostics();
        diag_->flush();
      }
      throw;
    }
    progress.finish();
    if (opt_.write_files && diag_) diag_->flush();
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.time = s_.time();
    r.steps = s_.steps() - first_step;
    r.fluid_particles = s_.fluid().size();
    r.wall_particles = s_.walls().size();
    if (r.wall_seconds > 0) {
      r.particle_steps_per_second = double(r.fluid_particles) * double(r.steps) / r.wall_seconds;
      r.pairs_per_second = double(pairs) / r.wall_seconds;
    }
    return r;
  }

 private:
  void open_outputs() {
    std::filesystem::create_directories(opt_.output_dir);
    if (!opt_.resolved_parameters.empty())
      io::write_file_atomic(opt_.output_dir / "parameters.toml", opt_.resolved_parameters);
    const auto& w = s_.walls();
    io::write_vtp(opt_.output_dir / "walls.vtp", reinterpret_cast<const double*>(w.x.data()), D, w.size(),
                  io::wall_vtk_arrays(w), s_.time());
    pvd_.emplace(opt_.output_dir / "fluid.pvd");
    std::vector<std::string> cols{"time", "dt", "step", "kinetic_energy", "total_mass"};
    const char* axes[] = {"x", "y", "z"};
    for (int d = 0; d < D; ++d) cols.push_back(std::string("momentum_") + axes[d]);
    cols.push_back("max_speed");
    for (const auto& ph : s_.config().phases) cols.push_back("max_density_deviation_" + ph.name);
    diag_.emplace(opt_.output_dir / "diagnostics.csv", cols);
  }

  void write_vtp(const std::filesystem::path& file) {
    const auto& f = s_.fluid();
    io::write_vtp(file, reinterpret_cast<const double*>(f.x.data()), D, f.size(),
                  io::fluid_vtk_arrays(f, s_.config().output_fields), s_.time());
  }

  void write_state(long index) {
    if (!s_.config().write_vtk) return;
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%06ld.vtp", index);
    write_vtp(opt_.output_dir / name);
    pvd_->add(s_.time(), name);
  }

  void write_diagnostics() {
    if (!opt_.write_files) return;
    const auto sum = summarise(s_.fluid(), s_.eos());
    std::vector<double> row{s_.time(), s_.dt(), double(s_.steps()), sum.kinetic_energy, sum.mass};
    for (int d = 0; d < D; ++d) row.push_back(sum.momentum[d]);
    row.push_back(sum.max_speed);
    for (Real dev : sum.max_density_deviation) row.push_back(dev);
    diag_->row(row);
  }

  Solver& s_;
  RunOptions opt_;
  std::optional<io::PvdSeries> pvd_;
  std::optional<io::CsvLog> diag_;
};

}  // namespace sphase
