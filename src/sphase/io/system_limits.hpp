#pragma once
// What the machine offers this process: memory it may still allocate and cores it may use,
// for refusing a case before it is built, for capping --threads and for choosing the default
// thread count on a shared machine.
#include <cstdint>
#include <string>

namespace sphase::io {

struct MemoryLimit {
  double bytes = 0;    // memory this process may still allocate [bytes]; 0 when unknown
  std::string source;  // what sets it: "available memory", "the cgroup memory limit", "ulimit -v"
};

/// The smallest of MemAvailable (/proc/meminfo), the cgroup memory limit less its usage, and
/// the address-space limit (ulimit -v) less the process's current size.
MemoryLimit memory_limit();

/// Cores this process may run on (its CPU affinity), at least 1.
int available_cores();

/// How many of the cores this process may run on other work keeps busy: the busy share of
/// their time (/proc/stat: all but idle and iowait) over `seconds` while this process sleeps,
/// summed over those cores. Negative when it cannot be measured.
double busy_cores_of_others(double seconds);

}  // namespace sphase::io
