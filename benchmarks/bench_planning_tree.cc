// bench_planning_tree: what the planning tree costs per decision — playouts
// per second, nodes and playouts per decision, and decision latency
// (median, p99, and the share within one 20 ms cycle) for depths 1, 2, 3
// on one core, then depth 3 with a deadline (the deepest complete layer
// decides), with playouts spread over worker threads, and depth 3 polled
// once per cycle as the hardware runner asks (AsyncSelector) within an
// asynchronous deadline (optionally with a longer playout horizon). The decisions are
// real ones: the robot's knowledge (DecisionContext) at the decision points
// of games the decision tree plays against a scripted opponent, fixed seeds.
//
//   build/benchmarks/bench_planning_tree [--opponent NAME] [--decisions N] [--threads K]
//                                        [--deadline S] [--planner FILE]
//                                        [--async-deadline S] [--async-horizon S]
//
// Thesis §2.2: on a 2.6 GHz PC of 2005, two layers within one 20 ms cycle.
// The machine here is shared (2 cores, other jobs): latencies are noisy,
// compare the rows of one run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "kicker/agents/baselines/decision_tree.h"
#include "kicker/agents/planning/planner_setup.h"
#include "kicker/env/world/paths.h"

using namespace kicker;

namespace {

struct Decision {
  MdpState state;
  OwnedMask mask;
  DecisionContext context;
};

// the decision points (with a choice) of decision-tree games
std::vector<Decision> record(const MdpEnvConfig& c, int n) {
  std::vector<Decision> out;
  MdpEnv env(c);
  DecisionTreeSelector tree(env.model());
  for (std::uint64_t seed = 1; static_cast<int>(out.size()) < n; ++seed) {
    auto [state, info] = env.reset(seed);
    for (;;) {
      if (info.action_mask.count() > 1 && static_cast<int>(out.size()) < n)
        out.push_back({MdpState{state}, OwnedMask(info.action_mask), decision_context(env.player().world())});
      MdpStepResult r = env.step(tree.choose(MdpState{state}, info.action_mask).id);
      state = r.observation;
      info = std::move(r.info);
      if (r.terminated || r.truncated || static_cast<int>(out.size()) >= n) break;
    }
  }
  return out;
}

// the CPU seconds this process got (every thread): the machine is shared,
// and CPU time is what one core would need without the other jobs
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void row(const char* label, const PlannerSetup& setup, const MdpModel& model, const std::vector<Decision>& ds) {
  PlanningTree tree(setup.model, model, setup.config);
  std::vector<double> latency, cpu;
  std::vector<int> depth;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < ds.size(); ++i) {
    tree.perceive(ds[i].context);
    const auto a = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    tree.choose(ds[i].state, ds[i].mask.view());
    latency.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
    cpu.push_back(cpu_seconds() - c0);
    depth.push_back(tree.stats().last_depth);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r  %s: %zu/%zu decisions, %.1f/s, ETA %.0f s   ", label, i + 1, ds.size(),
                 static_cast<double>(i + 1) / el, el / static_cast<double>(i + 1) * static_cast<double>(ds.size() - i - 1));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double cpu_total = 0;
  for (double c : cpu) cpu_total += c;
  std::fprintf(stderr, "\r%60s\r", "");
  const PlanningTree::Stats& s = tree.stats();
  const double n = static_cast<double>(ds.size());
  const double within = static_cast<double>(std::count_if(cpu.begin(), cpu.end(), [](double l) { return l <= 0.02; })) / n;
  std::vector<int> at(kMaxPlanningDepth + 1, 0);
  for (int d : depth) ++at[static_cast<std::size_t>(d)];
  std::string reached;
  for (int d = 0; d <= kMaxPlanningDepth; ++d)
    if (at[static_cast<std::size_t>(d)] > 0) reached += " d" + std::to_string(d) + ":" + std::to_string(at[static_cast<std::size_t>(d)]);
  std::printf("%-26s %8.0f %8.0f %7.1f %8.1f %7.1f %7.1f %7.1f %7.1f %6.0f%% %6.1f%%  %s\n", label,
              static_cast<double>(s.playouts) / wall, static_cast<double>(s.playouts) / std::max(cpu_total, 1e-9),
              static_cast<double>(s.nodes) / n, static_cast<double>(s.playouts) / n, 1e3 * quantile(latency, 0.5),
              1e3 * quantile(latency, 0.99), 1e3 * quantile(cpu, 0.5), 1e3 * quantile(cpu, 0.99), 100 * within,
              s.playouts > 0 ? 100.0 * static_cast<double>(s.unplayed) / static_cast<double>(s.playouts) : 0.0,
              reached.c_str());
  std::fflush(stdout);
}

