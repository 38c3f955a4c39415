#pragma once
// SIGINT and SIGTERM, alike: the first one asks the running command to stop. The flag below
// is set; the solvers read it every iteration (FireParams::cancel, CgParams::cancel) and
// return at once, the run graph starts no further stage, nothing unfinished is stored, and the
// command exits 130 (docs/exit-codes.md), usually within a fraction of a second. Finished
// stages stay in the cache, so the same command resumes. A second signal ends the process at
// once; the temporary files it leaves are removed by the next run (io/stale_temporaries.hpp).
#include "kernels/minimise/cancellation.hpp"

namespace gp {

// The process's flag, for the solvers' `cancel` pointers.
const CancelFlag& interrupt_flag();
bool interrupt_requested();
// What the handlers do; also for tests and embedding programs.
void request_interrupt();
// Clears the flag, for a program that goes on after an interrupted run.
void clear_interrupt();
// Installs the handlers for SIGINT and SIGTERM (once, at the start of main).
void install_interrupt_handlers();

}  // namespace gp
