// The options the benchmarks of kicker train's rounds share (bench_scaling,
// bench_round_schedule): the Trainer's envs, rounds, opponent, dribble form,
// seed and config overlays, and the env and agent configs they give.
#pragma once

#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "kicker/agents/training/trainer.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"

namespace kicker::bench {

struct TrainBenchArgs {
  TrainOptions options;  // envs, threads, round_seconds, seed
  int rounds = 1;
  std::vector<int> ranks;
  std::string opponent = "blocked", dribble = "combined";
  std::vector<ConfigOverlay> overlays;
};

// "1,2,4"
inline std::vector<int> parse_list(const char* s) {
  std::vector<int> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::atoi(item.c_str()));
  return out;
}

// takes `name value` if it is one of the shared options: --envs --threads
// --round-seconds --rounds --ranks --opponent --dribble --seed --overlay F
// (repeatable; ConfigError for a bad file); false for any other name
inline bool take_train_option(const char* name, const char* value, TrainBenchArgs& a) {
  if (!std::strcmp(name, "--envs")) a.options.envs = std::atoi(value);
  else if (!std::strcmp(name, "--threads")) a.options.threads = std::atoi(value);
  else if (!std::strcmp(name, "--round-seconds")) a.options.round_seconds = std::atof(value);
  else if (!std::strcmp(name, "--rounds")) a.rounds = std::atoi(value);
  else if (!std::strcmp(name, "--ranks")) a.ranks = parse_list(value);
  else if (!std::strcmp(name, "--opponent")) a.opponent = value;
  else if (!std::strcmp(name, "--dribble")) a.dribble = value;
  else if (!std::strcmp(name, "--seed")) a.options.seed = std::strtoull(value, nullptr, 10);
  else if (!std::strcmp(name, "--overlay")) a.overlays.push_back(ConfigOverlay::load(value));
  else return false;
  return true;
}

// the overlays made active, then the env of the options and the agent's config
inline MdpEnvConfig train_bench_env(TrainBenchArgs& a) {
  set_active_overlays(std::move(a.overlays));
  MdpEnvConfig env = MdpEnvConfig::load(data_path("configs/mdp_env.json"));
  env.opponent = a.opponent;
  if (std::optional<DribbleForm> f = dribble_form_from_name(a.dribble)) env.dribble = *f;
  return env;
}

}  // namespace kicker::bench
