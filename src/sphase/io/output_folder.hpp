#pragma once
// The output-folder rule, checked before any particle is built or any file is written:
//
//  * A new run into a folder that already holds a run's results (files of sphase's own names:
//    parameters.toml, fluid.pvd, fluid_NNNNNN.vtp, walls.vtp, diagnostics.csv, checkpoint.h5,
//    checkpoint_prev.h5, unstable_state.vtp) is refused; with --overwrite those files (and only
//    those) are deleted first, so the folder never mixes two runs.
//  * A restart continues only the folder its checkpoint lies in, or writes into a folder that
//    holds no results; the folder's diagnostics.csv and fluid.pvd are read and checked first.
//  * The folder must be creatable and writable: a path that is a file, lies under a file, is
//    too long, loops through symbolic links or is not writable is an error naming the path and
//    the system's reason ("Not a directory", "Permission denied", ...).
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sphase/core/simulation_config.hpp"

namespace sphase::io {

/// Is `filename` (no directory) one of the names a run writes into its output folder, or a
/// temporary of one ("fluid.pvd.tmp.1234")?
bool is_run_output_name(std::string_view filename);

/// The run outputs (by name) in `dir`, sorted; empty if `dir` does not exist.
std::vector<std::filesystem::path> run_outputs_in(const std::filesystem::path& dir);

/// Checks, without writing anything, that `dir` is or can be made a writable folder.
void check_writable_folder(const std::filesystem::path& dir);

/// A new run into `dir`: writable, and holding no results unless `overwrite`.
void check_new_run_folder(const std::filesystem::path& dir, bool overwrite);

/// A restart from `checkpoint` into `dir`: writable; `dir` is the checkpoint's own folder or
/// holds no results; its diagnostics.csv (with the columns of `cfg`) and fluid.pvd can be
/// continued.
void check_restart_folder(const std::filesystem::path& dir, const std::filesystem::path& checkpoint,
                          const SimulationConfig& cfg);

/// Deletes the run outputs in `dir` (the previous run's files); other files are kept.
void clear_run_outputs(const std::filesystem::path& dir);

/// The columns of diagnostics.csv for a case.
/// The wall sides of a case (2 axis + 0 min / 1 max, and their names "x_min", ...), in the
/// order of their wall_heat_<side> columns.
std::vector<std::pair<int, std::string>> thermal_wall_sides(const SimulationConfig& cfg);

std::vector<std::string> diagnostics_columns(const SimulationConfig& cfg);

/// Creates the output folder (and missing parents) and remembers what it created, so that a
/// run that stops before writing anything (Ctrl-C or an error during the particle build)
/// leaves no empty folder behind.
class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path dir);
  /// Creates the folder; Error naming it and the reason if it cannot be created.
  void create();
  /// Removes the folders create() made, if they are still empty.
  void discard_if_unused() noexcept;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_;  // outermost last
};

}  // namespace sphase::io
