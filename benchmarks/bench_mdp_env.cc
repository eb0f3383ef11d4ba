// bench_mdp_env: how fast MdpEnv plays the MDP — decisions per second and
// simulated seconds per wall second (real-time factor) — with one env on
// one thread and with a vector env on every core, against a scripted
// opponent (default Blocked). Random legal actions, fixed seeds.
//
//   build/benchmarks/bench_mdp_env [--opponent NAME] [--seconds S] [--envs N] [--threads K]
//                                  [--model A.xml --model B.xml ...] [--rounds R] [--stages 1]
//                                  [--digest N] [--mj-step 1] [--overlay F ...]
//
// --model compares table models (MJCF files; default: the one sim.json
// names) in the same run: R rounds, each measuring every model in turn for
// S seconds per row, so that a change of the machine's load hits all models
// alike; rows are the sums over the rounds, ratios are against the first
// model. The rates depend on the machine's load (2 cores shared here);
// "sim s/CPU s" divides by the CPU time the process got instead of the wall
// time, which other jobs on the machine disturb much less.
// --stages 1 instead times MuJoCo's stages (mjData.timer, one env on one
// thread for S seconds per model): where a physics step's time goes.
// --digest N plays N decisions with one env (seed 1) and prints a hash of
// the MuJoCo state after every cycle: a speed-up must leave it unchanged.
// --mj-step 1 measures every model twice, the second time with SimTable
// stepping by MuJoCo's own mj_step (SimTable::use_mj_step, the reference
// its shortened position stage is held to).
// --overlay F applies a config overlay (repeatable), as every kicker command
// does: configs/overlays/fast.json measures the fastest table.
//
// Target (issue: MdpEnv): ≥ 500× real time in aggregate, so that the
// thesis's 40 hours of play replay in ≤ 5 minutes.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <mujoco/mujoco.h>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"

using namespace kicker;

namespace {

struct Rate {
  double decisions = 0, sim_seconds = 0, wall = 0;
  double cpu = 0;  // the process's CPU seconds over the row (every thread)
};

// the benchmark's env: the given opponent and, unless empty, table model
MdpEnvConfig make_config(const std::string& opponent, const std::string& model) {
  MdpEnvConfig c = MdpEnvConfig::load(data_path("configs/mdp_env.json"));
  c.opponent = opponent;
  if (!model.empty()) c.sim.model_file = model;
  return c;
}

Rate& operator+=(Rate& a, const Rate& b) {
  a.decisions += b.decisions, a.sim_seconds += b.sim_seconds, a.wall += b.wall, a.cpu += b.cpu;
  return a;
}

// what a row measures: a table model, stepped by SimTable or by mj_step
struct Variant {
  std::string name;
  MdpEnvConfig config;
  bool mj_step = false;
};

std::unique_ptr<MdpEnv> make_env(const Variant& v) {
  auto env = std::make_unique<MdpEnv>(v.config);
  env->sim().use_mj_step(v.mj_step);
  return env;
}

// one env playing random legal actions (selector seed 1) from reset(1):
// decide() plays the next decision, next() continues from its result (an
// ended episode is reset with the next seed)
class RandomPlay {
 public:
  explicit RandomPlay(MdpEnv& env) : env_(env) { std::tie(state_, info_) = env_.reset(1); }
  MdpStepResult decide() { return env_.step(sel_.choose(MdpState{state_}, info_.action_mask).id); }
  void next(MdpStepResult&& s) {
    if (s.terminated || s.truncated) {
      std::tie(state_, info_) = env_.reset(++episode_);
    } else {
      state_ = s.observation;
      info_ = std::move(s.info);
    }
  }
  const MdpInfo& info() const { return info_; }  // at the current decision

 private:
  MdpEnv& env_;
  RandomSelector sel_{1};
  int state_ = 0;
  MdpInfo info_;
  std::uint64_t episode_ = 1;
};

// one env, one thread, for `wall_budget` seconds of wall time
Rate single(const Variant& v, double wall_budget) {
  std::unique_ptr<MdpEnv> e = make_env(v);
  MdpEnv& env = *e;
  Rate r;
  const std::clock_t c0 = std::clock();
  auto t0 = std::chrono::steady_clock::now();
  RandomPlay play(env);
  double sim_before = 0;
  for (;;) {
    MdpStepResult s = play.decide();
    ++r.decisions;
    const bool ended = s.terminated || s.truncated;
    if (ended) r.sim_seconds += s.info.sim_seconds - sim_before;
    play.next(std::move(s));
    if (ended) sim_before = play.info().sim_seconds;
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.wall > wall_budget) {
      r.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      r.sim_seconds += ended ? 0 : play.info().sim_seconds - sim_before;
      return r;
    }
  }
}

