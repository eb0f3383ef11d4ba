// bench_action_cycle: what the robot's own code costs per 20 ms cycle, beside
// the physics of that cycle (issue: world model + classifier + action tick).
//
//   BM_WorldModelUpdate   WorldModel::update() on a rolling, noisy ball
//   BM_ClassifyEnd        + the MDP state classifier (classify_end)
//   BM_LockFastTick       + a LockFast tick (the costliest action per cycle)
//   BM_PhysicsCycle       one SimTable cycle (read + write: 10 substeps)
//
// The summary prints the robot-side cycle in µs and its fraction of the
// physics cycle, both measured in this run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "kicker/env/actions/lock_actions.h"
#include "kicker/env/mdp/state_classifier.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/paths.h"
#include "kicker/env/world/world_model.h"

namespace {

using namespace kicker;

std::map<std::string, double> g_ns;  // benchmark name → ns per iteration

// a ball rolling back and forth past the defender, seen with 3 mm noise
struct Feed {
  std::mt19937 rng{3};
  std::normal_distribution<double> noise{0.0, 0.003};
  double t = 0;
  Observation next() {
    Observation o;
    t += 0.02;
    o.time = t;
    o.ball_time = t - 0.02;
    double x = -0.375 + 0.2 * std::sin(t);
    o.ball = Vec2{x + noise(rng), 0.1 + noise(rng)};
    return o;
  }
};

void BM_WorldModelUpdate(benchmark::State& state) {
  TableConfig t = TableConfig::load(data_path("configs/table.json"));
  WorldModel w(t, WorldModelConfig::load(data_path("configs/world.json")));
  Feed feed;
  for (auto _ : state) {
    w.update(feed.next());
    benchmark::DoNotOptimize(w.situation());
  }
}
BENCHMARK(BM_WorldModelUpdate);

void BM_ClassifyEnd(benchmark::State& state) {
  TableConfig t = TableConfig::load(data_path("configs/table.json"));
  WorldModel w(t, WorldModelConfig::load(data_path("configs/world.json")));
  Feed feed;
  for (auto _ : state) {
    w.update(feed.next());
    auto s = classify_end(w.situation());
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_ClassifyEnd);

void BM_LockFastTick(benchmark::State& state) {
  TableConfig t = TableConfig::load(data_path("configs/table.json"));
  WorldModel w(t, WorldModelConfig::load(data_path("configs/world.json")));
  ActionConfig a = ActionConfig::load(data_path("configs/actions.json"));
  LockFast lock(RodRole::Defender, a);
  RodCommands cmds{};
  Feed feed;
  for (auto _ : state) {
    w.update(feed.next());
    auto s = classify_end(w.situation());
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(lock.tick(w, cmds));
  }
}
BENCHMARK(BM_LockFastTick);

void BM_PhysicsCycle(benchmark::State& state) {
  SimTable sim(SimConfig::load(data_path("configs/sim.json")));
  sim.reset(1);
  sim.place_ball({0.2, 0.1, sim.table().ball.radius}, {-0.5, 0.2, 0});
  RodCommands cmds{};
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.read());
    sim.write(cmds);
    if (++k % 200 == 0) sim.place_ball({0.2, 0.1, sim.table().ball.radius}, {-0.5, 0.2, 0});
  }
}
BENCHMARK(BM_PhysicsCycle);

class Collect : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration) g_ns[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collect reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double robot = g_ns["BM_LockFastTick"], physics = g_ns["BM_PhysicsCycle"];
  if (robot > 0 && physics > 0) {
    std::printf("\nsummary (this run):\n");
    std::printf("  world model update            %8.2f us\n", g_ns["BM_WorldModelUpdate"] / 1e3);
    std::printf("  + classifier                  %8.2f us\n", g_ns["BM_ClassifyEnd"] / 1e3);
    std::printf("  + LockFast tick (robot cycle) %8.2f us\n", robot / 1e3);
    std::printf("  physics cycle (10 substeps)   %8.2f us\n", physics / 1e3);
    std::printf("  robot cycle / physics cycle   %8.4f\n", robot / physics);
  }
  return 0;
}
