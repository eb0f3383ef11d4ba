// bench_policy_iteration: the cost of policy iteration (thesis Table 7.2)
// on this machine, for the full models — every applicable transition has
// counts above its threshold, so every (s, a, s') is a nonzero of T:
//   Single-Dribble (Action, Target): the Dribble module's 201,600
//     potential transitions (117,624 applicable: the goalkeeper's 3
//     regions and the PassAction rule) plus the other modules' 28,815;
//   Combined-Dribble (Start, Target): 2,700 potential.
// Measures one evaluation sweep, one improvement step, normalizing every
// row from the counts, and policy iteration from counts to a converged
// policy; prints them beside the thesis's 2005 figures (2.6 GHz PC) and,
// for the improvement, the time scaled to 201,600 transitions.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>

#include "kicker/agents/adp/adp_agent.h"

namespace kicker {
namespace {

// an agent whose table has `per` counts on every possible transition of
// every row (random, so the values differ), all above the thresholds
struct Full {
  MdpModel model;
  AdpConfig config;
  AdpAgent agent;
  explicit Full(DribbleForm form) : model(form), agent(model, config, Rewards{}, 1) {
    std::mt19937_64 rng(7);
    TransitionTable& t = agent.mutable_table();
    for (int row = 0; row < t.num_rows(); ++row) {
      MdpState s = t.row_state(row);
      MdpAction a = t.row_action(row);
      for (MdpState n : model.row_end_states(row)) t.set_count(s, a, n, 20 + static_cast<std::int64_t>(rng() % 50));
    }
    agent.iterate_offline();
  }
  std::int64_t dribble_nonzeros() const {
    std::int64_t n = 0;
    const NormalizedModel& nm = agent.normalized();
    for (int r = 0; r < nm.num_rows(); ++r)
      if (agent.table().row_module(r) == Module::Dribble) n += nm.nnz(r);
    return n;
  }
};

Full& full(DribbleForm f) {
  static std::map<DribbleForm, std::unique_ptr<Full>> cache;
  auto& p = cache[f];
  if (!p) p = std::make_unique<Full>(f);
  return *p;
}

DribbleForm form_of(const benchmark::State& st) { return static_cast<DribbleForm>(st.range(0)); }

void BM_EvaluationSweep(benchmark::State& st) {
  Full& f = full(form_of(st));
  PolicyIteration pi(f.agent.table(), f.config.gamma, Rewards{});
  pi.solve(f.agent.normalized(), f.config.planner);
  for (auto _ : st) benchmark::DoNotOptimize(pi.evaluate_sweep(f.agent.normalized()));
  st.counters["nonzeros"] = static_cast<double>(f.agent.normalized().nonzeros());
}

void BM_ImprovementStep(benchmark::State& st) {
  Full& f = full(form_of(st));
  PolicyIteration pi(f.agent.table(), f.config.gamma, Rewards{});
  pi.solve(f.agent.normalized(), f.config.planner);
  for (auto _ : st) benchmark::DoNotOptimize(pi.improve(f.agent.normalized()));
  st.counters["nonzeros"] = static_cast<double>(f.agent.normalized().nonzeros());
  st.counters["dribble_nonzeros"] = static_cast<double>(f.dribble_nonzeros());
}

void BM_NormalizeAll(benchmark::State& st) {
  Full& f = full(form_of(st));
  NormalizedModel nm(f.agent.table());
  for (auto _ : st) {
    nm.update_all(f.agent.table(), f.config);
    benchmark::ClobberMemory();
  }
}

// from counts to a converged policy: normalize every row, then evaluate
// and improve from scratch (utilities = rewards)
void BM_CountsToConvergedPolicy(benchmark::State& st) {
  Full& f = full(form_of(st));
  NormalizedModel nm(f.agent.table());
  SolveStats last;
  std::int64_t refined = 0;
  for (auto _ : st) {
    nm.update_all(f.agent.table(), f.config);
    PolicyIteration pi(f.agent.table(), f.config.gamma, Rewards{});
    last = pi.solve(nm, f.config.planner);
    refined = pi.total_refined();
    benchmark::DoNotOptimize(pi.utility(MdpState{0}));
  }
  st.counters["steps"] = last.iterations;
  st.counters["sweeps"] = static_cast<double>(last.sweeps);
  st.counters["exact"] = static_cast<double>(last.exact);
  st.counters["refined"] = static_cast<double>(refined);
}

// after one new transition (the Dyna case): renormalize one row and re-plan
// from the previous solution
void BM_ReplanAfterOneTransition(benchmark::State& st) {
  Full& f = full(form_of(st));
  AdpAgent agent = f.agent;
  MdpState s = *state_from_name("RollingAttackerMiddle");
  MdpAction a = to_action(BasicAction::KickFastForward);
  int k = 0;
  for (auto _ : st) {
    agent.observe(Transition{Module::KickImmediately, s, a, (k++ % 2) ? kOpponentGoal : *state_from_name("OpponentDefender"), 1, 1, false});
    agent.plan(PlanBudget::unlimited());
  }
}

constexpr int kCombined = static_cast<int>(DribbleForm::Combined), kSingle = static_cast<int>(DribbleForm::Single);
BENCHMARK(BM_EvaluationSweep)->Arg(kSingle)->Arg(kCombined)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImprovementStep)->Arg(kSingle)->Arg(kCombined)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NormalizeAll)->Arg(kSingle)->Arg(kCombined)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CountsToConvergedPolicy)->Arg(kSingle)->Arg(kCombined)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReplanAfterOneTransition)->Arg(kSingle)->Arg(kCombined)->Unit(benchmark::kMicrosecond);