// a vector env of n envs on k threads
Rate vector(const Variant& v, double wall_budget, int n, int k) {
  MdpVectorEnv venv(n, k, [&](int) { return make_env(v); });
  std::vector<RandomSelector> sel;
  for (int i = 0; i < n; ++i) sel.emplace_back(derive_seed(7, static_cast<std::uint64_t>(i)));
  std::vector<int> states(static_cast<std::size_t>(n));
  std::vector<MdpInfo> infos(static_cast<std::size_t>(n));
  std::vector<double> sim(static_cast<std::size_t>(n), 0.0), base(static_cast<std::size_t>(n), 0.0);
  Rate r;
  const std::clock_t c0 = std::clock();
  auto t0 = std::chrono::steady_clock::now();
  auto start = venv.reset(7);
  for (int i = 0; i < n; ++i) {
    states[static_cast<std::size_t>(i)] = start[static_cast<std::size_t>(i)].first;
    infos[static_cast<std::size_t>(i)] = start[static_cast<std::size_t>(i)].second;
  }
  std::vector<int> actions(static_cast<std::size_t>(n));
  for (;;) {
    for (int i = 0; i < n; ++i) {
      const auto e = static_cast<std::size_t>(i);
      actions[e] = infos[e].action_mask.any() ? sel[e].choose(MdpState{states[e]}, infos[e].action_mask).id : 0;
    }
    const auto& results = venv.step(actions);
    for (int i = 0; i < n; ++i) {
      const auto e = static_cast<std::size_t>(i);
      const auto& s = results[e];
      if (s.autoreset) {
        base[e] = s.result.info.sim_seconds;
      } else {
        ++r.decisions;
        sim[e] += s.result.info.sim_seconds - base[e];
        base[e] = s.result.info.sim_seconds;
      }
      states[e] = s.result.observation;
      infos[e] = s.result.info;
      if (!s.autoreset && (s.result.terminated || s.result.truncated)) infos[e].action_mask = ActionMask{};
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.wall > wall_budget) break;
  }
  r.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  for (double s : sim) r.sim_seconds += s;
  return r;
}

// FNV-1a over the state MuJoCo integrates (time, qpos, qvel, act, warm start)
struct Digest {
  std::uint64_t h = 1469598103934665603ULL;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
};

void digest(const Variant& v, long decisions) {
  std::unique_ptr<MdpEnv> e = make_env(v);
  MdpEnv& env = *e;
  Digest dg;
  long cycles = 0;
  env.set_cycle_observer([&](const SimTable& sim) {
    const mjModel* m = sim.model();
    SimTable& s = const_cast<SimTable&>(sim);
    const mjData* d = s.data();
    dg.add(&d->time, sizeof d->time);
    dg.add(d->qpos, sizeof(mjtNum) * static_cast<std::size_t>(m->nq));
    dg.add(d->qvel, sizeof(mjtNum) * static_cast<std::size_t>(m->nv));
    dg.add(d->qacc_warmstart, sizeof(mjtNum) * static_cast<std::size_t>(m->nv));
    ++cycles;
  });
  RandomPlay play(env);
  for (long k = 0; k < decisions; ++k) {
    MdpStepResult s = play.decide();
    dg.add(&s.info.sim_seconds, sizeof s.info.sim_seconds);
    play.next(std::move(s));
  }
  const SimTable::StepCounts& n = env.sim().step_counts();
  std::printf("digest after %ld decisions (%ld cycles, %ld mj_steps, %ld free of which %ld at rest, %ld partial): %016llx\n",
              decisions, cycles, static_cast<long>(n.steps), static_cast<long>(n.free_steps),
              static_cast<long>(n.rest_steps), static_cast<long>(n.partial_steps), static_cast<unsigned long long>(dg.h));
}

