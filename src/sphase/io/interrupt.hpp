#pragma once
// SIGINT (Ctrl-C) and SIGTERM (a batch scheduler's notice before the kill) handling for long
// runs: the first signal asks the run to write its state and a checkpoint and stop.
namespace sphase::io {
void install_interrupt_handler();
bool interrupt_requested();
/// Exit status for the signal that interrupted the run: 128 + signal number (130 for SIGINT,
/// 143 for SIGTERM), 130 when none was recorded.
int interrupt_exit_status();
}  // namespace sphase::io