// the summary beside the thesis (Table 7.2)
class Summary : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) times_[r.benchmark_name()] = r.GetAdjustedCPUTime();  // µs of CPU: the machine is shared
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    auto t = [&](const std::string& name, int form) { return times_["BM_" + name + "/" + std::to_string(form)]; };
    Full& single = full(DribbleForm::Single);
    const double nz = static_cast<double>(single.agent.normalized().nonzeros());
    std::printf("\nTable 7.2 (policy iteration cost), full models, this machine vs thesis (2005, 2.6 GHz):\n");
    std::printf("  %-44s %12s %12s %14s\n", "", "evaluation", "improvement", "counts→policy");
    std::printf("  %-44s %10.1f µs %10.1f µs %12.1f µs\n", "Single (Action,Target), this machine", t("EvaluationSweep", kSingle),
                t("ImprovementStep", kSingle), t("CountsToConvergedPolicy", kSingle));
    std::printf("  %-44s %10.0f µs %10.0f µs\n", "Single (Action,Target), thesis", 5829.0, 7277.0);
    std::printf("  %-44s %10.1f µs %10.1f µs %12.1f µs\n", "Combined (Start,Target), this machine",
                t("EvaluationSweep", kCombined), t("ImprovementStep", kCombined), t("CountsToConvergedPolicy", kCombined));
    std::printf("  %-44s %10.0f µs %10.0f µs\n", "Combined (Start,Target), thesis", 356.0, 726.0);
    std::printf("  improvement over %.0f nonzero transitions (all modules; the Dribble module's %lld): %.1f µs, "
                "scaled to 201,600: %.1f µs (target ≤ 50 µs)\n",
                nz, static_cast<long long>(single.dribble_nonzeros()), t("ImprovementStep", kSingle),
                t("ImprovementStep", kSingle) * 201600.0 / nz);
    std::printf("  evaluation sweep: %.2f µs (target ≤ 5 µs); counts to converged policy: %.0f µs (target ≤ 2000 µs)\n",
                t("EvaluationSweep", kSingle), t("CountsToConvergedPolicy", kSingle));
    std::printf("  re-plan after one new transition (Dyna): Single %.1f µs, Combined %.1f µs\n",
                t("ReplanAfterOneTransition", kSingle), t("ReplanAfterOneTransition", kCombined));
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace
}  // namespace kicker

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  kicker::Summary summary;
  benchmark::RunSpecifiedBenchmarks(&summary);
  benchmark::Shutdown();
}
