// The output-folder rule; see output_folder.hpp.
#include "sphase/io/output_folder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/diagnostics/interface_summary.hpp"
#include "sphase/io/csv_log.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase::io {

namespace fs = std::filesystem;

namespace {

std::string shown(const fs::path& p) { return "'" + excerpt(p.string(), 100) + "'"; }

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_final_output_name(std::string_view name) {
  static const char* const fixed[] = {"parameters.toml", "fluid.pvd",     "walls.vtp",         "diagnostics.csv",
                                      "checkpoint.h5",   "checkpoint_prev.h5", "unstable_state.vtp"};
  for (const char* f : fixed)
    if (name == f) return true;
  // fluid_NNNNNN.vtp
  if (name.size() > 10 && name.starts_with("fluid_") && name.ends_with(".vtp"))
    return all_digits(name.substr(6, name.size() - 10));
  // interface_NNNNNN.csv (the colour-0.5 contour beside each snapshot of a 2-D case with interfaces)
  if (name.size() > 14 && name.starts_with("interface_") && name.ends_with(".csv"))
    return all_digits(name.substr(10, name.size() - 14));
  // front_NNNNNN.csv (the f_l = 0.5 contour beside each snapshot of a 2-D case where a phase melts)
  if (name.size() > 10 && name.starts_with("front_") && name.ends_with(".csv"))
    return all_digits(name.substr(6, name.size() - 10));
  return false;
}

fs::path parent_or_dot(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

bool is_run_output_name(std::string_view name) {
  if (is_final_output_name(name)) return true;
  // A temporary of one (written, then renamed; left behind only by a killed run).
  const auto tmp = name.rfind(".tmp.");
  return tmp != std::string_view::npos && all_digits(name.substr(tmp + 5)) && is_final_output_name(name.substr(0, tmp));
}

std::vector<fs::path> run_outputs_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (is_run_output_name(it->path().filename().string())) out.push_back(it->path());
  if (ec) throw Error("cannot list output folder " + shown(dir) + ": " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

void check_writable_folder(const fs::path& dir) {
  if (dir.empty()) throw Error("the output folder name is empty; give --output DIR");
  fs::path p = dir;
  for (int depth = 0; depth < 4096; ++depth) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        if (p == dir) throw Error("output folder " + shown(dir) + " exists and is not a folder (Not a directory)");
        throw Error("cannot create output folder " + shown(dir) + ": " + shown(p) + " is not a folder (Not a directory)");
      }
      if (::access(p.c_str(), W_OK | X_OK) != 0) {
        const std::string why = std::strerror(errno);
        if (p == dir) throw Error("output folder " + shown(dir) + " is not writable: " + why);
        throw Error("cannot create output folder " + shown(dir) + " in " + shown(p) + ": " + why);
      }
      return;
    }
    const int err = errno;
    if (err != ENOENT && err != ENOTDIR) throw Error("cannot use output folder " + shown(dir) + ": " + std::strerror(err));
    // Missing (or under a file): look at the parent, which is where the folder would be created.
    const fs::path up = parent_or_dot(p);
    if (up == p) break;
    p = up;
  }
  throw Error("cannot use output folder " + shown(dir) + ": no existing parent folder");
}

void check_new_run_folder(const fs::path& dir, bool overwrite) {
  check_writable_folder(dir);
  if (overwrite) return;
  const auto found = run_outputs_in(dir);
  if (found.empty()) return;
  throw Error("output folder " + shown(dir) + " already holds a run's results (" + found.front().filename().string() +
              (found.size() > 1 ? " and " + std::to_string(found.size() - 1) + " more" : std::string()) +
              "); choose another --output, or add --overwrite to delete that run's files first");
}

