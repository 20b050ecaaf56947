#pragma once
// Always-on checks that throw with context; the library never calls exit().
#include <sstream>
#include <stdexcept>
#include <string>

namespace sphase {

/// A user-facing error (bad input, impossible configuration). Message is complete on its own.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Ctrl-C or SIGTERM arrived before the run started (during the particle build).
struct InterruptedError : Error {
  using Error::Error;
};

/// The run became unstable (NaN, density or velocity blow-up, time-step collapse).
struct InstabilityError : Error {
  using Error::Error;
};

}  // namespace sphase

#define SPHASE_REQUIRE(cond, msg)                                              \
  do {                                                                         \
    if (!(cond)) {                                                             \
      std::ostringstream sphase_require_os_;                                   \
      sphase_require_os_ << msg;                                               \
      throw ::sphase::Error(sphase_require_os_.str());                         \
    }                                                                          \
  } while (0)
