// bench_round_schedule: what bounds kicker train's rounds on K cores — the
// Trainer's rounds played on one thread with every decision's CPU time
// recorded, then replayed under ways of placing decisions on K ranks, each
// decision as long as it was measured (no communication, no agent):
//   static     env k on rank k mod K, every exchange waits for the slowest
//              rank (what MpiRoundEnvs and the Trainer do: exact)
//   migrate    each exchange's decisions handed to whichever rank is free
//              first, in env order, as if an env could move between ranks
//              for free (needs the whole env's state to travel; exact)
//   longest    the same, longest first, knowing each decision's length in
//              advance (no schedule can know it; the bound of placing)
//   stale D    static placement, but a rank may start env k's next
//              decision once the exchange D before it is counted everywhere
//              (the agent choosing on counts D exchanges old: not exact)
// The ratios are one rank's time over each schedule's: the speed-up each
// would allow.
//
//   build/benchmarks/bench_round_schedule [--envs 16] [--round-seconds 120] [--rounds 2]
//       [--ranks 2,4] [--opponent blocked] [--dribble combined] [--seed 1] [--overlay F ...]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "kicker/agents/training/trainer.h"
#include "train_bench_args.h"

using namespace kicker;

namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// one exchange: each stepped env and its decision's CPU seconds, in env order
struct Exchange {
  int round = 0;
  std::vector<std::pair<int, double>> decisions;
};

// the Trainer's envs on this thread, one at a time, every decision timed
class TimedRoundEnvs : public RoundEnvs {
 public:
  TimedRoundEnvs(const MdpEnvConfig& env, const RoundSpec& spec) {
    for (int k = 0; k < spec.envs; ++k) envs_.emplace_back(env, spec, k);
    reports_.resize(static_cast<std::size_t>(spec.envs));
  }
  int size() const override { return static_cast<int>(envs_.size()); }
  const std::vector<EnvReport>& begin(int round, std::uint64_t round_seed) override {
    round_ = round;
    for (RoundEnv& e : envs_) e.begin(round, round_seed, reports_[static_cast<std::size_t>(e.index())]);
    return reports_;
  }
  const std::vector<EnvReport>& step(std::span<const int> envs, std::span<const int> actions) override {
    Exchange x{round_, {}};
    for (std::size_t j = 0; j < envs.size(); ++j) {
      const auto k = static_cast<std::size_t>(envs[j]);
      const double t0 = thread_cpu_seconds();
      envs_[k].step(actions[j], reports_[k]);
      x.decisions.emplace_back(envs[j], thread_cpu_seconds() - t0);
    }
    trace_.push_back(std::move(x));
    return reports_;
  }
  const RoundEnvCosts& costs() const override { return costs_; }
  const std::vector<Exchange>& trace() const { return trace_; }

 private:
  std::vector<RoundEnv> envs_;
  std::vector<EnvReport> reports_;
  RoundEnvCosts costs_;
  std::vector<Exchange> trace_;
  int round_ = 0;
};

// the largest load after handing `lengths` in order to whichever of K ranks is free first
double first_free(const std::vector<double>& lengths, int ranks) {
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  for (double w : lengths) *std::min_element(load.begin(), load.end()) += w;
  return *std::max_element(load.begin(), load.end());
}

// each rank's share of an exchange, env k on rank k mod K
std::vector<double> rank_loads(const Exchange& x, int ranks) {
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  for (const auto& [k, w] : x.decisions) load[static_cast<std::size_t>(k % ranks)] += w;
  return load;
}

double static_time(const std::vector<Exchange>& trace, int ranks) {
  double t = 0;
  for (const Exchange& x : trace) {
    const std::vector<double> load = rank_loads(x, ranks);
    t += *std::max_element(load.begin(), load.end());
  }
  return t;
}

double migrate_time(const std::vector<Exchange>& trace, int ranks, bool longest_first) {
  double t = 0;
  for (const Exchange& x : trace) {
    std::vector<double> lengths;
    for (const auto& d : x.decisions) lengths.push_back(d.second);
    if (longest_first) std::sort(lengths.rbegin(), lengths.rend());
    t += first_free(lengths, ranks);
  }
  return t;
}

