#include "sphase/io/interrupt.hpp"

#include <csignal>

#include "sphase/core/stop_signal.hpp"

namespace sphase::io {
namespace {
extern "C" void on_signal(int sig) {
  if (stop_signal == 0) stop_signal = sig;
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool interrupt_requested() { return stop_requested(); }
int interrupt_exit_status() { return 128 + (stop_signal != 0 ? static_cast<int>(stop_signal) : SIGINT); }
}  // namespace sphase::io
