#pragma once
// How long an OpenMP thread that waits at a barrier spins before it sleeps. A step of sphase
// ends a handful of parallel loops, and at each one the threads wait for the slowest. libgomp's
// default lets a waiting thread spin for 300,000 iterations (milliseconds) before it sleeps: on
// a machine where another process holds a core, the spinning thread keeps its core from the
// thread it waits for, and a 2-thread run became several times slower than 1 thread. With a
// short spin the waiting thread gives its core up quickly, while on an idle machine the waits
// (microseconds) still end within the spin. libgomp reads the setting when the program is
// loaded, so sphase starts itself once more with GOMP_SPINCOUNT set, unless the user has chosen
// a wait policy (OMP_WAIT_POLICY or GOMP_SPINCOUNT), which is then left as it is.
#include <unistd.h>

#include <cstdlib>

namespace sphase::app {

/// Spin iterations before a waiting thread sleeps (measured: docs/performance.md).
inline constexpr const char* kDefaultSpinCount = "1000";

/// Re-executes the program with the short spin if no wait policy is set; returns if one is set
/// or the re-execution is not possible (the run then uses libgomp's default).
inline void use_short_spin_by_default(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace sphase::app
