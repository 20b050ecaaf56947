#pragma once
// One checked quantity of a validation: measured against reference with a stated tolerance.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace sphase::validation {

struct Check {
  std::string quantity;
  double measured = 0, reference = 0, tolerance = 0;
  bool relative = true;   // error = |m − r| / |r| when true, |m − r| otherwise

  double error() const {
    const double d = std::abs(measured - reference);
    return relative ? d / std::abs(reference) : d;
  }
  bool pass() const { return std::isfinite(measured) && error() <= tolerance; }
};

inline bool print_checks(const std::string& name, const std::vector<Check>& checks) {
  bool ok = true;
  for (const auto& c : checks) {
    std::printf("%s %s measured=%.6g reference=%.6g error=%.4g tolerance=%.4g%s %s\n", name.c_str(),
                c.quantity.c_str(), c.measured, c.reference, c.error(), c.tolerance,
                c.relative ? "" : " (absolute)", c.pass() ? "PASS" : "FAIL");
    ok = ok && c.pass();
  }
  std::fflush(stdout);
  return ok;
}

}  // namespace sphase::validation
