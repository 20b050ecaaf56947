#pragma once
// Validation cases: each runs a case, measures quantities against their references and prints
//   NAME QUANTITY measured=V reference=R error=E tolerance=T PASS|FAIL
// one line per checked quantity; the exit status is non-zero when any check fails.
#include <filesystem>
#include <string>
#include <vector>

namespace sphase::validation {

int list();
int run(const std::string& name, const std::filesystem::path& output, const std::vector<std::string>& sets);

}  // namespace sphase::validation
