#include "ports/linux/stop_signal.h"

#include <pthread.h>
#include <signal.h>

namespace flipnet::linux_port {
namespace {

volatile sig_atomic_t g_stop_signal = 0;
volatile sig_atomic_t g_stop = 0;

void on_stop_signal(int signal_number) {
  g_stop_signal = signal_number;
  g_stop = 1;
}

}  // namespace

bool install_stop_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: interrupted waits return EINTR
  return sigaction(SIGINT, &action, nullptr) == 0 && sigaction(SIGTERM, &action, nullptr) == 0;
}

bool set_stop_signals_blocked(bool blocked) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return pthread_sigmask(blocked ? SIG_BLOCK : SIG_UNBLOCK, &set, nullptr) == 0;
}

bool stop_requested() {
  return g_stop != 0;
}
int stop_signal_number() {
  return static_cast<int>(g_stop_signal);
}

}  // namespace flipnet::linux_port
