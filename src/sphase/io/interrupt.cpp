#include "sphase/io/interrupt.hpp"

#include <csignal>

namespace sphase::io {
namespace {
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int) { g_interrupted = 1; }
}  // namespace

void install_interrupt_handler() { std::signal(SIGINT, on_sigint); }
bool interrupt_requested() { return g_interrupted != 0; }
}  // namespace sphase::io