// the planner as the hardware runner asks it: poll() once per 20 ms control
// cycle while it plans on its own thread, until it answers or its deadline
// passes; the cycles waited and the layers it completed
void async_row(const char* label, const PlannerSetup& setup, const MdpModel& model, const std::vector<Decision>& ds) {
  PlanningTree tree(setup.model, model, setup.config);
  std::vector<double> waited;
  std::vector<int> depth;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    tree.perceive(ds[i].context);
    int cycles = 0;
    while (!tree.poll(ds[i].state, ds[i].mask.view())) {
      ++cycles;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    waited.push_back(cycles);
    depth.push_back(tree.stats().last_depth);
    std::fprintf(stderr, "\r  %s: %zu/%zu decisions   ", label, i + 1, ds.size());
  }
  std::fprintf(stderr, "\r%60s\r", "");
  std::vector<int> at(kMaxPlanningDepth + 1, 0);
  for (int d : depth) ++at[static_cast<std::size_t>(d)];
  std::string reached;
  for (int d = 0; d <= kMaxPlanningDepth; ++d)
    if (at[static_cast<std::size_t>(d)] > 0) reached += " d" + std::to_string(d) + ":" + std::to_string(at[static_cast<std::size_t>(d)]);
  std::printf("%-26s cycles waited p50 %.0f, p99 %.0f, max %.0f; depth reached%s\n", label, quantile(waited, 0.5),
              quantile(waited, 0.99), quantile(waited, 1.0), reached.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string opponent = "blocked", planner = "configs/planner.json";
  int decisions = 40, threads = 2;
  double deadline = 0.018, async_deadline = 0.1, async_horizon = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--opponent")) opponent = argv[i + 1];
    else if (!std::strcmp(argv[i], "--decisions")) decisions = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--deadline")) deadline = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--planner")) planner = argv[i + 1];
    else if (!std::strcmp(argv[i], "--async-deadline")) async_deadline = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--async-horizon")) async_horizon = std::atof(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  MdpEnvConfig c = MdpEnvConfig::load(data_path("configs/mdp_env.json"));
  c.opponent = opponent;
  const MdpModel model(c.dribble);
  PlannerConfig pc = PlannerConfig::load(data_path(planner));
  pc.deadline = 0;
  pc.threads = 1;
  const std::vector<Decision> ds = record(c, decisions);
  std::printf("planning tree: %d decisions of decision-tree games vs %s; horizon %.2f s, reactions %zu\n",
              decisions, opponent.c_str(), pc.horizon, pc.reactions.size());
  std::printf("  actions per layer %d/%d/%d, reactions per layer %d/%d/%d (thesis: depth 2 within 20 ms on a 2.6 GHz PC)\n",
              pc.actions_per_layer[0], pc.actions_per_layer[1], pc.actions_per_layer[2], pc.reactions_per_layer[0],
              pc.reactions_per_layer[1], pc.reactions_per_layer[2]);
  std::printf("%-26s %8s %8s %7s %8s %7s %7s %7s %7s %7s %7s  %s\n", "", "pl/s", "pl/cpu-s", "nodes/d", "pl/d",
              "p50 ms", "p99 ms", "cpu p50", "cpu p99", "cpu<=20", "unplay", "depth reached");
  std::printf("  (pl: playouts; /d: per decision; latency in wall ms, then in CPU ms of this process; cpu<=20: decisions\n"
              "   within 20 ms of CPU; unplay: playouts whose Player did not reach a decision allowing the action)\n");
  const std::string scratch = "/tmp/kicker-bench-planner";
  for (int depth = 1; depth <= 3; ++depth) {
    PlannerConfig p = pc;
    p.depth = depth;
    row(("depth " + std::to_string(depth) + ", 1 core").c_str(), planner_setup(p, c, scratch), model, ds);
  }
  char label[64];
  PlannerConfig p = pc;
  p.depth = 3;
  p.deadline = deadline;
  std::snprintf(label, sizeof label, "depth 3, %.0f ms deadline", 1e3 * deadline);
  row(label, planner_setup(p, c, scratch), model, ds);
  p.deadline = 0;
  p.threads = threads;
  std::snprintf(label, sizeof label, "depth 3, %d threads", threads);
  row(label, planner_setup(p, c, scratch), model, ds);
  // the runner's way: depth 3 across cycles, within the asynchronous deadline
  p.threads = 1;
  p.deadline = async_deadline;
  if (async_horizon > 0) p.horizon = async_horizon;
  std::snprintf(label, sizeof label, "depth 3, async %.0f ms", 1e3 * async_deadline);
  if (async_horizon > 0) std::snprintf(label, sizeof label, "d3 async %.0f ms, h %.1f s", 1e3 * async_deadline, async_horizon);
  async_row(label, planner_setup(p, c, scratch), model, ds);
  return 0;
}
