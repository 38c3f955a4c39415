#include "run/interrupt.hpp"

#include <signal.h>

namespace gp {
namespace {

CancelFlag flag{false};

extern "C" void on_interrupt(int signal_number) {
  if (!flag.exchange(true)) return;
  // The second signal: the default action (termination), now.
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

const CancelFlag& interrupt_flag() { return flag; }
bool interrupt_requested() { return cancel_requested(&flag); }
void request_interrupt() { flag = true; }
void clear_interrupt() { flag = false; }

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace gp
