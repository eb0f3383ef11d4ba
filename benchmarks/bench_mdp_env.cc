// bench_mdp_env: how fast MdpEnv plays the MDP — decisions per second and
// simulated seconds per wall second (real-time factor) — with one env on
// one thread and with a vector env on every core, against a scripted
// opponent (default Blocked). Random legal actions, fixed seeds.
//
//   build/benchmarks/bench_mdp_env [--opponent NAME] [--seconds S] [--envs N] [--threads K]
//                                  [--model A.xml --model B.xml ...] [--rounds R]
//
// --model compares table models (MJCF files; default: the one sim.json
// names) in the same run: R rounds, each measuring every model in turn for
// S seconds per row, so that a change of the machine's load hits all models
// alike; rows are the sums over the rounds, ratios are against the first
// model. The rates depend on the machine's load (2 cores shared here).
//
// Target (issue: MdpEnv): ≥ 500× real time in aggregate, so that the
// thesis's 40 hours of play replay in ≤ 5 minutes.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/env/world/paths.h"

using namespace kicker;

namespace {

struct Rate {
  double decisions = 0, sim_seconds = 0, wall = 0;
};

// the benchmark's env: the given opponent and, unless empty, table model
MdpEnvConfig make_config(const std::string& opponent, const std::string& model) {
  MdpEnvConfig c = MdpEnvConfig::load(data_path("configs/mdp_env.json"));
  c.opponent = opponent;
  if (!model.empty()) c.sim.model_file = model;
  return c;
}

Rate& operator+=(Rate& a, const Rate& b) {
  a.decisions += b.decisions, a.sim_seconds += b.sim_seconds, a.wall += b.wall;
  return a;
}

// one env, one thread, for `wall_budget` seconds of wall time
Rate single(const MdpEnvConfig& config, double wall_budget) {
  MdpEnv env(config);
  RandomSelector sel(1);
  Rate r;
  auto t0 = std::chrono::steady_clock::now();
  auto [state, info] = env.reset(1);
  double sim_before = 0;
  std::uint64_t episode = 1;
  for (;;) {
    MdpStepResult s = env.step(sel.choose(MdpState{state}, info.action_mask).id);
    ++r.decisions;
    if (s.terminated || s.truncated) {
      r.sim_seconds += s.info.sim_seconds - sim_before;
      std::tie(state, info) = env.reset(++episode);
      sim_before = info.sim_seconds;
    } else {
      state = s.observation;
      info = std::move(s.info);
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.wall > wall_budget) {
      r.sim_seconds += (s.terminated || s.truncated) ? 0 : info.sim_seconds - sim_before;
      return r;
    }
  }
}

// a vector env of n envs on k threads
Rate vector(const MdpEnvConfig& config, double wall_budget, int n, int k) {
  MdpVectorEnv venv(n, k, [&](int) { return std::make_unique<MdpEnv>(config); });
  std::vector<RandomSelector> sel;
  for (int i = 0; i < n; ++i) sel.emplace_back(derive_seed(7, static_cast<std::uint64_t>(i)));
  std::vector<int> states(static_cast<std::size_t>(n));
  std::vector<MdpInfo> infos(static_cast<std::size_t>(n));
  std::vector<double> sim(static_cast<std::size_t>(n), 0.0), base(static_cast<std::size_t>(n), 0.0);
  Rate r;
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
  for (double s : sim) r.sim_seconds += s;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string opponent = "blocked";
  double seconds = 10;
  int envs = 8, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), rounds = 1;
  std::vector<std::string> models;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--opponent")) opponent = argv[i + 1];
    else if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--envs")) envs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--model")) models.emplace_back(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--rounds")) rounds = std::max(1, std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "bench_mdp_env: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (models.empty()) models.emplace_back();  // the model sim.json names
  std::vector<MdpEnvConfig> configs;
  for (const std::string& m : models) configs.push_back(make_config(opponent, m));
  std::vector<Rate> one(models.size()), many(models.size());
  for (int r = 0; r < rounds; ++r)
    for (std::size_t m = 0; m < models.size(); ++m) {
      one[m] += single(configs[m], seconds);
      many[m] += vector(configs[m], seconds, envs, threads);
    }
  std::printf("MdpEnv vs %s, random legal actions, %d x %.0f s of wall time per row\n", opponent.c_str(), rounds,
              seconds);
  std::printf("  %-28s %10s %12s %10s\n", "", "decisions/s", "sim s/wall s", "40 h in");
  auto rtf = [](const Rate& r) { return r.sim_seconds / r.wall; };
  auto row = [&](const char* name, const Rate& r) {
    std::printf("  %-28s %10.1f %12.1f %8.1f min\n", name, r.decisions / r.wall, rtf(r), 40.0 * 3600.0 / rtf(r) / 60.0);
  };
  char name[64];
  std::snprintf(name, sizeof name, "%d envs, %d threads", envs, threads);
  for (std::size_t m = 0; m < models.size(); ++m) {
    std::printf("model %s\n", models[m].empty() ? configs[m].sim.model_file.string().c_str() : models[m].c_str());
    row("1 env, 1 thread", one[m]);
    row(name, many[m]);
    std::printf("  vector / single real-time factor: %.2f (target: aggregate >= 500x)\n", rtf(many[m]) / rtf(one[m]));
    if (m > 0)
      std::printf("  against the first model: single %.2fx, vector %.2fx\n", rtf(one[m]) / rtf(one[0]),
                  rtf(many[m]) / rtf(many[0]));
  }
  return 0;
}