void check_restart_folder(const fs::path& dir, const fs::path& checkpoint, const SimulationConfig& cfg) {
  check_writable_folder(dir);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  const fs::path own = parent_or_dot(checkpoint);
  const bool is_own = fs::equivalent(dir, own, ec) && !ec;
  if (!is_own) {
    const auto found = run_outputs_in(dir);
    if (!found.empty())
      throw Error("output folder " + shown(dir) + " holds another run's results (" + found.front().filename().string() +
                  "); a restart from " + shown(checkpoint) + " continues only its own folder " + shown(own) +
                  " (the default) or writes into a folder without results");
    return;
  }
  // The series continues: what the run will load must load.
  const fs::path csv = dir / "diagnostics.csv";
  if (fs::exists(csv, ec)) {
    const CsvLog log = CsvLog::load(csv);
    if (log.columns() != diagnostics_columns(cfg))
      throw Error("cannot continue " + shown(csv) + " after the restart: its columns are not those of this case "
                  "(damaged, or written by another case)");
  }
  const fs::path pvd = dir / "fluid.pvd";
  if (fs::exists(pvd, ec)) (void)PvdSeries::load(pvd);
}

void clear_run_outputs(const fs::path& dir) {
  for (const fs::path& f : run_outputs_in(dir)) {
    std::error_code ec;
    fs::remove(f, ec);
    if (ec) throw Error("--overwrite: cannot delete " + shown(f) + " of the previous run: " + ec.message());
  }
}

std::vector<std::pair<int, std::string>> thermal_wall_sides(const SimulationConfig& cfg) {
  std::vector<std::pair<int, std::string>> out;
  const char* names[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  for (int d = 0; d < cfg.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      const BoundaryKind k = cfg.boundary[d][side];
      if (k == BoundaryKind::NoSlip || k == BoundaryKind::FreeSlip) out.emplace_back(2 * d + side, names[2 * d + side]);
    }
  return out;
}

std::vector<std::string> diagnostics_columns(const SimulationConfig& cfg) {
  std::vector<std::string> cols{"time", "dt", "step", "kinetic_energy", "total_mass"};
  const char* axes[] = {"x", "y", "z"};
  for (int d = 0; d < cfg.dim; ++d) cols.push_back(std::string("momentum_") + axes[d]);
  cols.push_back("max_speed");
  for (const auto& ph : cfg.phases) cols.push_back("max_density_deviation_" + ph.name);
  if (cfg.heat.enabled) {
    cols.push_back("total_heat");
    cols.push_back("heat_through_walls");
    for (const auto& side : thermal_wall_sides(cfg)) cols.push_back("wall_heat_" + side.second);
    bool melts = false;
    for (const auto& ph : cfg.phases)
      if (ph.changes_phase()) {
        cols.push_back("liquid_fraction_" + ph.name);
        melts = true;
      }
    if (melts) {
      cols.push_back("latent_heat");
      cols.push_back("sensible_heat");
    }
    if (cfg.boiling.enabled) {
      for (const char* c : {"vapour_mass", "vapour_volume", "mass_transfer_rate", "vapour_particles_created", "vapour_particles_absorbed",
                            "liquid_particles_merged", "vapour_mass_created", "vapour_mass_absorbed", "interface_latent_heat",
                            "boiling_energy", "reservoir_energy"})
        cols.push_back(c);
    }
  }
  if (cfg.phases.size() > 1) {  // a case with interfaces: their measures (run/runner.hpp writes them)
    std::vector<std::string> names;
    for (const auto& ph : cfg.phases) names.push_back(ph.name);
    for (auto& c : cfg.dim == 2 ? interface_columns<2>(names) : interface_columns<3>(names)) cols.push_back(c);
  }
  return cols;
}

OutputFolder::OutputFolder(fs::path dir) : dir_(std::move(dir)) {}

void OutputFolder::create() {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir_; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
      throw Error("cannot create output folder " + shown(dir_) + ": " + std::strerror(errno));
    created_.insert(created_.begin(), *it);
  }
}

void OutputFolder::discard_if_unused() noexcept {
  for (const fs::path& p : created_) {
    std::error_code ec;
    if (!fs::is_empty(p, ec) || ec) return;
    fs::remove(p, ec);
  }
  created_.clear();
}

}  // namespace sphase::io
