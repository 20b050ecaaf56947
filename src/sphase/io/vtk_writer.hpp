#pragma once
// Particle output for ParaView: one VTK XML PolyData file (.vtp) per output time, plus a .pvd
// collection that lists them with their times so ParaView loads the whole run as a time series.
// The .vtp files use binary appended raw encoding (compact, exact, fast to write) and give each
// particle a vertex cell so ParaView renders points without a Glyph filter.
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sphase::io {

enum class VtkType { Float64, Int32, Int64 };

/// One per-particle field. `data` points at n * components values of `type`, interleaved (AoS).
struct VtkArray {
  std::string name;
  int components;  // 1, 2 or 3; 2-component arrays are written padded to 3 (z = 0)
  VtkType type;
  const void* data;
};

/// Writes `n` points (`points`: n * dim doubles, interleaved; dim 2 is written with z = 0) and
/// the given point arrays to `file`, atomically. `time` is stored as FieldData "TimeValue".
/// Throws sphase::Error on bad arguments or I/O failure. n = 0 writes a valid, empty file.
void write_vtp(const std::filesystem::path& file, const double* points, int dim, std::size_t n,
               const std::vector<VtkArray>& arrays, double time);

/// A .pvd collection file listing every output written so far. Each change rewrites the whole
/// file atomically, so it is always valid even if the run is killed.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvd_file);

  /// Appends (time, path relative to the .pvd's directory) and rewrites the file. An existing
  /// entry for the same path is replaced, so re-writing an output after a restart does not
  /// list it twice.
  void add(double time, const std::string& vtp_relative_path);

  /// Drops entries with time > `time` (outputs a restarted run will write again) and rewrites.
  void truncate_after(double time);

  /// Re-reads an existing .pvd file (as written by this class), keeping its entries.
  static PvdSeries load(std::filesystem::path pvd_file);

  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  const std::filesystem::path& file() const { return pvd_file_; }

 private:
  void rewrite() const;

  std::filesystem::path pvd_file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace sphase::io
