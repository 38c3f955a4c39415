#pragma once
// The processes of an MPI job running one `greenpack run` (docs/scaling.md). Realisations are
// dealt to ranks round-robin; each rank computes its share into the shared cache and sends
// rank 0 a small record of what happened (run/rank_records.hpp); rank 0 alone writes the
// outputs. Built without MPI (GREENPACK_WITH_MPI off), or started without mpirun/srun, the
// process is rank 0 of 1 and nothing here talks to anyone.
//
// No rank ever waits in a blocking MPI call: messages are polled with short sleeps, so a rank
// that waits costs no core on an oversubscribed node, and a rank that dies makes mpirun end the
// job (its default) instead of leaving the others hanging.
#include <string>

namespace gp {

struct RankJob {
  int rank = 0;
  int size = 1;
};

// Joins the MPI job if this process was launched by mpirun or srun (OMPI_COMM_WORLD_SIZE,
// PMIX_RANK or PMI_RANK in the environment) and greenpack was built with MPI; else rank 0 of 1.
// Idempotent. Reinstalls the interrupt handlers (run/interrupt.hpp) after MPI's own set-up.
RankJob join_job();

// Rank != 0: sends `text` to rank 0 and waits (sleeping) until it has been taken.
void send_to_root(const std::string& text);
// Rank 0: waits (sleeping) for the text rank `from` sends with send_to_root.
std::string receive_from(int from);
// After a rank's record reached rank 0 (or rank 0 took every record): a failure from here on
// is this rank's own and no longer leaves another rank waiting.
void mark_records_exchanged();

// Leaves the job at the end of main with the process's exit status, which it returns. A rank
// of a multi-rank job that fails before the records were exchanged ends the whole job
// (MPI_Abort with that status) so that no other rank waits for it; otherwise MPI_Finalize.
int leave_job(int status);

}  // namespace gp
