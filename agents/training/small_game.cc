#include "kicker/agents/training/small_game.h"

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
  env.serve.at_rod_fraction = 1.0;
  env.episode_seconds = episode_seconds;
  return env;
}

SmallGameRun play_small_game(MdpEnv& env, AdpAgent& agent, int episodes, std::uint64_t seed) {
  SmallGameRun run;
  constexpr int kMaxServes = 200;  // a quarter of the serves land at the attacker
  for (int e = 0; e < episodes; ++e) {
    auto [state, info] = env.reset(derive_seed(seed, static_cast<std::uint64_t>(e), 0));
    for (int k = 1; !is_attacker_state(MdpState{state}) && k < kMaxServes; ++k)
      std::tie(state, info) = env.reset(derive_seed(seed, static_cast<std::uint64_t>(e), static_cast<std::uint64_t>(k)));
    int outcome = 0;
    bool over = !is_attacker_state(MdpState{state});
    while (!over) {
      MdpStepResult r = env.step(agent.choose(MdpState{state}, info.action_mask).id);
      for (const Transition& t : r.info.transitions) {
        agent.observe(t);
        if (t.module == Module::Dribble) ++run.dribbles;
        if (over || t.credited) continue;
        if (t.next == kOpponentGoal) {
          outcome = 1;
          over = true;
        } else if (!is_attacker_state(t.next)) {
          over = true;
        }
      }
      if (r.terminated || r.truncated) over = true;
      if (r.terminated && r.observation == kOpponentGoal.id) outcome = 1;
      state = r.observation;
      info = std::move(r.info);
    }
    run.success.push_back(outcome);
  }
  return run;
}

}  // namespace kicker
