#include "kicker/agents/training/mpi/mpi_world.h"

#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <thread>

namespace kicker {
namespace {

using clock_type = std::chrono::steady_clock;

// spins, then sleeps, until ready() is true
template <class Ready>
void wait_until(Ready&& ready, const MpiWait& w) {
  const clock_type::time_point start = clock_type::now();
  while (!ready()) {
    if (std::chrono::duration<double>(clock_type::now() - start).count() < w.spin_seconds)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(std::chrono::duration<double>(w.sleep_seconds));
  }
}

}  // namespace

MpiComm MpiComm::of(MPI_Comm comm) {
  MpiComm c;
  c.comm = comm;
  MPI_Comm_rank(comm, &c.rank);
  MPI_Comm_size(comm, &c.size);
  return c;
}

bool MpiWorld::launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

std::unique_ptr<MpiWorld> MpiWorld::join() {
  if (!launched()) return nullptr;
  return std::unique_ptr<MpiWorld>(new MpiWorld());
}

MpiWorld::MpiWorld() {
  int provided = 0;
  // only the thread that joined calls MPI; the env threads never do
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  world_ = MpiComm::of(MPI_COMM_WORLD);
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

MPI_Request send_bytes(const MpiComm& c, int dest, int tag, const std::vector<char>& bytes) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI message too long");
  MPI_Request r = MPI_REQUEST_NULL;
  MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, c.comm, &r);
  return r;
}

void wait_sent(MPI_Request& request, const MpiWait& wait) {
  wait_until(
      [&] {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        return done != 0;
      },
      wait);
}

void recv_bytes(const MpiComm& c, int source, int tag, std::vector<char>& bytes, const MpiWait& wait) {
  MPI_Status status;
  wait_until(
      [&] {
        int flag = 0;
        MPI_Iprobe(source, tag, c.comm, &flag, &status);
        return flag != 0;
      },
      wait);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  bytes.resize(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, c.comm, MPI_STATUS_IGNORE);
}

}  // namespace kicker
