// The thesis's small game (§7.2, Figs. 7.7 and 7.8): the same MDP and
// learning, reduced to StarKick's attacker. KickImmediately is fixed to
// DoNothing, the DribbleKick module has only KickFastForward, and the
// Dribble module has no PassLongBack (Single and TargetList forms; the
// Combined form's dribbles name no pass). The opponent's states are
// reduced to one: an episode ends there.
//
// Fig. 7.8's experiment (run_fig78): every episode the opponent's defender
// passes the ball to the robot's attacker (serve mode pass_from_defender).
// An episode is a success when the robot scores, and a failure when the
// ball reaches any state that is not the attacker's (the pass was not
// caught, or the ball was lost: an opponent rod, another robot rod, the
// own goal) or the time limit. The learner starts with "the 139
// DribbleKick transitions learned before" (record_dribble_kicks: an
// earlier session of the small game, the ball laid at rest at the
// attacker, kept only its DribbleKick transitions) and learns the Single
// Dribble module from zero episodes, or after pretraining from a table of
// the full game; at stages of learning it plays evaluations of ten passes
// with learning off.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

// the small game's action rule (for AdpAgent::restrict_actions)
bool small_game_keeps(const MdpModel& model, MdpState s, MdpAction a);
// an attacker state: the robot's attacker controls the ball
bool is_attacker_state(MdpState s);
// the env config of Fig. 7.8's small game: every serve a pass from the
// opponent defender to the robot's attacker
MdpEnvConfig small_game_env(MdpEnvConfig env, double episode_seconds);
// the env config of the session before it: every serve at rest in a robot
// rod's control range (episodes start once one lies at the attacker)
MdpEnvConfig small_game_at_rest_env(MdpEnvConfig env, double episode_seconds);

// how an episode ended: in which module the ball left the attacker (or
// was scored); None: the pass never reached an attacker decision, or the
// time limit
enum class SmallGameEnd { None, KickImmediately, Dribble, DribbleKick, Between };
inline constexpr int kNumSmallGameEnds = 5;
const char* small_game_end_name(SmallGameEnd e);  // "not caught or time limit", "KickImmediately", ...

struct SmallGameEpisode {
  bool success = false;  // scored
  bool caught = false;   // the first decision was the attacker's (the pass reached it)
  SmallGameEnd end = SmallGameEnd::None;  // Between: a goal no module's transition entered
};

// one episode of the small game from the serve seeded by `seed`, `agent`
// (restricted with small_game_keeps) choosing; every transition goes to
// agent.observe() (ignored when its learning is off) and to `on_transition`
// if set. `until_attacker`: serves are drawn again (seeds derived from
// `seed`) until the first decision is the attacker's (the at-rest serves:
// a quarter land there).
SmallGameEpisode play_small_game_episode(MdpEnv& env, AdpAgent& agent, std::uint64_t seed, bool until_attacker,
                                         const std::function<void(const Transition&)>& on_transition = {});

// "the 139 DribbleKick transitions learned before": a fresh small-game
// learner (config, rewards; seeded by `seed`) plays episodes on `env`
// (small_game_at_rest_env) until it has recorded `count` DribbleKick
// transitions (KickFastForward from the attacker's KickStartStates); those,
// in order. `episodes` (if set) gets the number of episodes played.
std::vector<Transition> record_dribble_kicks(const MdpEnvConfig& env, const AdpConfig& config, const Rewards& rewards,
                                             int count, std::uint64_t seed, int* episodes = nullptr);

struct Fig78Options {
  int episodes = 120;  // learning episodes
  int every = 10;      // an evaluation before the first and after every `every` episodes
  int passes = 10;     // passes per evaluation (the thesis: ten)
  std::uint64_t seed = 1;
};

struct Fig78Run {
  std::vector<int> stages;  // episodes learned before each evaluation: 0, every, 2 every, ...
  std::vector<int> goals;   // per stage: goals in the evaluation's passes
  std::vector<int> caught;  // per stage: passes the attacker caught
  // over all evaluations: passes ended by each SmallGameEnd, and goals among them
  std::array<int, kNumSmallGameEnds> ends{}, end_goals{};
  int learning_goals = 0;   // goals in the learning episodes
  std::int64_t dribbles = 0;  // Dribble transitions recorded while learning
};

// one learning run of Fig. 7.8: `agent` (restricted, holding whatever it
// starts from) learns on pass episodes seeded by (seed, 1, e); before the
// first and after every `every` episodes a copy of it with learning off
// plays `passes` passes seeded by (seed, 2, i), the same at every stage
// (and, with the same seed, in every run: the runs are paired). The
// evaluations play on an env of their own, so they never change the
// learning run.
Fig78Run run_fig78(const MdpEnvConfig& env, AdpAgent& agent, const Fig78Options& options);

}  // namespace kicker
