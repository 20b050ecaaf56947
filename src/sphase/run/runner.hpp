#pragma once
// Drives a solver to its end time: output series (.vtp + .pvd), diagnostics.csv, checkpoints
// (checkpoint.h5 every checkpoint_interval of simulated time and every checkpoint_wall_interval
// of wall-clock time, on Ctrl-C/SIGTERM and at the end; the one before is kept as
// checkpoint_prev.h5), progress, Ctrl-C/SIGTERM (writes the state, reports Interrupted) and
// instabilities (writes the last state, keeps the last good checkpoint, then rethrows with the
// diagnostic). A run restored from a checkpoint continues the series of its output folder.
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "sphase/diagnostics/global_summary.hpp"
#include "sphase/diagnostics/wall_heat_flux.hpp"
#include "sphase/diagnostics/interface_summary.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/atomic_file.hpp"
#include "sphase/io/checkpoint.hpp"
#include "sphase/io/csv_log.hpp"
#include "sphase/io/interrupt.hpp"
#include "sphase/io/output_folder.hpp"
#include "sphase/io/particle_output.hpp"
#include "sphase/io/progress.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase {

struct RunOptions {
  std::filesystem::path output_dir;
  bool quiet = false;
  bool write_files = true;
  std::string resolved_parameters;   // written to parameters.toml in the output folder
  // The solver was restored from a checkpoint: continue the output folder's fluid.pvd and
  // diagnostics.csv (entries after the restored time are dropped), numbering the next
  // fluid_NNNNNN.vtp `next_output_index`.
  bool restart = false;
  long next_output_index = 0;
};

struct RunResult {
  enum class Status { Completed, Interrupted } status = Status::Completed;
  Real time = 0;
  long steps = 0;
  double wall_seconds = 0;
  std::size_t fluid_particles = 0, wall_particles = 0;
  double particle_steps_per_second = 0;   // fluid particles × steps / wall time
  double pairs_per_second = 0;            // neighbour pairs visited in all passes / wall time
  bool steady = false;                    // ended by the steady-state test (time.steady_tolerance)
};

template <int D, class Kernel>
class Runner {
 public:
  using Solver = CaseSolver<D, Kernel>;
  using Observer = std::function<void(const Solver&)>;

  Runner(Solver& solver, RunOptions options) : s_(solver), opt_(std::move(options)) {}

