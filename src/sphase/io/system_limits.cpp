// Memory and core limits of this process; see system_limits.hpp.
#include "sphase/io/system_limits.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <fstream>
#include <sstream>

namespace sphase::io {

namespace {

/// "Key:   123 kB" from a /proc file, in bytes; negative when absent.
double proc_kib(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) {
      std::istringstream ss(line.substr(key.size() + 1));
      double kib = -1;
      ss >> kib;
      return kib >= 0 ? kib * 1024 : -1;
    }
  return -1;
}

/// A number of bytes from a one-line file ("max" or missing: negative).
double file_bytes(const char* file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word) || word == "max") return -1;
  try {
    return std::stod(word);
  } catch (...) {
    return -1;
  }
}

void take_smaller(MemoryLimit& m, double bytes, const char* source) {
  if (bytes < 0) return;
  if (m.source.empty() || bytes < m.bytes) m = {bytes, source};
}

}  // namespace

MemoryLimit memory_limit() {
  MemoryLimit m;
  take_smaller(m, proc_kib("/proc/meminfo", "MemAvailable"), "available memory");
  const double cg_max = file_bytes("/sys/fs/cgroup/memory.max");
  if (cg_max >= 0) {
    const double used = file_bytes("/sys/fs/cgroup/memory.current");
    take_smaller(m, cg_max - (used > 0 ? used : 0), "the cgroup memory limit");
  }
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    const double size = proc_kib("/proc/self/status", "VmSize");
    take_smaller(m, static_cast<double>(rl.rlim_cur) - (size > 0 ? size : 0), "the address-space limit (ulimit -v)");
  }
  if (m.bytes < 0) m.bytes = 0;
  return m;
}

int available_cores() {
  const int n = omp_get_num_procs();
  return n > 0 ? n : 1;
}

}  // namespace sphase::io
