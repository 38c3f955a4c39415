// Built without MPI: one process, rank 0 of 1 (run/ranks.hpp).
#include <stdexcept>

#include "run/ranks.hpp"

namespace gp {

RankJob join_job() { return {}; }

// Only a multi-rank job exchanges records; rank 0 of 1 never calls these.
void send_to_root(const std::string&) { throw std::logic_error("send_to_root without an MPI job"); }
std::string receive_from(int) { throw std::logic_error("receive_from without an MPI job"); }
void mark_records_exchanged() {}
int leave_job(int status) { return status; }

}  // namespace gp
