// Cooperative interruption of a running solve (Ctrl-C, kill, a closed terminal). A signal
// handler calls RequestStop(); the outer loop and Ceres' iteration callback poll
// StopRequested() and finish with the best iterate so far, marked as not converged.
#ifndef DIRTREL_SOLVER_INTERRUPT_H_
#define DIRTREL_SOLVER_INTERRUPT_H_

namespace dirtrel {

void RequestStop();        // async-signal-safe
bool StopRequested();
void ClearStopRequest();
// Installs one handler for SIGINT, SIGTERM and SIGHUP alike: the first signal calls
// RequestStop(); a later one prints that the stop is under way and is otherwise ignored, so
// that the best iterate is still written.
void InstallInterruptHandler();

}  // namespace dirtrel

#endif  // DIRTREL_SOLVER_INTERRUPT_H_
