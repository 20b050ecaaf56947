#pragma once
// The signal (SIGINT, SIGTERM) that asked the process to stop, 0 if none: set by the handler in
// io/interrupt, read by long loops that must stop early (the particle build).
#include <csignal>

namespace sphase {

inline volatile std::sig_atomic_t stop_signal = 0;

inline bool stop_requested() { return stop_signal != 0; }

}  // namespace sphase
