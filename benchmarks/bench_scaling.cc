// bench_scaling: how kicker train's rounds scale over MPI ranks — aggregate
// decisions per second, real-time factor, and where a round's wall time goes
// (rank 0's agent, the envs' work, the wait for the slowest rank, and
// communication), for 1, 2, 4 … ranks in one program run.
//
//   mpirun -n 4 --oversubscribe build/benchmarks/bench_scaling [--ranks 1,2,4] [--envs 8]
//       [--round-seconds 60] [--rounds 1] [--repeat 2] [--threads 1] [--opponent blocked]
//       [--dribble combined] [--seed 1] [--overlay F ...]
//
// Every configuration (K ranks: the first K of the run's) trains a fresh
// Trainer with the same seed and envs, so each plays exactly the same games
// (the same table, trainer.h) and only the time differs; configurations
// alternate, `repeat` times, so that a change of the machine's load hits
// all alike (rows are sums over the repeats). Ranks outside a
// configuration sleep. Per round, with E the wall time of the envs'
// exchanges seen from rank 0 and S the slowest rank's env work in each:
//   agent   rank 0 choosing and counting (serial: every rank waits)
//   work    the slowest rank's env work (S), and its mean over ranks
//   comm    E − S: sending actions, receiving and reading reports, and
//           waiting for a rank to be scheduled (an oversubscribed machine)
// The projection (docs/performance.md) is computed from these. --overlay F
// applies a config overlay on every rank (repeatable), as kicker train does.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "kicker/agents/training/mpi/mpi_round_envs.h"
#include "train_bench_args.h"

using namespace kicker;

namespace {

struct Row {
  double wall = 0, agent = 0, exchange = 0, slowest = 0, work = 0, sim_seconds = 0;
  double decisions = 0, exchanges = 0, transitions = 0;
  double slowest_cpu = 0, work_cpu = 0;
  // the round's critical path in CPU seconds: rank 0's agent, the slowest
  // rank's env CPU in each exchange, and communication (what the round
  // would take with a core per rank and no other load)
  double path() const { return agent + slowest_cpu + (exchange - slowest); }
};

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const MpiComm world = MpiComm::of(MPI_COMM_WORLD);
  bench::TrainBenchArgs a;
  a.ranks = {1, 2, 4};
  TrainOptions& o = a.options;
  o.envs = 8;
  o.threads = 1;
  o.round_seconds = 60;
  o.sim_hours = 1e9;
  int repeat = 2;
  for (int i = 1; i + 1 < argc; i += 2) {
    try {
      if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
      else if (!bench::take_train_option(argv[i], argv[i + 1], a)) {
        if (world.rank == 0) std::fprintf(stderr, "bench_scaling: unknown option %s\n", argv[i]);
        MPI_Finalize();
        return 2;
      }
    } catch (const std::exception& e) {
      if (world.rank == 0) std::fprintf(stderr, "bench_scaling: %s\n", e.what());
      MPI_Finalize();
      return 2;
    }
  }
  const int rounds = a.rounds;
  const std::string opponent = a.opponent, dribble = a.dribble;
  std::vector<int> used;
  for (int k : a.ranks)
    if (k >= 1 && k <= world.size) used.push_back(k);
  if (used.empty() || o.envs < 1 || rounds < 1 || repeat < 1) {
    if (world.rank == 0) std::fprintf(stderr, "bench_scaling: nothing to measure (ranks within the run's %d?)\n", world.size);
    MPI_Finalize();
    return 2;
  }

  const MdpEnvConfig env = bench::train_bench_env(a);
  const AdpConfig adp = AdpConfig::load(data_path("configs/adp.json"));

  // one communicator per configuration: the run's first K ranks
  std::vector<MPI_Comm> comms(used.size(), MPI_COMM_NULL);
  for (std::size_t c = 0; c < used.size(); ++c)
    MPI_Comm_split(MPI_COMM_WORLD, world.rank < used[c] ? 0 : MPI_UNDEFINED, world.rank, &comms[c]);

