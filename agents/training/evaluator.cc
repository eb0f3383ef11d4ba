#include "kicker/agents/training/evaluator.h"

#include <mutex>
#include <vector>

#include "kicker/env/opponents/scripted_opponent.h"

namespace kicker {

void play_game(MdpEnv& env, Selector& selector, std::uint64_t seed, int player, PlayStats& stats) {
  if (player >= 0)
    if (auto* scripted = dynamic_cast<ScriptedOpponent*>(&env.opponent())) scripted->set_player(player);
  auto [state, info] = env.reset(seed);
  ++stats.visits[static_cast<std::size_t>(state)];
  for (;;) {
    selector.perceive(decision_context(env.player().world()));
    MdpAction a = selector.choose(MdpState{state}, info.action_mask);
    MdpStepResult r = env.step(a.id);
    for (const Transition& t : r.info.transitions) selector.observe(t);
    stats.add_step(r);
    state = r.observation;
    info = std::move(r.info);
    if (r.terminated || r.truncated) {
      stats.add_episode(info, r.truncated);
      return;
    }
  }
}

PlayStats evaluate(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& o,
                   const std::function<void(int)>& on_game) {
  auto player = [&](int g) { return o.players > 0 ? g % o.players : -1; };
  auto game_seed = [&](int g) { return derive_seed(o.seed, static_cast<std::uint64_t>(g)); };
  PlayStats total;
  if (o.shared) {
    // one selector and one env for all games, in order: the selector learns
    // and a scripted opponent remembers from game to game (fresh_envs: the
    // selector alone)
    std::unique_ptr<MdpEnv> e = std::make_unique<MdpEnv>(env);
    std::unique_ptr<Selector> shared = make(0, derive_seed(o.seed, 0, 1));
    for (int g = 0; g < o.games; ++g) {
      if (o.fresh_envs && g > 0) e = std::make_unique<MdpEnv>(env);
      if (o.before_game) o.before_game(*shared, g);
      play_game(*e, *shared, game_seed(g), player(g), total);
      if (on_game) on_game(g + 1);
    }
    return total;
  }
  // independent games over threads, merged in game order
  std::vector<int> games(static_cast<std::size_t>(o.games));
  for (int g = 0; g < o.games; ++g) games[static_cast<std::size_t>(g)] = g;
  for (const PlayStats& s : play_games(env, make, o, games, on_game)) total.merge(s);
  return total;
}

std::vector<PlayStats> play_games(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& o,
                                  const std::vector<int>& games, const std::function<void(int)>& on_game) {
  auto player = [&](int g) { return o.players > 0 ? g % o.players : -1; };
  std::vector<PlayStats> per_game(games.size());
  std::mutex mutex;
  int finished = 0;
  ThreadPool pool(o.threads);
  pool.run(static_cast<int>(games.size()), [&](int j) {
    const int g = games[static_cast<std::size_t>(j)];
    // a fresh env per game: an opponent's memory (Dynamic) must not
    // depend on which games a thread played before
    MdpEnv e(env);
    std::unique_ptr<Selector> s = make(g, derive_seed(o.seed, static_cast<std::uint64_t>(g), 1));
    if (o.before_game) o.before_game(*s, g);
    play_game(e, *s, derive_seed(o.seed, static_cast<std::uint64_t>(g)), player(g), per_game[static_cast<std::size_t>(j)]);
    std::lock_guard<std::mutex> lock(mutex);
    ++finished;
    if (on_game) on_game(finished);
  });
  return per_game;
}

}  // namespace kicker
