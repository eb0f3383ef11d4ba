#include "kicker/agents/training/score_ten.h"

#include "kicker/agents/training/evaluator.h"

namespace kicker {

PlayStats play_until_goals(MdpEnv& env, Selector& selector, const ScoreOptions& o,
                           const std::function<void(const PlayStats&)>& after_game) {
  PlayStats stats;
  for (std::uint64_t g = 0; stats.goals_for < o.goals && stats.sim_seconds < o.max_sim_seconds; ++g) {
    play_game(env, selector, derive_seed(o.seed, g), -1, stats);
    if (after_game) after_game(stats);
  }
  return stats;
}

}  // namespace kicker
