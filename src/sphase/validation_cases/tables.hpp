#pragma once
// The validations' small files: a series written as CSV (atomically, 10 significant digits),
// linear interpolation in a tabulated series, and the '# key = value' lines at the head of a reference file that a script wrote with the
// parameters it computed the reference for (validation/rayleigh_taylor_linear_theory.py
// --table, validation/oscillating_drop_linear_theory.py --reference).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/io/atomic_file.hpp"

namespace sphase::validation {

inline void write_csv(const std::filesystem::path& file, const std::string& header, const std::vector<std::vector<double>>& rows) {
  io::write_file_atomic(file, [&](std::ostream& os) {
    os << header << '\n';
    char buf[64];
    for (const auto& r : rows) {
      for (std::size_t k = 0; k < r.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.10g", r[k]);
        os << (k ? "," : "") << buf;
      }
      os << '\n';
    }
  });
}

/// y(at) by linear interpolation in the series (x increasing, at least two points); beyond its
/// ends, the end intervals extended.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t j = std::clamp<std::size_t>(static_cast<std::size_t>(it - x.begin()), 1, x.size() - 1);
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

/// The '# key = value' lines of a reference file, and its other non-comment lines in `rows`
/// (nullptr: ignored).
inline std::map<std::string, double> read_reference_parameters(const std::filesystem::path& file,
                                                               std::vector<std::string>* rows = nullptr) {
  std::ifstream in(file);
  SPHASE_REQUIRE(in, "cannot read reference " << file.string());
  std::map<std::string, double> par;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0 && line.find(" = ") != std::string::npos) {
      const auto eq = line.find(" = ");
      par[line.substr(2, eq - 2)] = std::stod(line.substr(eq + 3));
    } else if (rows && !line.empty() && line[0] != '#') {
      rows->push_back(line);
    }
  }
  return par;
}

}  // namespace sphase::validation
