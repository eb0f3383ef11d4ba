#include "kicker/agents/training/small_game.h"

#include <stdexcept>
#include <tuple>

namespace kicker {

bool is_attacker_state(MdpState s) {
  const StateInfo& i = state_info(s);
  return i.team && *i.team == Team::Robot && i.rod && *i.rod == RodRole::Attacker;
}

bool small_game_keeps(const MdpModel& model, MdpState s, MdpAction a) {
  std::optional<Module> m = module_of(s);
  if (!m) return true;
  if (*m == Module::KickImmediately) return a == to_action(BasicAction::DoNothing);
  if (*m == Module::DribbleKick) return a == to_action(BasicAction::KickFastForward);
  if (*m == Module::Dribble) {
    const ActionInfo& info = model.action_info(a);
    return !(info.basic && (*info.basic == BasicAction::PassLongBackLeft || *info.basic == BasicAction::PassLongBackRight));
  }
  return true;
}

MdpEnvConfig small_game_env(MdpEnvConfig env, double episode_seconds) {
  env.serve.mode = ServeMode::PassFromDefender;
  env.serve.at_rod_fraction = 0.0;
  env.episode_seconds = episode_seconds;
  return env;
}

MdpEnvConfig small_game_at_rest_env(MdpEnvConfig env, double episode_seconds) {
  env.serve.at_rod_fraction = 1.0;
  env.episode_seconds = episode_seconds;
  return env;
}

const char* small_game_end_name(SmallGameEnd e) {
  switch (e) {
    case SmallGameEnd::None: return "not caught or time limit";
    case SmallGameEnd::KickImmediately: return "KickImmediately";
    case SmallGameEnd::Dribble: return "Dribble";
    case SmallGameEnd::DribbleKick: return "DribbleKick";
    case SmallGameEnd::Between: return "between modules";
  }
  return "?";
}

SmallGameEpisode play_small_game_episode(MdpEnv& env, AdpAgent& agent, std::uint64_t seed, bool until_attacker,
                                         const std::function<void(const Transition&)>& on_transition) {
  constexpr int kMaxServes = 200;  // at rest: a quarter of the serves land at the attacker
  auto [state, info] = env.reset(seed);
  for (int k = 1; until_attacker && !is_attacker_state(MdpState{state}) && k < kMaxServes; ++k)
    std::tie(state, info) = env.reset(derive_seed(seed, static_cast<std::uint64_t>(k), 7));
  SmallGameEpisode episode;
  episode.caught = is_attacker_state(MdpState{state});
  bool over = !episode.caught;
  while (!over) {
    MdpStepResult r = env.step(agent.choose(MdpState{state}, info.action_mask).id);
    for (const Transition& t : r.info.transitions) {
      agent.observe(t);
      if (on_transition) on_transition(t);
      if (over || t.credited) continue;
      if (t.next == kOpponentGoal) {
        episode.success = true;
        over = true;
      } else if (!is_attacker_state(t.next)) {
        over = true;  // lost: the small game's one opponent state ends it too
      }
      if (over) episode.end = t.module == Module::KickImmediately ? SmallGameEnd::KickImmediately
                              : t.module == Module::Dribble       ? SmallGameEnd::Dribble
                              : t.module == Module::DribbleKick   ? SmallGameEnd::DribbleKick
                                                                  : SmallGameEnd::Between;
    }
    // a goal no module's transition entered (the ball went in between
    // modules) counts if the ball was not lost before it
    if (!over && r.terminated && r.observation == kOpponentGoal.id) {
      episode.success = true;
      episode.end = SmallGameEnd::Between;
    }
    if (r.terminated || r.truncated) over = true;
    state = r.observation;
    info = std::move(r.info);
  }
  return episode;
}

std::vector<Transition> record_dribble_kicks(const MdpEnvConfig& env, const AdpConfig& config, const Rewards& rewards,
                                             int count, std::uint64_t seed, int* episodes) {
  const MdpModel model(env.dribble);
  AdpAgent agent(model, config, rewards, derive_seed(seed, 0, 9));
  agent.restrict_actions([&](MdpState s, MdpAction a) { return small_game_keeps(model, s, a); });
  MdpEnv e(env);
  std::vector<Transition> kicks;
  constexpr int kMaxEpisodes = 100000;
  int played = 0;
  for (; static_cast<int>(kicks.size()) < count; ++played) {
    if (played == kMaxEpisodes)
      throw std::runtime_error("record_dribble_kicks: " + std::to_string(kicks.size()) + " DribbleKick transitions in " +
                               std::to_string(played) + " episodes, not " + std::to_string(count));
    play_small_game_episode(e, agent, derive_seed(seed, 1, static_cast<std::uint64_t>(played)), true,
                            [&](const Transition& t) {
                              if (t.module == Module::DribbleKick && static_cast<int>(kicks.size()) < count)
                                kicks.push_back(t);
                            });
  }
  if (episodes) *episodes = played;
  return kicks;
}

Fig78Run run_fig78(const MdpEnvConfig& env, AdpAgent& agent, const Fig78Options& o) {
  if (o.episodes < 0 || o.every < 1 || o.passes < 1)
    throw std::invalid_argument("run_fig78: episodes >= 0, every >= 1 and passes >= 1");
  Fig78Run run;
  MdpEnv learning(env), evaluation(env);
  auto evaluate = [&](int stage) {
    AdpAgent frozen(agent);
    frozen.set_learning(false);
    int goals = 0, caught = 0;
    for (int i = 0; i < o.passes; ++i) {
      SmallGameEpisode ep = play_small_game_episode(evaluation, frozen, derive_seed(o.seed, 2, static_cast<std::uint64_t>(i)), false);
      goals += ep.success;
      caught += ep.caught;
      ++run.ends[static_cast<std::size_t>(ep.end)];
      run.end_goals[static_cast<std::size_t>(ep.end)] += ep.success;
    }
    run.stages.push_back(stage);
    run.goals.push_back(goals);
    run.caught.push_back(caught);
  };
  evaluate(0);
  for (int e = 0; e < o.episodes; ++e) {
    SmallGameEpisode ep = play_small_game_episode(learning, agent, derive_seed(o.seed, 1, static_cast<std::uint64_t>(e)), false,
                                                  [&](const Transition& t) { run.dribbles += t.module == Module::Dribble; });
    run.learning_goals += ep.success;
    if ((e + 1) % o.every == 0) evaluate(e + 1);
  }
  return run;
}

}  // namespace kicker