// MuJoCo's clock for mjData.timer, in microseconds
mjtNum microseconds() {
  using namespace std::chrono;
  return duration<double, std::micro>(steady_clock::now().time_since_epoch()).count();
}

// what the previous step's solver had to do (summed by the control
// callback, which every mj_step calls before its solver runs)
struct SolverLoad {
  double steps = 0, contacts = 0, rows = 0, iterations = 0, solved = 0;
  // timers of the episodes before the last reset (mj_resetData clears them)
  mjTimerStat before[mjNTIMER] = {}, last[mjNTIMER] = {};
} solver_load;
void track_timers(const mjData* d) {
  SolverLoad& l = solver_load;
  if (d->timer[mjTIMER_FORWARD].number < l.last[mjTIMER_FORWARD].number)
    for (int i = 0; i < mjNTIMER; ++i) {
      l.before[i].duration += l.last[i].duration;
      l.before[i].number += l.last[i].number;
    }
  std::copy_n(d->timer, mjNTIMER, l.last);
}
const mjData* tracked = nullptr;  // the table's data (free steps step a ball world's too)
void count_solver(const mjModel*, mjData* d) {
  if (d != tracked) return;
  SolverLoad& l = solver_load;
  track_timers(d);
  l.steps += 1;
  l.contacts += d->ncon;
  l.rows += d->nefc;
  l.iterations += d->solver_iter;
  l.solved += d->nefc > 0;
}

// one env for `wall_budget` seconds with MuJoCo's stage timers on: each
// stage's share of mj_step and its microseconds per step
void stages(const Variant& v, double wall_budget) {
  mjcb_time = microseconds;
  mjcb_control = count_solver;
  solver_load = SolverLoad{};
  std::unique_ptr<MdpEnv> e = make_env(v);
  MdpEnv& env = *e;
  tracked = env.sim().data();
  auto t0 = std::chrono::steady_clock::now();
  RandomPlay play(env);
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < wall_budget) play.next(play.decide());
  const double wall = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  mjcb_time = nullptr;
  mjcb_control = nullptr;
  const mjData* d = env.sim().data();
  track_timers(d);
  mjTimerStat t[mjNTIMER];
  for (int i = 0; i < mjNTIMER; ++i)
    t[i] = {solver_load.before[i].duration + d->timer[i].duration, solver_load.before[i].number + d->timer[i].number};
  const double steps = std::max(1, t[mjTIMER_STEP].number);
  const double step = t[mjTIMER_STEP].duration;
  std::printf("  %d mj_steps (%.2f per slot), %.2f us each, %.0f %% of the wall time\n", t[mjTIMER_STEP].number,
              static_cast<double>(env.sim().step_counts().steps) / static_cast<double>(std::max<std::int64_t>(1, env.sim().step_counts().slots)),
              step / steps, 100 * step / wall);
  const SimTable::StepCounts& n = env.sim().step_counts();
  std::printf("  free steps (ball and rods apart, not in the timers above): %.1f %% of %lld steps\n",
              100.0 * static_cast<double>(n.free_steps) / static_cast<double>(std::max<std::int64_t>(1, n.steps)),
              static_cast<long long>(n.steps));
  std::printf("  partial steps (the ball with some rods, not in the timers above): %.1f %%\n",
              100.0 * static_cast<double>(n.partial_steps) / static_cast<double>(std::max<std::int64_t>(1, n.steps)));
  const SolverLoad& l = solver_load;
  std::printf("  per step: %.2f contacts, %.2f constraint rows, %.2f solver iterations; %.0f %% of steps solve\n",
              l.contacts / l.steps, l.rows / l.steps, l.iterations / l.steps, 100 * l.solved / l.steps);
  const struct {
    const char* name;
    int id;
  } rows[] = {{"position (fwdPosition)", mjTIMER_POSITION},       {"  kinematics, com, tendon", mjTIMER_POS_KINEMATICS},
              {"  inertia (crb, factorM)", mjTIMER_POS_INERTIA}, {"  collision", mjTIMER_POS_COLLISION},
              {"  make constraints", mjTIMER_POS_MAKE},         {"  project constraints", mjTIMER_POS_PROJECT},
              {"velocity", mjTIMER_VELOCITY},                    {"actuation", mjTIMER_ACTUATION},
              {"acceleration", mjTIMER_ACCELERATION},            {"constraint solver", mjTIMER_CONSTRAINT}};
  double listed = 0;
  for (const auto& r : rows) {
    const double us = t[r.id].duration;
    if (r.name[0] != ' ') listed += us;
    std::printf("  %-28s %7.2f us/step %5.1f %%\n", r.name, us / steps, 100 * us / step);
  }
  std::printf("  %-28s %7.2f us/step %5.1f %%\n", "rest (checks, integrator)", (step - listed) / steps,
              100 * (step - listed) / step);
}

}  // namespace

