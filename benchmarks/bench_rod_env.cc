// bench_rod_env: how fast the simulation runs, from the bare physics up to
// one RodEnv control cycle.
//
//   BM_RawMjStep        mj_step on assets/table.xml alone, zero controls
//   BM_RawMjStepRolling the same with the ball rolling (diagnostic)
//   BM_SimTableSubstep  SimTable::substep(): drive model on 16 axes + mj_step
//   BM_RodEnvStep       RodEnv::step(): one 20 ms cycle (opponent policy,
//                       substeps_per_cycle() substeps, sensing, observation)
//
// Counters: steps/s (physics steps per wall second), cycles/s (control cycles
// per wall second) and RTF (simulated seconds per wall second). All times are
// wall-clock (UseRealTime). After the run a summary compares one RodEnv cycle
// with substeps_per_cycle() raw mj_steps, all from this one run:
//   overhead = t(RodEnv cycle) / (substeps_per_cycle × t(raw mj_step)),
// target ≤ 1.15.
//
// By default each benchmark runs 5 × 0.4 s, repetitions randomly interleaved,
// and the summary uses the medians (about 15 s in all). The usual Google
// Benchmark flags apply and override these defaults (--benchmark_filter,
// --benchmark_min_time, --benchmark_repetitions=1, --benchmark_out=file.json).

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iterator>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "kicker/env/gym/rod_env.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/paths.h"

namespace {

// the defaults, before any flags given on the command line (later flags win):
// 5 repetitions of 0.4 s each, randomly interleaved so that a change of the
// machine's load hits all benchmarks alike, and the medians shown; about 15 s
const char* const kDefaultFlags[] = {
    "--benchmark_repetitions=5",
    "--benchmark_enable_random_interleaving=true",
    "--benchmark_min_time=0.4",
    "--benchmark_display_aggregates_only=true",
};

// filled in by the benchmarks, read by the summary
struct Facts {
  double timestep = 0;        // s per physics step
  double control_period = 0;  // s per RodEnv cycle
  int substeps_per_cycle = 0;
};
Facts g_facts;

// mean contacts and solver iterations per physics step (sampled once per
// iteration): the physics' cost depends on the state, so these tell apart a
// slower state from a slower code path
struct PhysicsLoad {
  double contacts = 0, solver_iters = 0;
  void add(const mjData* d) {
    contacts += d->ncon;
    solver_iters += d->solver_iter;
  }
  void report(benchmark::State& state) const {
    const double n = static_cast<double>(state.iterations());
    state.counters["contacts"] = n > 0 ? contacts / n : 0;
    state.counters["solver_it"] = n > 0 ? solver_iters / n : 0;
  }
};

// raw physics: the table model alone, zero controls (the position servos in
// the model then hold every rod at 0). At rest (BM_RawMjStep, the reference
// of the overhead ratio) the ball lies still and the solver has next to
// nothing to do; rolling (BM_RawMjStepRolling, a diagnostic) the ball starts
// at 0.36 m/s and the state is restarted every 3 s, so the contacts resemble
// those of an episode.
void raw_mj_step(benchmark::State& state, bool rolling) {
  const std::string file = kicker::data_path("assets/table.xml").string();
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  if (!m) {
    state.SkipWithError((file + ": " + error).c_str());
    return;
  }
  mjData* d = mj_makeData(m);
  const int ball_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "ball")];
  auto restart = [&] {
    mj_resetData(m, d);
    if (rolling && ball_dof >= 0) d->qvel[ball_dof + 0] = 0.3, d->qvel[ball_dof + 1] = 0.2;
    mj_forward(m, d);
  };
  restart();
  const double restart_after = rolling ? 3 : 60;  // s simulated
  PhysicsLoad load;
  for (auto _ : state) {
    mj_step(m, d);
    load.add(d);
    if (d->time > restart_after) {
      state.PauseTiming();
      restart();
      state.ResumeTiming();
    }
  }
  const double steps = static_cast<double>(state.iterations());
  g_facts.timestep = m->opt.timestep;
  state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["RTF"] = benchmark::Counter(steps * m->opt.timestep, benchmark::Counter::kIsRate);
  load.report(state);
  mj_deleteData(d);
  mj_deleteModel(m);
}
void BM_RawMjStep(benchmark::State& state) { raw_mj_step(state, false); }
void BM_RawMjStepRolling(benchmark::State& state) { raw_mj_step(state, true); }

