#include "sphase/validation/validations.hpp"

#include <cstdio>

namespace sphase::validation {
int list() { return 0; }
int run(const std::string&, const std::filesystem::path&, const std::vector<std::string>&) { return 1; }
}  // namespace sphase::validation