int main(int argc, char** argv) {
  std::string opponent = "blocked";
  double seconds = 10;
  int envs = 8, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), rounds = 1;
  std::vector<std::string> models;
  bool profile = false;
  long digest_decisions = 0;
  bool with_mj_step = false;
  std::vector<ConfigOverlay> overlays;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--opponent")) opponent = argv[i + 1];
    else if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--envs")) envs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--model")) models.emplace_back(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rounds")) rounds = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--stages")) profile = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--digest")) digest_decisions = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--mj-step")) with_mj_step = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--overlay")) {
      try {
        overlays.push_back(ConfigOverlay::load(argv[i + 1]));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_mdp_env: %s\n", e.what());
        return 2;
      }
    }
    else {
      std::fprintf(stderr, "bench_mdp_env: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  set_active_overlays(std::move(overlays));
  if (models.empty()) models.emplace_back();  // the model sim.json names
  std::vector<Variant> variants;
  for (const std::string& m : models) {
    Variant v{m, make_config(opponent, m)};
    if (m.empty()) v.name = v.config.sim.model_file.string();
    variants.push_back(v);
    if (with_mj_step) {
      v.name += " (mj_step)";
      v.mj_step = true;
      variants.push_back(v);
    }
  }
  if (digest_decisions > 0) {
    for (const Variant& v : variants) {
      std::printf("%s: ", v.name.c_str());
      digest(v, digest_decisions);
    }
    return 0;
  }
  if (profile) {
    for (const Variant& v : variants) {
      std::printf("model %s: MuJoCo's stages, 1 env, %.0f s\n", v.name.c_str(), seconds);
      stages(v, seconds);
    }
    return 0;
  }
  const std::size_t n = variants.size();
  std::vector<Rate> one(n), many(n);
  for (int r = 0; r < rounds; ++r)
    for (std::size_t m = 0; m < n; ++m) {
      one[m] += single(variants[m], seconds);
      many[m] += vector(variants[m], seconds, envs, threads);
    }
  std::printf("MdpEnv vs %s, random legal actions, %d x %.0f s of wall time per row\n", opponent.c_str(), rounds,
              seconds);
  std::printf("  %-28s %10s %12s %10s %11s\n", "", "decisions/s", "sim s/wall s", "40 h in", "sim s/CPU s");
  auto rtf = [](const Rate& r) { return r.sim_seconds / r.wall; };
  auto cpu_rate = [](const Rate& r) { return r.sim_seconds / r.cpu; };
  auto row = [&](const char* name, const Rate& r) {
    std::printf("  %-28s %10.1f %12.1f %8.1f min %11.1f\n", name, r.decisions / r.wall, rtf(r),
                40.0 * 3600.0 / rtf(r) / 60.0, cpu_rate(r));
  };
  char name[64];
  std::snprintf(name, sizeof name, "%d envs, %d threads", envs, threads);
  for (std::size_t m = 0; m < n; ++m) {
    std::printf("model %s\n", variants[m].name.c_str());
    row("1 env, 1 thread", one[m]);
    row(name, many[m]);
    std::printf("  vector / single real-time factor: %.2f (target: aggregate >= 500x)\n", rtf(many[m]) / rtf(one[m]));
    if (m > 0)
      std::printf("  against the first row: single %.2fx, vector %.2fx (per CPU second: %.2fx, %.2fx)\n",
                  rtf(one[m]) / rtf(one[0]), rtf(many[m]) / rtf(many[0]), cpu_rate(one[m]) / cpu_rate(one[0]),
                  cpu_rate(many[m]) / cpu_rate(many[0]));
  }
  return 0;
}