// the rod commands both benchmarks below start from: every rod of the robot
// sliding and turning a little at moderate speed
kicker::RodCommands mild_commands(const kicker::SimTable& table) {
  kicker::RodCommands c{};
  for (int i = 0; i < kicker::kRodsPerTeam; ++i) {
    const double travel = table.table().rods[i].travel;
    c[i].slide = 0.3 * travel * (i % 2 == 0 ? 1 : -1);
    c[i].angle = 0.4;
    c[i].slide_speed = 0.5;
    c[i].angle_speed = 5;
  }
  return c;
}

// SimTable::substep(): the drive model on all 16 axes, then mj_step
void BM_SimTableSubstep(benchmark::State& state) {
  try {
    kicker::SimTable table(kicker::SimConfig::load(kicker::data_path("configs/sim.json")));
    table.reset(1);
    table.place_ball({0.05, 0.1, table.ball().position.z}, {0.3, 0.2, 0});
    const kicker::RodCommands commands = mild_commands(table);
    table.write(commands);  // sets the commands (and runs one cycle)
    const int per_cycle = table.substeps_per_cycle();
    int n = 0;
    PhysicsLoad load;
    for (auto _ : state) {
      table.substep();
      load.add(table.data());
      if (++n == 3000 * per_cycle) {  // a minute of play: start again
        state.PauseTiming();
        n = 0;
        table.reset(1);
        table.place_ball({0.05, 0.1, table.ball().position.z}, {0.3, 0.2, 0});
        table.write(commands);
        state.ResumeTiming();
      }
    }
    const double steps = static_cast<double>(state.iterations());
    const double dt = table.config().control_period / per_cycle;
    state.counters["steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
    state.counters["RTF"] = benchmark::Counter(steps * dt, benchmark::Counter::kIsRate);
    load.report(state);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

// one RodEnv::step() per iteration, a fixed 1 s sequence of mildly moving
// actions played in a loop, reset (timed: it is part of running episodes)
// when the episode ends
void BM_RodEnvStep(benchmark::State& state) {
  try {
    kicker::RodEnv env(kicker::RodEnvConfig::load(kicker::data_path("configs/rod_env.json")));
    const std::size_t n_action = static_cast<std::size_t>(env.action_space().shape.at(0));
    const double period = env.config().sim.control_period;
    const int per_cycle = env.sim().substeps_per_cycle();
    const int n_seq = static_cast<int>(std::lround(1.0 / period));
    std::vector<std::vector<double>> actions(static_cast<std::size_t>(n_seq), std::vector<double>(n_action, 0.0));
    for (int k = 0; k < n_seq; ++k) {
      const double phase = 2 * std::numbers::pi * k / n_seq;
      std::vector<double>& a = actions[static_cast<std::size_t>(k)];
      for (std::size_t r = 0; r + 3 < n_action; r += 4) {
        const double shift = 0.7 * static_cast<double>(r / 4);
        a[r + 0] = 0.4 * std::sin(phase + shift);  // slide, normalised to travel
        a[r + 1] = 0.5 * std::sin(phase + shift);  // angle (rad)
        a[r + 2] = 0.5;                            // speed scale
        a[r + 3] = 0.5;                            // torque scale
      }
    }
    env.reset(42);
    std::size_t k = 0;
    std::int64_t episodes = 1;
    PhysicsLoad load;
    for (auto _ : state) {
      kicker::StepResult r = env.step(actions[k]);
      load.add(env.sim().data());  // the cycle's last substep
      if (++k == actions.size()) k = 0;
      if (r.terminated || r.truncated) {
        env.reset();
        ++episodes;
      }
      benchmark::DoNotOptimize(r.observation.data());
    }
    const double cycles = static_cast<double>(state.iterations());
    g_facts.control_period = period;
    g_facts.substeps_per_cycle = per_cycle;
    state.counters["cycles/s"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate);
    state.counters["steps/s"] = benchmark::Counter(cycles * per_cycle, benchmark::Counter::kIsRate);
    state.counters["RTF"] = benchmark::Counter(cycles * period, benchmark::Counter::kIsRate);
    state.counters["episodes"] = static_cast<double>(episodes);
    load.report(state);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

BENCHMARK(BM_RawMjStep)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_RawMjStepRolling)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SimTableSubstep)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_RodEnvStep)->Unit(benchmark::kMicrosecond)->UseRealTime();

// the console output as usual, and the wall time per iteration of each
// benchmark kept for the summary (the median when there are repetitions)
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  using ConsoleReporter::ConsoleReporter;

  void ReportRuns(const std::vector<Run>& reports) override {
    for (const Run& r : reports) {
      if (r.error_occurred || r.iterations <= 0) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (r.run_type == Run::RT_Aggregate && !median) continue;
      Result& out = results_[r.run_name.function_name];
      if (out.median && !median) continue;  // the median wins over single repetitions
      out.seconds = r.real_accumulated_time / static_cast<double>(r.iterations);
      out.median = median;
    }
    ConsoleReporter::ReportRuns(reports);
  }

  // wall seconds per iteration
  std::optional<double> seconds(const std::string& name) const {
    auto it = results_.find(name);
    if (it == results_.end()) return std::nullopt;
    return it->second.seconds;
  }

 private:
  struct Result {
    double seconds = 0;
    bool median = false;
  };
  std::map<std::string, Result> results_;
};

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void print_summary(const RecordingReporter& rep) {
  const std::optional<double> raw = rep.seconds("BM_RawMjStep");
  const std::optional<double> rolling = rep.seconds("BM_RawMjStepRolling");
  const std::optional<double> sub = rep.seconds("BM_SimTableSubstep");
  const std::optional<double> env = rep.seconds("BM_RodEnvStep");
  const std::string na = "n/a";
  auto rate = [&](std::optional<double> t) { return t ? fmt("%.0f", 1 / *t) : na; };
  auto rtf = [&](std::optional<double> t, double sim_seconds) {
    return t && sim_seconds > 0 ? fmt("%.1f", sim_seconds / *t) : na;
  };
  const double dt = g_facts.timestep;
  const double period = g_facts.control_period;
  const int n = g_facts.substeps_per_cycle;

  std::printf("\nSummary (wall time, this run; medians when repeated)\n");
  std::printf("  %-34s %14s %10s\n", "", "per second", "RTF");
  std::printf("  %-34s %14s %10s\n", "raw mj_step (steps/s)", rate(raw).c_str(), rtf(raw, dt).c_str());
  std::printf("  %-34s %14s %10s\n", "raw mj_step, ball rolling (steps/s)", rate(rolling).c_str(),
              rtf(rolling, dt).c_str());
  std::printf("  %-34s %14s %10s\n", "SimTable::substep (steps/s)", rate(sub).c_str(),
              rtf(sub, period > 0 && n > 0 ? period / n : dt).c_str());
  std::printf("  %-34s %14s %10s\n", "RodEnv::step (cycles/s)", rate(env).c_str(), rtf(env, period).c_str());
  if (raw && env && n > 0) {
    const double ratio = *env / (n * *raw);
    std::printf("  overhead = t(cycle) / (%d x t(mj_step)) = %.3f   target <= 1.15   %s\n", n, ratio,
                ratio <= 1.15 ? "met" : "NOT met");
    if (rolling)
      std::printf("  t(cycle) / (%d x t(mj_step, ball rolling)) = %.3f   (diagnostic)\n", n, *env / (n * *rolling));
    if (sub) {
      std::printf("  t(substep) / t(mj_step) = %.3f   (drive model, and the moving state's contacts)\n",
                  *sub / *raw);
      std::printf("  t(cycle) / (%d x t(substep)) = %.3f   (RodEnv's own cost above the substeps)\n", n,
                  *env / (n * *sub));
    }
  } else {
    std::printf("  overhead: n/a (needs BM_RawMjStep and BM_RodEnvStep in the same run)\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args{argv[0]};
  std::vector<std::string> defaults(std::begin(kDefaultFlags), std::end(kDefaultFlags));
  for (std::string& f : defaults) args.push_back(f.data());
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  argc = static_cast<int>(args.size()) - 1;
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RecordingReporter reporter(isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_Defaults
                                                    : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  print_summary(reporter);
  return 0;
}
