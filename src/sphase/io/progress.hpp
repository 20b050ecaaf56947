#pragma once
// Progress report: a bar on a terminal, a log line every few seconds otherwise.
#include <chrono>
#include <cstdio>
#include <string>

namespace sphase::io {

class Progress {
 public:
  Progress(double t_end, bool quiet);
  /// Called after every step; prints at most every 0.2 s (terminal) or 5 s (log). `dt_limit`
  /// names the limit that set dt (acoustic, viscous, body_force, maximum).
  void update(double t, long step, double dt, const char* dt_limit, double particle_steps_per_s);
  void finish();

 private:
  double t_end_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace sphase::io
