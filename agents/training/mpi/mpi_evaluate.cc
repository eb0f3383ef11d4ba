#include "kicker/agents/training/mpi/mpi_evaluate.h"

#include <stdexcept>

#include "kicker/agents/training/wire.h"

namespace kicker {
namespace {
constexpr int kGamesTag = 21;
}

std::vector<int> games_of_rank(int games, int rank, int size) {
  std::vector<int> out;
  for (int g = rank; g < games; g += size) out.push_back(g);
  return out;
}

PlayStats evaluate_distributed(const MpiComm& comm, const MdpEnvConfig& env, const SelectorFactory& make,
                               const EvalOptions& o, const std::function<void(int)>& on_game, const MpiWait& wait) {
  if (o.shared) return comm.rank == 0 ? evaluate(env, make, o, on_game) : PlayStats{};
  const std::vector<int> mine = games_of_rank(o.games, comm.rank, comm.size);
  std::vector<PlayStats> stats = play_games(env, make, o, mine, on_game);
  if (comm.rank != 0) {
    WireWriter w;
    for (const PlayStats& s : stats) write_stats(w, s);
    MPI_Request q = send_bytes(comm, 0, kGamesTag, w.bytes());
    wait_sent(q, wait);
    return PlayStats{};
  }
  // every game's stats in game order
  std::vector<PlayStats> all(static_cast<std::size_t>(o.games));
  for (std::size_t j = 0; j < mine.size(); ++j) all[static_cast<std::size_t>(mine[j])] = stats[j];
  std::vector<char> bytes;
  for (int r = 1; r < comm.size; ++r) {
    recv_bytes(comm, r, kGamesTag, bytes, wait);
    WireReader in(bytes.data(), bytes.size());
    for (int g : games_of_rank(o.games, r, comm.size)) all[static_cast<std::size_t>(g)] = read_stats(in);
    in.finish();
  }
  PlayStats total;
  for (const PlayStats& s : all) total.merge(s);
  return total;
}

}  // namespace kicker