  /// Runs to the case's end time; `on_output` sees the solver at t = 0 and every output time.
  RunResult run(const Observer& on_output = {}) {
    const SimulationConfig& cfg = s_.config();
    if (opt_.write_files) open_outputs();
    io::Progress progress(cfg.t_end, opt_.quiet);
    const Real out_dt = cfg.output_interval;
    const Real diag_dt = cfg.diagnostics_interval > 0 ? cfg.diagnostics_interval : out_dt;
    const Real ckpt_dt = cfg.checkpoint_interval;
    const Real eps = 1e-9 * cfg.t_end;
    // Output, diagnostics and checkpoint times are multiples of their intervals; out_index etc.
    // count the multiples already reached, file_index_ the output files.
    long out_index = 0, diag_index = 0;
    file_index_ = opt_.restart ? opt_.next_output_index : 0;
    auto output_now = [&] {
      if (opt_.write_files) write_state();
      ++file_index_;
      if (diag_) diag_->flush();
      if (on_output) on_output(s_);
      ++out_index;
    };
    if (opt_.restart) {  // the restored state is already in the series
      out_index = next_multiple(s_.time(), out_dt, eps);
      diag_index = next_multiple(s_.time(), diag_dt, eps);
    } else {
      output_now();
      write_diagnostics();
      ++diag_index;
    }
    long ckpt_index = ckpt_dt > 0 ? next_multiple(s_.time(), ckpt_dt, eps) : 0;
    checkpoint_step_ = opt_.restart ? s_.steps() : -1;

    const auto start = std::chrono::steady_clock::now();
    auto last_ckpt_wall = start;
    const long first_step = s_.steps();
    std::uint64_t pairs = 0;
    RunResult r;
    try {
      while (s_.time() < cfg.t_end - eps && (cfg.max_steps <= 0 || s_.steps() - first_step < cfg.max_steps)) {
        const Real next_out = scheduled_time(out_index, out_dt, cfg.t_end, eps);
        const Real next_diag = scheduled_time(diag_index, diag_dt, cfg.t_end, eps);
        s_.clip_dt_to(std::min(next_out, next_diag));
        s_.step();
        pairs += s_.pair_count();
        const bool at_diag = s_.time() >= next_diag - eps;
        const bool at_out = s_.time() >= next_out - eps;
        if (at_out) output_now();
        if (at_diag || at_out) {
          write_diagnostics();
          if (at_diag) ++diag_index;
          if (at_diag && steady_now()) {
            if (!at_out) output_now();
            r.steady = true;
            break;
          }
        }
        if (ckpt_dt > 0 && s_.time() >= ckpt_index * ckpt_dt - eps) {
          write_checkpoint();
          ckpt_index = next_multiple(s_.time(), ckpt_dt, eps);
          last_ckpt_wall = std::chrono::steady_clock::now();
        }
        if (cfg.checkpoint_wall_interval > 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - last_ckpt_wall).count() >=
                cfg.checkpoint_wall_interval) {
          write_checkpoint();  // wall-clock insurance for long runs; never changes the run
          last_ckpt_wall = std::chrono::steady_clock::now();
        }
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress.update(s_.time(), s_.steps(), s_.dt(), step_limit_name(s_.step_limit()),
                        el > 0 ? double(s_.fluid().size()) * double(s_.steps() - first_step) / el : 0);
        if (io::interrupt_requested()) {
          if (!at_out) {
            if (!at_diag) write_diagnostics();
            output_now();
          }
          write_checkpoint();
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
    } catch (const Error& e) {  // an output could not be written (full disk, ...): keep the state if possible
      progress.finish();
      throw Error(std::string(e.what()) + keep_state_after_failure());
    }
    progress.finish();
    write_checkpoint();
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
  /// k · interval, or the end time if that is earlier. A multiple within eps of the end time
  /// (0.15 against 3 × 0.05 = 0.15000000000000002) is kept, so that a run ending there takes
  /// the same steps as one that continues past it (a restart to a later end time).
  static Real scheduled_time(long k, Real interval, Real t_end, Real eps) {
    const Real t = k * interval;
    return std::abs(t - t_end) <= eps ? t : std::min(t_end, t);
  }

  /// Smallest k >= 0 with t < k * interval - eps: the next multiple of the interval that a run
  /// at time t has not reached (the test the run loop applies).
  static long next_multiple(Real t, Real interval, Real eps) {
    long k = std::max(0L, static_cast<long>(std::floor(t / interval)) - 1);
    while (t >= k * interval - eps) ++k;
    return k;
  }

  void open_outputs() {
    std::filesystem::create_directories(opt_.output_dir);
    if (!opt_.resolved_parameters.empty())
      io::write_file_atomic(opt_.output_dir / "parameters.toml", opt_.resolved_parameters);
    const auto& w = s_.walls();
    if (!opt_.restart || !std::filesystem::exists(opt_.output_dir / "walls.vtp"))
      io::write_vtp(opt_.output_dir / "walls.vtp", reinterpret_cast<const double*>(w.x.data()), D, w.size(),
                    io::wall_vtk_arrays(w), s_.time());
    // On a restart, entries after the restored time (up to the tolerance of the time tests,
    // which also covers the 10 digits of diagnostics.csv) are written again by this run.
    const Real keep_until = s_.time() + 1e-9 * s_.config().t_end;
    const auto pvd_file = opt_.output_dir / "fluid.pvd";
    if (opt_.restart && std::filesystem::exists(pvd_file)) {
      pvd_.emplace(io::PvdSeries::load(pvd_file));
      pvd_->truncate_after(keep_until);
    } else {
      pvd_.emplace(pvd_file);
    }
    const std::vector<std::string> cols = io::diagnostics_columns(s_.config());  // one list, also checked before a restart
    const auto csv_file = opt_.output_dir / "diagnostics.csv";
    if (opt_.restart && std::filesystem::exists(csv_file)) {
      diag_.emplace(io::CsvLog::load(csv_file));
      SPHASE_REQUIRE(diag_->columns() == cols, "cannot continue '" << csv_file.string()
                                                   << "' after the restart: its columns are not those of this case");
      diag_->truncate_after(keep_until);
      diag_->flush();
    } else {
      diag_.emplace(csv_file, cols);
    }
  }

  /// After a failed write: a checkpoint of the current state if one can still be written.
  std::string keep_state_after_failure() {
    if (!opt_.write_files) return "";
    try {
      write_checkpoint();
      return "; the state at t = " + std::to_string(s_.time()) + " is in checkpoint.h5";
    } catch (const Error&) {
      std::error_code ec;
      return std::filesystem::exists(opt_.output_dir / "checkpoint.h5", ec)
                 ? "; no new checkpoint could be written, the last one is kept"
                 : "; no checkpoint could be written";
    }
  }

  /// checkpoint.h5 in the output folder (the previous one becomes checkpoint_prev.h5); once per step.
  void write_checkpoint() {
    if (!opt_.write_files || checkpoint_step_ == s_.steps()) return;
    if (diag_) diag_->flush();  // the rows up to the checkpoint are on disk with it
    io::CheckpointInfo info;
    info.kernel = Kernel::name;
    info.parameters = opt_.resolved_parameters;
    info.next_output_index = file_index_;
    info.threads = omp_get_max_threads();
    io::write_checkpoint<D>(opt_.output_dir / "checkpoint.h5", info, s_.state(), opt_.output_dir / "checkpoint_prev.h5");
    checkpoint_step_ = s_.steps();
  }

  void write_vtp(const std::filesystem::path& file) {
    const auto& f = s_.fluid();
    io::write_vtp(file, reinterpret_cast<const double*>(f.x.data()), D, f.size(),
                  io::fluid_vtk_arrays(f, s_.config().output_fields), s_.time());
  }

  void write_state() {
    if (!s_.config().write_vtk) return;
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%06ld.vtp", file_index_);
    write_vtp(opt_.output_dir / name);
    pvd_->add(s_.time(), name);
    if constexpr (D == 2) {
      if (s_.config().phases.size() > 1) {  // the colour-0.5 contour of the phase of smallest volume
        std::snprintf(name, sizeof name, "interface_%06ld.csv", file_index_);
        write_interface_contour(opt_.output_dir / name);
      }
      std::vector<char> melts;
      for (const auto& ph : s_.config().phases) melts.push_back(ph.changes_phase() ? 1 : 0);
      if (std::find(melts.begin(), melts.end(), 1) != melts.end()) {  // the f_l = 0.5 contour of the phases that melt
        std::snprintf(name, sizeof name, "front_%06ld.csv", file_index_);
        write_segments(opt_.output_dir / name, melting_front_contour(s_.fluid(), s_.fluid_cells(), s_.kernel(), melts, s_.box(),
                                                                     0.5 * s_.config().dx));
      }
    }
  }

  void write_interface_contour(const std::filesystem::path& file) {
    const auto& f = s_.fluid();
    std::vector<Real> volume(s_.config().phases.size(), 0);
    for (std::size_t i = 0; i < f.size(); ++i) volume[static_cast<std::size_t>(f.phase[i])] += f.vol[i];
    int phase = 0;
    for (std::size_t k = 0; k < volume.size(); ++k)
      if (volume[k] > 0 && (volume[static_cast<std::size_t>(phase)] <= 0 || volume[k] < volume[static_cast<std::size_t>(phase)]))
        phase = static_cast<int>(k);
    write_segments(file, colour_contour(f, s_.fluid_cells(), s_.kernel(), phase, s_.box(), 0.5 * s_.config().dx));
  }

  static void write_segments(const std::filesystem::path& file, const std::vector<Segment2>& segs) {
    io::write_file_atomic(file, [&](std::ostream& os) {
      os << "x0,y0,x1,y1\n";
      char buf[128];
      for (const auto& sg : segs) {
        std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g\n", sg.a[0], sg.a[1], sg.b[0], sg.b[1]);
        os << buf;
      }
    });
  }

  void write_diagnostics() {
    if (!opt_.write_files) return;
    const auto sum = summarise(s_.fluid(), s_.eos());
    std::vector<double> row{s_.time(), s_.dt(), double(s_.steps()), sum.kinetic_energy, sum.mass};
    for (int d = 0; d < D; ++d) row.push_back(sum.momentum[d]);
    row.push_back(sum.max_speed);
    for (Real dev : sum.max_density_deviation) row.push_back(dev);
    if (s_.config().heat.enabled) {
      row.push_back(sum.heat);
      // The heat taken in since t = 0: total_heat minus its initial value where the energy balances.
      row.push_back(s_.heat_in());
      // Heat into the fluid through each wall side [W] (per unit depth in 2-D): minus the heat
      // the side's wall particles take from it (diagnostics/wall_heat_flux.hpp).
      std::vector<Real> k;
      for (const auto& ph : s_.config().phases) k.push_back(ph.conductivity);  // (a particle's own k where it has one)
      const Real h = s_.kernel().h;
      const auto inflow = wall_heat_inflow<D>(s_.fluid(), s_.walls(), s_.fluid_cells(), s_.kernel(), k, 1e-4 * h * h,
                                                ConductionClearyMonaghan1999::volume_scale2<D>(s_.kernel(), s_.config().dx));
      std::array<double, 6> by_side{};
      for (std::size_t w = 0; w < inflow.size(); ++w)
        if (s_.walls().thermal_side[w] >= 0) by_side[static_cast<std::size_t>(s_.walls().thermal_side[w])] -= inflow[w];
      for (const auto& side : io::thermal_wall_sides(s_.config())) row.push_back(by_side[static_cast<std::size_t>(side.first)]);
      // Of the phases that melt: the liquid share of each one's mass, Σ m f_l / Σ m, and the
      // fluid's enthalpy split into its latent part Σ m L f_l and the rest (sensible) [J].
      const auto& phases = s_.config().phases;
      std::vector<double> liquid(phases.size(), 0), mass(phases.size(), 0);
      double latent = 0;
      bool melts = false;
      const auto& f = s_.fluid();  // f.liquid_fraction is held wherever a phase melts
      for (std::size_t i = 0; i < f.size(); ++i) {
        const auto q = static_cast<std::size_t>(f.phase[i]);
        if (!phases[q].changes_phase()) continue;
        liquid[q] += f.mass[i] * f.liquid_fraction[i];
        mass[q] += f.mass[i];
        latent += f.mass[i] * phases[q].latent_heat * f.liquid_fraction[i];
      }
      for (std::size_t q = 0; q < phases.size(); ++q)
        if (phases[q].changes_phase()) {
          row.push_back(mass[q] > 0 ? liquid[q] / mass[q] : 0.0);
          melts = true;
        }
      if (melts) {
        row.push_back(latent);
        row.push_back(sum.heat - latent);
      }
      if (s_.config().boiling.enabled) {  // engine/schemes/boiling.hpp; the counts and masses since t = 0
        const auto b = Boiling<D, Kernel>::summarise(s_.config(), f);
        const BoilingTally& t = s_.boiling_tally();
        for (double v : {b.vapour_mass, b.vapour_volume, t[BoilingTally::rate], t[BoilingTally::created], t[BoilingTally::absorbed],
                         t[BoilingTally::merged], t[BoilingTally::mass_created], t[BoilingTally::mass_absorbed], t[BoilingTally::latent],
                         b.energy, t[BoilingTally::reservoir]})
          row.push_back(v);
      }
    }
    if (s_.config().phases.size() > 1)
      append_interface_row(summarise_interface(s_.fluid(), s_.fluid_cells(), s_.kernel(), s_.box(),
                                               static_cast<int>(s_.config().phases.size()), s_.kernel().support(),
                                               0.5 * s_.config().dx),
                           row);
    diag_->row(row);
  }

  /// Steady-state test at each diagnostics time: the kinetic energy E is averaged over windows
  /// of time.steady_window; the run is steady when the means of the last three windows differ
  /// by less than time.steady_tolerance × the last one (window means, so that the small
  /// acoustic oscillations of a weakly compressible flow do not hide a steady state).
  bool steady_now() {
    const SimulationConfig& cfg = s_.config();
    if (cfg.steady_tolerance <= 0) return false;
    const Real t = s_.time();
    steady_sum_ += summarise(s_.fluid(), s_.eos()).kinetic_energy;
    steady_n_ += 1;
    if (steady_start_ < 0) steady_start_ = t;
    if (t < steady_start_ + cfg.steady_window * (1 - 1e-9)) return false;
    steady_means_.push_back(steady_sum_ / steady_n_);
    steady_sum_ = 0;
    steady_n_ = 0;
    steady_start_ = t;
    const std::size_t k = steady_means_.size();
    if (k < 3) return false;
    const Real m = steady_means_[k - 1], tol = cfg.steady_tolerance * std::abs(m);
    return m > 0 && std::abs(m - steady_means_[k - 2]) < tol && std::abs(steady_means_[k - 2] - steady_means_[k - 3]) < tol;
  }

  Solver& s_;
  RunOptions opt_;
  // Steady-state test: kinetic energy summed over the current window, window means.
  Real steady_start_ = -1, steady_sum_ = 0;
  long steady_n_ = 0;
  std::vector<Real> steady_means_;
  std::optional<io::PvdSeries> pvd_;
  std::optional<io::CsvLog> diag_;
  long file_index_ = 0;        // number of the next fluid_NNNNNN.vtp
  long checkpoint_step_ = -1;  // step of the last checkpoint written or restored
};

}  // namespace sphase
