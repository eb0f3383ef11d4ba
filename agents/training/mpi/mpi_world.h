// MpiWorld: this process's place among the ranks of an MPI run (Open MPI's
// mpirun, or any launcher that sets PMI/PMIx variables), and byte messages
// between ranks. A process not started by a launcher does not join MPI at
// all, so `kicker` runs as a single process without mpirun.
//
// Waiting is polite: a rank waiting for a message spins briefly and then
// sleeps between polls (wait_spin_seconds, wait_sleep_seconds), so that
// idle ranks leave the cores to ranks with work (an oversubscribed machine,
// rank 0 planning, or the sweep, which runs on rank 0 alone).
#pragma once

#include <mpi.h>

#include <memory>
#include <vector>

namespace kicker {

// a communicator with this process's rank in it
struct MpiComm {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  int size = 1;
  static MpiComm of(MPI_Comm comm);
};

class MpiWorld {
 public:
  // true when a launcher started this process as one of an MPI run's ranks
  static bool launched();
  // joins MPI (MPI_Init) when launched(); null otherwise
  static std::unique_ptr<MpiWorld> join();
  ~MpiWorld();  // MPI_Finalize
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;
  const MpiComm& world() const { return world_; }
  int rank() const { return world_.rank; }
  int size() const { return world_.size; }

 private:
  MpiWorld();
  MpiComm world_;
};

// how a waiting rank polls: spinning for spin seconds, then sleeping this long between polls
struct MpiWait {
  double spin_seconds = 0.002;
  double sleep_seconds = 0.0002;
};

// a byte message to `dest`, sent without waiting; finish it with wait_sent
MPI_Request send_bytes(const MpiComm& c, int dest, int tag, const std::vector<char>& bytes);
void wait_sent(MPI_Request& request, const MpiWait& wait = {});
// the next byte message from `source` (any length) into `bytes`
void recv_bytes(const MpiComm& c, int source, int tag, std::vector<char>& bytes, const MpiWait& wait = {});

}  // namespace kicker
