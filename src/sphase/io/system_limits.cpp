// Memory and core limits of this process; see system_limits.hpp.
#include "sphase/io/system_limits.hpp"

#include <omp.h>
#include <sched.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

namespace {
// Busy and total jiffies per cpu index from /proc/stat ("cpuN user nice system idle iowait irq
// softirq steal ..."); empty if unreadable.
std::vector<std::pair<long long, long long>> cpu_times() {
  std::vector<std::pair<long long, long long>> out;
  std::ifstream in("/proc/stat");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream ls(line);
    std::string name;
    ls >> name;
    const long cpu = std::strtol(name.c_str() + 3, nullptr, 10);
    long long v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (long long& x : v) ls >> x;
    long long total = 0;
    for (long long x : v) total += x;
    const long long idle = v[3] + v[4];
    if (cpu >= static_cast<long>(out.size())) out.resize(static_cast<std::size_t>(cpu) + 1, {0, 0});
    out[static_cast<std::size_t>(cpu)] = {total - idle, total};
  }
  return out;
}
}  // namespace

double busy_cores_of_others(double seconds) {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) return -1;
  const auto a = cpu_times();
  if (a.empty()) return -1;
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const auto b = cpu_times();
  if (b.size() != a.size()) return -1;
  double busy = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (!CPU_ISSET(c, &mask)) continue;
    const long long dt = b[c].second - a[c].second;
    if (dt > 0) busy += static_cast<double>(b[c].first - a[c].first) / static_cast<double>(dt);
  }
  return busy;
}

}  // namespace sphase::io
