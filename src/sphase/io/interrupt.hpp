#pragma once
// SIGINT handling for long runs: the first Ctrl-C asks the run to write its state and stop.
namespace sphase::io {
void install_interrupt_handler();
bool interrupt_requested();
}  // namespace sphase::io
