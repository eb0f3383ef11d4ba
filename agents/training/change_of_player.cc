#include "kicker/agents/training/change_of_player.h"

#include <stdexcept>

#include "kicker/agents/training/evaluator.h"
#include "kicker/env/opponents/scripted_opponent.h"

namespace kicker {

ChainGames play_player_chain(const MdpEnvConfig& env, const AdpAgent& start, const PlayerChangeOptions& o, int chain,
                             const std::function<void()>& on_game) {
  if (o.games_per_player < 1 || o.changes < 1 || chain < 0)
    throw std::invalid_argument("play_player_chain: at least one game per player and one change");
  MdpEnv e(env);
  auto* scripted = dynamic_cast<ScriptedOpponent*>(&e.opponent());
  if (!scripted)
    throw std::invalid_argument("play_player_chain: the opponent '" + env.opponent + "' is not a scripted one: it has no players");
  AdpAgent agent(start);
  agent.set_learning(true);
  agent.set_plan_before_choose(true);
  agent.reseed(derive_seed(o.seed, static_cast<std::uint64_t>(chain), 1u << 20));
  ChainGames games;
  for (int p = 0; p <= o.changes; ++p) {
    scripted->set_player(chain * (o.changes + 1) + p);
    agent.new_player();
    for (int g = 0; g < o.games_per_player; ++g) {
      const int index = p * o.games_per_player + g;
      PlayStats stats;
      play_game(e, agent, derive_seed(o.seed, static_cast<std::uint64_t>(chain), static_cast<std::uint64_t>(index)), -1, stats);
      games.push_back(stats.goals_for > 0 ? 1 : stats.goals_against > 0 ? -1 : 0);
      if (on_game) on_game();
    }
  }
  return games;
}

PlayerChangeSummary summarize_player_changes(const std::vector<ChainGames>& chains, const PlayerChangeOptions& o) {
  const int k = o.games_per_player;
  const int half = (k + 1) / 2;
  PlayerChangeSummary s;
  s.after.resize(static_cast<std::size_t>(k));
  for (const ChainGames& games : chains) {
    if (games.size() != static_cast<std::size_t>((o.changes + 1) * k))
      throw std::invalid_argument("summarize_player_changes: a chain of " + std::to_string(games.size()) + " games, not " +
                                  std::to_string((o.changes + 1) * k));
    for (int c = 1; c <= o.changes; ++c) {
      for (int j = k - half; j < k; ++j) s.pre.add(games[static_cast<std::size_t>((c - 1) * k + j)]);
      for (int j = 0; j < k; ++j) {
        const int outcome = games[static_cast<std::size_t>(c * k + j)];
        s.after[static_cast<std::size_t>(j)].add(outcome);
        s.all_after.add(outcome);
      }
    }
  }
  // one past the last game whose interval lies wholly below the pre-change share's
  s.recovery_games = 0;
  for (int j = 0; j < k; ++j) {
    const Share& a = s.after[static_cast<std::size_t>(j)];
    if (a.decided > 0 && s.pre.decided > 0 && a.interval().hi < s.pre.interval().lo) s.recovery_games = j + 1;
  }
  return s;
}

}  // namespace kicker
