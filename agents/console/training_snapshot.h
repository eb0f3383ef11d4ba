// TrainingSnapshot: training progress for the console's chart (kicker train,
// kicker play): transitions, simulated time, goals, rate, and the
// well-learned fraction per module. Fixed size: published without allocating.
#pragma once

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_module.h"

namespace kicker {

struct TrainingSnapshot {
  bool active = false;           // a command that trains or plays publishes it
  char phase[24] = {};           // "sweep", "games", "play", "done"
  std::int64_t transitions = 0;
  double sim_seconds = 0;        // simulated time played
  double target_seconds = 0;     // simulated time asked for (0: not known)
  std::int64_t target_transitions = 0;  // or transitions asked for (0: not known)
  double wall_seconds = 0;       // since the start
  std::int64_t goals_for = 0, goals_against = 0;
  std::int64_t games = 0;
  std::array<float, kNumModules> well_learned{};  // fraction of each module's pairs
};

nlohmann::json to_json(const TrainingSnapshot& t);

}  // namespace kicker
