// SIGINT and SIGTERM as a stop request the control loop polls: the handler only sets a flag
// (async-signal-safe), and it is installed without SA_RESTART so a sleeping or polling loop
// wakes with EINTR and sees it at once.
#pragma once

namespace flipnet::linux_port {

// Installs the handlers; false (errno set) if sigaction failed.
bool install_stop_signal_handlers();
bool stop_requested();
int stop_signal_number();  // the signal that asked, 0 if none

// Blocks (or unblocks) SIGINT and SIGTERM in the calling thread; a thread started meanwhile
// inherits the mask. Threads other than the loop's start blocked, so the signal reaches the loop
// and wakes its sleep.
bool set_stop_signals_blocked(bool blocked);

}  // namespace flipnet::linux_port
