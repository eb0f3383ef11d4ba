#include "kicker/agents/training/mpi/mpi_round_envs.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace kicker {
namespace {

constexpr int kCommandTag = 11, kReportTag = 12;
enum Command : std::uint8_t { kBegin = 0, kStep = 1, kStop = 2 };

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::vector<int> envs_of_rank(int envs, int rank, int size) {
  std::vector<int> out;
  for (int k = rank; k < envs; k += size) out.push_back(k);
  return out;
}

MpiRoundEnvs::MpiRoundEnvs(const MpiComm& comm, const MdpEnvConfig& env, const TrainOptions& o, const MpiWait& wait)
    : comm_(comm), env_config_(env), own_(o.env_configs), wait_(wait), pool_(std::max(1, std::min(o.threads, (o.envs + comm.size - 1) / comm.size))) {
  if (comm.rank != 0) throw std::logic_error("MpiRoundEnvs lives on rank 0");
  const RoundSpec spec = round_spec(o);
  for (int k : envs_of_rank(o.envs, 0, comm.size)) mine_.emplace_back(env_config_of(env_config_, own_, k), spec, k);
  reports_.resize(static_cast<std::size_t>(o.envs));
  commands_.resize(static_cast<std::size_t>(comm.size));
}

MpiRoundEnvs::~MpiRoundEnvs() {
  WireWriter stop;
  stop.put(kStop);
  std::vector<MPI_Request> sent;
  for (int r = 1; r < comm_.size; ++r) sent.push_back(send_bytes(comm_, r, kCommandTag, stop.bytes()));
  for (MPI_Request& q : sent) wait_sent(q, wait_);
}

template <class Own>
void MpiRoundEnvs::exchange(const std::vector<char>& to, Own&& own) {
  const double t0 = now();
  std::vector<MPI_Request> sent;
  for (int r = 1; r < comm_.size; ++r)
    if (to[static_cast<std::size_t>(r)]) sent.push_back(send_bytes(comm_, r, kCommandTag, commands_[static_cast<std::size_t>(r)].bytes()));
  const double w0 = now(), c0 = process_cpu_seconds();
  own();
  double slowest = now() - w0, work = slowest;
  double slowest_cpu = process_cpu_seconds() - c0, work_cpu = slowest_cpu;
  for (MPI_Request& q : sent) wait_sent(q, wait_);
  for (int r = 1; r < comm_.size; ++r) {
    if (!to[static_cast<std::size_t>(r)]) continue;
    recv_bytes(comm_, r, kReportTag, reply_, wait_);
    WireReader in(reply_.data(), reply_.size());
    const double theirs = in.get<double>(), theirs_cpu = in.get<double>();
    slowest = std::max(slowest, theirs);
    work += theirs;
    slowest_cpu = std::max(slowest_cpu, theirs_cpu);
    work_cpu += theirs_cpu;
    const auto n = in.get<std::uint32_t>();
    for (std::uint32_t j = 0; j < n; ++j) {
      const int k = in.get<int>();
      if (k < 0 || k >= size() || k % comm_.size != r) throw std::runtime_error("MPI round: a report for another rank's env");
      read_report(in, reports_[static_cast<std::size_t>(k)]);
    }
    in.finish();
  }
  ++costs_.exchanges;
  costs_.exchange_seconds += now() - t0;
  costs_.slowest_seconds += slowest;
  costs_.work_seconds += work;
  costs_.slowest_cpu_seconds += slowest_cpu;
  costs_.work_cpu_seconds += work_cpu;
}

const std::vector<EnvReport>& MpiRoundEnvs::begin(int round, std::uint64_t round_seed) {
  std::vector<char> to(static_cast<std::size_t>(comm_.size), 1);
  for (int r = 1; r < comm_.size; ++r) {
    WireWriter& w = commands_[static_cast<std::size_t>(r)];
    w.clear();
    w.put(kBegin);
    w.put(round);
    w.put(round_seed);
  }
  exchange(to, [&] {
    pool_.run(static_cast<int>(mine_.size()), [&](int j) {
      RoundEnv& e = mine_[static_cast<std::size_t>(j)];
      e.begin(round, round_seed, reports_[static_cast<std::size_t>(e.index())]);
    });
  });
  return reports_;
}

const std::vector<EnvReport>& MpiRoundEnvs::step(std::span<const int> envs, std::span<const int> actions) {
  // the actions, batched per rank
  std::vector<char> to(static_cast<std::size_t>(comm_.size), 0);
  std::vector<std::uint32_t> count(static_cast<std::size_t>(comm_.size), 0);
  for (int k : envs) ++count[static_cast<std::size_t>(k % comm_.size)];
  for (int r = 1; r < comm_.size; ++r) {
    WireWriter& w = commands_[static_cast<std::size_t>(r)];
    w.clear();
    if (count[static_cast<std::size_t>(r)] == 0) continue;
    to[static_cast<std::size_t>(r)] = 1;
    w.put(kStep);
    w.put(count[static_cast<std::size_t>(r)]);
  }
  std::vector<std::pair<int, int>> own;  // (index in mine_, action)
  for (std::size_t j = 0; j < envs.size(); ++j) {
    const int k = envs[j], r = k % comm_.size;
    if (r == 0) {
      own.emplace_back(k / comm_.size, actions[j]);
    } else {
      commands_[static_cast<std::size_t>(r)].put(k);
      commands_[static_cast<std::size_t>(r)].put(actions[j]);
    }
  }
  exchange(to, [&] {
    pool_.run(static_cast<int>(own.size()), [&](int j) {
      RoundEnv& e = mine_[static_cast<std::size_t>(own[static_cast<std::size_t>(j)].first)];
      e.step(own[static_cast<std::size_t>(j)].second, reports_[static_cast<std::size_t>(e.index())]);
    });
  });
  return reports_;
}

void serve_round_envs(const MpiComm& comm, const MdpEnvConfig& env, const TrainOptions& o, const MpiWait& wait) {
  if (comm.rank == 0) throw std::logic_error("serve_round_envs runs on ranks other than 0");
  const RoundSpec spec = round_spec(o);
  std::vector<RoundEnv> mine;
  const std::vector<int> indices = envs_of_rank(o.envs, comm.rank, comm.size);
  for (int k : indices) mine.emplace_back(env_config_of(env, o.env_configs, k), spec, k);
  std::vector<EnvReport> reports(mine.size());
  ThreadPool pool(std::max(1, std::min(o.threads, static_cast<int>(mine.size()))));
  std::vector<char> in_bytes;
  std::vector<int> which, actions;
  WireWriter out;
  for (;;) {
    recv_bytes(comm, 0, kCommandTag, in_bytes, wait);
    WireReader in(in_bytes.data(), in_bytes.size());
    const auto command = in.get<std::uint8_t>();
    if (command == kStop) return;
    const double w0 = now(), c0 = process_cpu_seconds();
    which.clear();
    if (command == kBegin) {
      const int round = in.get<int>();
      const auto seed = in.get<std::uint64_t>();
      in.finish();
      for (std::size_t j = 0; j < mine.size(); ++j) which.push_back(static_cast<int>(j));
      pool.run(static_cast<int>(mine.size()), [&](int j) { mine[static_cast<std::size_t>(j)].begin(round, seed, reports[static_cast<std::size_t>(j)]); });
    } else if (command == kStep) {
      const auto n = in.get<std::uint32_t>();
      actions.clear();
      for (std::uint32_t j = 0; j < n; ++j) {
        const int k = in.get<int>();
        if (k < 0 || k % comm.size != comm.rank || k / comm.size >= static_cast<int>(mine.size()))
          throw std::runtime_error("MPI round: an action for another rank's env");
        which.push_back(k / comm.size);
        actions.push_back(in.get<int>());
      }
      in.finish();
      pool.run(static_cast<int>(which.size()), [&](int j) {
        const auto i = static_cast<std::size_t>(which[static_cast<std::size_t>(j)]);
        mine[i].step(actions[static_cast<std::size_t>(j)], reports[i]);
      });
    } else {
      throw std::runtime_error("MPI round: unknown command");
    }
    const double work = now() - w0, work_cpu = process_cpu_seconds() - c0;
    out.clear();
    out.put(work);
    out.put(work_cpu);
    out.put(static_cast<std::uint32_t>(which.size()));
    for (int i : which) {
      out.put(indices[static_cast<std::size_t>(i)]);
      write_report(out, reports[static_cast<std::size_t>(i)]);
    }
    MPI_Request q = send_bytes(comm, 0, kReportTag, out.bytes());
    wait_sent(q, wait);
  }
}

}  // namespace kicker
