#pragma once
// Diagnostics time series (energy, mass, interface position, ...) as a CSV table. Rows are kept
// in memory and flush() rewrites the whole file atomically, so the file on disk is always a
// complete table; load() + truncate_after() let a restarted run continue the same table.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sphase::io {

class CsvLog {
 public:
  /// `columns` are the header names (non-empty, no commas, quotes or newlines). The first column
  /// is the key used by truncate_after (normally the simulation time). Nothing is written yet.
  CsvLog(std::filesystem::path file, std::vector<std::string> columns);

  /// Appends one row in memory; `values.size()` must equal the number of columns.
  void row(const std::vector<double>& values);

  /// Rewrites the whole file atomically: header line, then every row with values as %.10g.
  void flush();

  /// Drops rows whose first column is > `first_column_value` (in memory; call flush() to save).
  void truncate_after(double first_column_value);

  /// Re-reads a file written by flush() (header and rows), e.g. to continue after a restart.
  static CsvLog load(std::filesystem::path file);

  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& values() const { return rows_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace sphase::io
