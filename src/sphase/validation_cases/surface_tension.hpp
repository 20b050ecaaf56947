#pragma once
// Surface-tension validations (validations.cpp lists them): the square-to-circle droplet.
#include <filesystem>
#include <string>
#include <vector>

#include "sphase/validation_cases/check.hpp"

namespace sphase::validation {

/// Laplace law of the square-to-circle droplet of case `case_name`: the pressure jump at the end
/// against σ/R (R = a/√π of the initial square's area), the circularity, and the spurious
/// currents (reported, and written to droplet_series.csv).
std::vector<Check> square_droplet(const std::string& case_name, const std::filesystem::path& output,
                                  const std::vector<std::string>& sets, double dp_tolerance);

}  // namespace sphase::validation
