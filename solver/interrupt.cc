#include "solver/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <initializer_list>

namespace dirtrel {
namespace {

std::atomic<bool> g_stop{false};

// The first SIGINT, SIGTERM or SIGHUP asks the solve to stop at its next safe point, where
// it writes the best iterate. A later one only says that this is under way: ending the process
// then would lose the best iterate, possibly half-way through writing it. SIGKILL still ends
// it at once.
extern "C" void HandleSignal(int) {
  if (g_stop.exchange(true)) {
    static const char kMessage[] =
        "\ndirtrel: already stopping; the best iterate is being written (SIGKILL ends the "
        "process without it)\n";
    const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    (void)ignored;
  }
}

}  // namespace

void RequestStop() { g_stop.store(true); }
bool StopRequested() { return g_stop.load(); }
void ClearStopRequest() { g_stop.store(false); }

void InstallInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = HandleSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write(2) of the outputs is not cut short by the signal
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
}

}  // namespace dirtrel