  std::vector<Row> rows(used.size());
  std::vector<char> go;
  WireWriter token;
  token.put(std::uint8_t{1});
  for (int rep = 0; rep < repeat; ++rep)
    for (std::size_t c = 0; c < used.size(); ++c) {
      // every rank learns that configuration c starts (a polite wait)
      if (world.rank == 0) {
        std::vector<MPI_Request> sent;
        for (int r = 1; r < world.size; ++r) sent.push_back(send_bytes(world, r, 31, token.bytes()));
        for (MPI_Request& q : sent) wait_sent(q);
      } else {
        recv_bytes(world, 0, 31, go);
      }
      if (world.rank >= used[c]) continue;
      const MpiComm comm = MpiComm::of(comms[c]);
      if (comm.rank != 0) {
        serve_round_envs(comm, env, o);
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      Trainer t(env, adp, o, std::make_unique<MpiRoundEnvs>(comm, env, o));
      while (t.rounds() < rounds) t.play_round();
      Row& row = rows[c];
      row.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      row.agent += t.agent_seconds();
      const RoundEnvCosts& k = t.envs().costs();
      row.exchange += k.exchange_seconds;
      row.slowest += k.slowest_seconds;
      row.work += k.work_seconds;
      row.slowest_cpu += k.slowest_cpu_seconds;
      row.work_cpu += k.work_cpu_seconds;
      row.exchanges += static_cast<double>(k.exchanges);
      row.decisions += static_cast<double>(t.stats().decisions);
      row.sim_seconds += t.stats().sim_seconds;
      row.transitions += static_cast<double>(t.stats().total_transitions());
      std::fprintf(stderr, "  repeat %d, %d rank(s): %.1f s wall, %lld decisions\n", rep + 1, used[c], row.wall,
                   static_cast<long long>(t.stats().decisions));
    }

  if (world.rank == 0) {
    std::printf("bench_scaling: %d envs, %d round(s) of %.0f s, %d thread(s) per rank, vs %s (%s dribble), %d repeat(s)\n",
                o.envs, rounds, o.round_seconds, o.threads, opponent.c_str(), dribble.c_str(), repeat);
    std::printf("%5s %9s %10s %8s %7s %7s %7s %7s %7s %9s\n", "ranks", "wall s", "decisions/s", "x real", "speedup",
                "agent", "work", "wait", "comm", "msgs/dec");
    const Row& base = rows[0];
    for (std::size_t c = 0; c < used.size(); ++c) {
      const Row& r = rows[c];
      const double rate = r.decisions / r.wall;
      // the slowest rank's work beyond the mean over ranks: the barrier's wait
      const double mean_work = r.work / used[c];
      std::printf("%5d %9.2f %10.1f %8.0f %6.2fx %6.1f%% %6.1f%% %6.1f%% %6.1f%% %9.3f\n", used[c], r.wall, rate,
                  r.sim_seconds / r.wall, rate / (base.decisions / base.wall), 100 * r.agent / r.wall,
                  100 * mean_work / r.wall, 100 * (r.slowest - mean_work) / r.wall,
                  100 * (r.exchange - r.slowest) / r.wall,
                  2.0 * (used[c] - 1) * r.exchanges / r.decisions);
    }
    // the same rounds on their CPU critical path: load on the machine slows
    // the wall time of every rank, not the CPU time each rank's work takes
    std::printf("critical path (agent + the slowest rank's env CPU per exchange + comm):\n");
    std::printf("%5s %9s %10s %8s %7s %9s\n", "ranks", "path s", "decisions/s", "x real", "speedup", "imbalance");
    for (std::size_t c = 0; c < used.size(); ++c) {
      const Row& r = rows[c];
      std::printf("%5d %9.2f %10.1f %8.0f %6.2fx %8.1f%%\n", used[c], r.path(), r.decisions / r.path(),
                  r.sim_seconds / r.path(), base.path() / r.path(),
                  100 * (r.slowest_cpu - r.work_cpu / used[c]) / r.path());
    }
    // the inputs of the projection, per decision
    const Row& one = rows[0];
    std::printf("per decision (%d rank): agent %.1f us, env work %.1f us (%.1f us CPU), %.3f simulated s; per exchange %.2f decisions\n",
                used[0], 1e6 * one.agent / one.decisions, 1e6 * one.work / one.decisions, 1e6 * one.work_cpu / one.decisions,
                one.sim_seconds / one.decisions, one.decisions / one.exchanges);
    for (std::size_t c = 1; c < used.size(); ++c) {
      const Row& r = rows[c];
      std::printf("  %d ranks: comm %.1f us per exchange (%.1f us per rank other than 0)\n", used[c],
                  1e6 * (r.exchange - r.slowest) / r.exchanges,
                  1e6 * (r.exchange - r.slowest) / r.exchanges / (used[c] - 1));
    }
  }
  for (MPI_Comm& c : comms)
    if (c != MPI_COMM_NULL) MPI_Comm_free(&c);
  MPI_Finalize();
  return 0;
}
