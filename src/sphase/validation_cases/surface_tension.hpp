#pragma once
// Interface validations (validations.cpp lists them): the square-to-circle droplet, the rising
// bubble of Hysing et al. (2009) and the paper's air bubble in water.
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

/// Hysing et al. (2009) test case 1 (case `case_name`): minimum circularity, maximum rise velocity
/// (each with its time) and the centroid height at t = 3 of the bubble against the MooNMD
/// reference (validation/reference/hysing2009_case1_moonmd_l4.txt), read from the run's
/// diagnostics.csv; the targets of REFERENCES: values within 2 %, times within 5 %.
std::vector<Check> hysing_case1(const std::string& case_name, const std::filesystem::path& output,
                                const std::vector<std::string>& sets);

/// Hysing et al. (2009) test case 2, density ratio 1000 (case `case_name`): the first maximum of
/// the rise velocity (t <= 1) and its time, the circularity at t = 1.25 and the centroid height at
/// t = 3 against the MooNMD reference (validation/reference/hysing2009_case2_moonmd_l4.txt);
/// targets 3 % for the values, 5 % for the time. The rise velocity is the time derivative of the
/// gas centroid (a centred difference over 0.1), which for an incompressible bubble is its mean
/// velocity; the gas particles' mean velocity also carries the light gas's acoustic oscillation
/// (reported beside it). A case that ends before t = 3 checks what it reaches.
std::vector<Check> hysing_case2(const std::string& case_name, const std::filesystem::path& output,
                                const std::vector<std::string>& sets);

/// The 2-D drop oscillating in its mode n = 2 (case `case_name`, cases/oscillating_drop.toml): the
/// period and the decay rate of the mode's amplitude against the exact viscous normal mode
/// (validation/reference/oscillating_drop_linear_theory.txt, whose parameters must be the case's):
/// period within 2 %, decay rate within 10 %.
std::vector<Check> oscillating_drop(const std::string& case_name, const std::filesystem::path& output,
                                    const std::vector<std::string>& sets);

/// The paper's air bubble in water (Fig. 3, case `case_name`): run to the case's end time without
/// instability, the mass of each phase exact, the gas volume against its equation of state at the
/// bubble's interior pressure (within 1 %: a consistency check of the gas state); the centroid, rise velocity, circularity and
/// micro-mixing are printed and plotted with the colour-0.5 contours at t = 0, 1, 2, ...
std::vector<Check> rising_bubble_paper(const std::string& case_name, const std::filesystem::path& output,
                                       const std::vector<std::string>& sets);

}  // namespace sphase::validation