// static placement; rank r starts its share of exchange n once it has
// finished exchange n − 1 and every rank has finished exchange n − 1 − D
// (the exchanges of a round; rounds still wait for each other)
double stale_time(const std::vector<Exchange>& trace, int ranks, int depth) {
  double t = 0;
  std::size_t i = 0;
  while (i < trace.size()) {
    const int round = trace[i].round;
    std::vector<double> finished(static_cast<std::size_t>(ranks), 0.0), all;  // all[n]: every rank done with n
    for (int n = 0; i < trace.size() && trace[i].round == round; ++i, ++n) {
      const std::vector<double> load = rank_loads(trace[i], ranks);
      const double counted = n - 1 - depth >= 0 ? all[static_cast<std::size_t>(n - 1 - depth)] : 0.0;
      for (int r = 0; r < ranks; ++r)
        finished[static_cast<std::size_t>(r)] = std::max(finished[static_cast<std::size_t>(r)], counted) + load[static_cast<std::size_t>(r)];
      all.push_back(*std::max_element(finished.begin(), finished.end()));
    }
    t += all.empty() ? 0.0 : all.back();
  }
  return t;
}


}  // namespace

int main(int argc, char** argv) {
  bench::TrainBenchArgs a;
  a.ranks = {2, 4};
  a.rounds = 2;
  TrainOptions& o = a.options;
  o.envs = 16;
  o.threads = 1;
  o.round_seconds = 120;
  o.sim_hours = 1e9;
  for (int i = 1; i < argc; i += 2) {
    try {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_round_schedule: %s needs a value\n", argv[i]);
        return 2;
      }
      if (!bench::take_train_option(argv[i], argv[i + 1], a)) {
        std::fprintf(stderr, "bench_round_schedule: unknown option %s\n", argv[i]);
        return 2;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_round_schedule: %s\n", e.what());
      return 2;
    }
  }
  const int rounds = a.rounds;
  const std::vector<int> ranks = a.ranks;
  if (o.envs < 1 || rounds < 1 || !(o.round_seconds > 0) || ranks.empty() ||
      std::any_of(ranks.begin(), ranks.end(), [](int k) { return k < 1; })) {
    std::fprintf(stderr, "bench_round_schedule: envs, rounds, round seconds and ranks must be positive\n");
    return 2;
  }
  o.threads = 1;  // the decisions are timed one after another
  const std::string opponent = a.opponent, dribble = a.dribble;
  const MdpEnvConfig env = bench::train_bench_env(a);
  const AdpConfig adp = AdpConfig::load(data_path("configs/adp.json"));

  auto envs = std::make_unique<TimedRoundEnvs>(env, round_spec(o));
  const TimedRoundEnvs& timed = *envs;
  Trainer t(env, adp, o, std::move(envs));
  for (int r = 0; r < rounds; ++r) {
    t.play_round();
    std::fprintf(stderr, "  round %d of %d: %zu exchanges so far\n", r + 1, rounds, timed.trace().size());
  }
  const std::vector<Exchange>& trace = timed.trace();
  double one = 0, decisions = 0;
  for (const Exchange& x : trace)
    for (const auto& d : x.decisions) {
      one += d.second;
      decisions += 1;
    }
  std::printf("bench_round_schedule: %d envs, %d round(s) of %.0f s vs %s (%s dribble): %zu exchanges, %.0f decisions, "
              "%.2f per exchange; one rank %.2f s of env CPU (agent %.2f s, left out)\n",
              o.envs, rounds, o.round_seconds, opponent.c_str(), dribble.c_str(), trace.size(), decisions,
              decisions / static_cast<double>(trace.size()), one, t.agent_seconds());
  std::printf("%5s %9s %9s %9s %9s %9s %9s\n", "ranks", "static", "migrate", "longest", "stale 1", "stale 2", "stale 4");
  for (int k : ranks)
    std::printf("%5d %8.3fx %8.3fx %8.3fx %8.3fx %8.3fx %8.3fx\n", k, one / static_time(trace, k),
                one / migrate_time(trace, k, false), one / migrate_time(trace, k, true), one / stale_time(trace, k, 1),
                one / stale_time(trace, k, 2), one / stale_time(trace, k, 4));
  return 0;
}
