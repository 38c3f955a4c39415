// The MPI job over OpenMPI (run/ranks.hpp).
// The C API only: OpenMPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "run/interrupt.hpp"
#include "run/ranks.hpp"

namespace gp {
namespace {

constexpr int record_tag = 21;
constexpr auto poll_interval = std::chrono::milliseconds(20);

bool joined = false;
bool exchanged = false;
RankJob job;

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string("MPI: ") + what + ": " + std::string(text, static_cast<std::size_t>(length)));
}

}  // namespace

RankJob join_job() {
  if (joined || !launched_by_mpi()) return job;
  int provided = 0;
  // Only the main thread calls MPI; TBB's workers never do.
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  joined = true;
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);  // errors become exceptions here
  check(MPI_Comm_rank(MPI_COMM_WORLD, &job.rank), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &job.size), "MPI_Comm_size");
  install_interrupt_handlers();
  return job;
}

void send_to_root(const std::string& text) {
  MPI_Request request;
  check(MPI_Isend(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, record_tag, MPI_COMM_WORLD, &request),
        "sending the realisation records to rank 0");
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "sending the realisation records to rank 0");
    if (done) return;
    std::this_thread::sleep_for(poll_interval);
  }
}

std::string receive_from(int from) {
  MPI_Status status;
  for (int ready = 0;;) {
    check(MPI_Iprobe(from, record_tag, MPI_COMM_WORLD, &ready, &status), "waiting for a rank's records");
    if (ready) break;
    std::this_thread::sleep_for(poll_interval);
  }
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "sizing a rank's records");
  std::string text(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(text.data(), count, MPI_CHAR, from, record_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "receiving a rank's records");
  return text;
}

void mark_records_exchanged() { exchanged = true; }

int leave_job(int status) {
  if (!joined) return status;
  if (job.size > 1 && status != 0 && !exchanged) MPI_Abort(MPI_COMM_WORLD, status);
  MPI_Finalize();
  return status;
}

}  // namespace gp
