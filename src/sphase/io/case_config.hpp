#pragma once
// Reads a TOML case file into a SimulationConfig; every key, its units and default are listed in
// docs/case-format.md. Unknown keys, wrong types and out-of-range values are errors naming the
// file, line and key.
#include <filesystem>
#include <string>
#include <vector>

#include "sphase/core/simulation_config.hpp"
#include "sphase/io/case_reader.hpp"

namespace sphase::io {

struct LoadedCase {
  SimulationConfig config;
  std::string resolved_toml;   // every parameter used, defaults filled in
  std::string source;          // file name the case came from
};

/// Reads and checks the whole document (including unused-key detection).
SimulationConfig read_case(CaseDocument& doc);

/// Loads a case file, applies --set overrides, reads and checks it.
LoadedCase load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// Directory of the built-in cases (SPHASE_CASES_DIR environment variable, else the source tree).
std::filesystem::path builtin_cases_dir();

/// A file path, or the name of a built-in case (with or without .toml).
std::filesystem::path resolve_case(const std::string& name_or_path);

}  // namespace sphase::io
