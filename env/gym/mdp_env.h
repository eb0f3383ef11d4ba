// MdpEnv: the StarKick MDP as a Gymnasium-style environment (SPEC §5,
// thesis chapter 5). One step is one decision: the observation is the MDP
// state id at a decision point, the action an MDP action id (a kick, or a
// Dribble macro action that runs passes and locks as a unit). Between
// decisions the simulated table plays on at 50 Hz: the Player (env/mdp)
// runs the transient rules and the Opponent module, the scripted opponent
// plays its rods.
//
//   kicker::MdpEnv env(kicker::MdpEnvConfig::load("configs/mdp_env.json"));
//   auto [state, info] = env.reset(7);          // state: MDP state id
//   // info.action_mask: the actions applicable at this decision point
//   kicker::MdpStepResult r = env.step(action);  // action: MDP action id
//   // r.observation (state id), r.reward, r.terminated, r.truncated,
//   // r.info.transitions, r.info.module, r.info.sim_seconds, r.info.kicks
//
// Reward: the sum over the states entered during the step (+1 OpponentGoal,
// −1 OwnGoal, step_reward for every other), credited transitions excluded.
// Terminated on a goal state only; truncated on the time limit. A ball at
// rest for stall_seconds that the robot does not control (nobody plays it:
// the Clear opponent, a dead spot) is served again (info.dead_seconds counts
// that wait: it is not play); the module running then
// is dropped without a transition. A goal the Player perceives ends the
// episode only if the simulation confirms it (the ball in that goal within
// goal_confirm_seconds): a lifted ball flying over the end wall vanishes
// from the camera like a goal, and such a goal is overruled (its
// transitions withdrawn, the ball served again). The referee also enforces
// the time-of-possession rule (possession.h, configs/player.json) on the
// true ball: a robot that holds the ball too long loses it — the running
// module ends in the OpponentStartState of the rod the ball is given to,
// and the ball is laid there — and an opponent that does gives it to the
// robot. Same seed, same episode.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "kicker/env/gym/ball_placement.h"
#include "kicker/env/gym/spaces.h"
#include "kicker/env/gym/vector_env.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/player.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/opponent_policy.h"

namespace kicker {

// how MdpEnv puts the ball into play (configs/mdp_env.json "serve.mode")
enum class ServeMode { ThrowIn, PassToAttacker, PassFromDefender };
const char* serve_mode_name(ServeMode m);  // "throw_in", "pass_to_attacker", "pass_from_defender"
std::optional<ServeMode> serve_mode_from_name(const std::string& name);

struct MdpEnvConfig {
  SimConfig sim;
  WorldModelConfig world;
  ActionConfig actions;
  PlayerConfig player;
  DribbleForm dribble = DribbleForm::Combined;
  std::string opponent = "centered";      // clear | centered | blocked | dynamic
  std::filesystem::path opponents_dir;    // profiles: <dir>/<opponent>.json
  double episode_seconds = 600;           // truncation (s of play)
  double stall_seconds = 4;               // no state entered for this long: serve again (s)
  // the referee: a goal the Player perceives counts only if the ball is in
  // that goal within this time; otherwise it is overruled (s)
  double goal_confirm_seconds = 1;
  double step_reward = -0.001, goal_reward = 1.0, own_goal_reward = -1.0;
  struct Serve {
    // throw_in: the ball thrown in near the centre line, direction uniform;
    // pass_to_attacker (thesis Table 7.3's setting): the ball passed from
    // the opponent attacker to the robot's attacker; pass_from_defender
    // (Fig. 7.8's setting): passed from the opponent defender to it
    ServeMode mode = ServeMode::ThrowIn;
    double x_lo = -0.02, x_hi = 0.02, y_lo = -0.25, y_hi = 0.25;  // throw-in: where (m)
    double speed_lo = 0.2, speed_hi = 1.0;                        // throw-in: how fast (m/s)
    // exploring starts (either mode): this fraction of serves sets the
    // ball at rest in the control range of a random robot rod, anywhere its
    // figures reach
    double at_rod_fraction = 0;
    // pass_to_attacker: released rolling (no slip) just in front of the
    // opponent attacker (towards the robot's attacker, +x), pass_release_gap
    // beyond the reach of its figures (rod_reach: a figure still turning up
    // at the start of an episode cannot strike it), straight along x at a y
    // uniform in the robot attacker's reach narrowed by pass_y_margin, at a
    // speed uniform in [pass_speed_lo, pass_speed_hi]
    double pass_release_gap = 0.005, pass_y_margin = 0.03;  // m
    double pass_speed_lo = 0.5, pass_speed_hi = 1.0;          // m/s
    // after a possession violation: at rest restart_dx ahead of the
    // receiving rod (its team's frame), y uniform in its reach narrowed by
    // restart_y_margin
    double restart_dx = 0.045, restart_y_margin = 0.03;  // m
    // pass_from_defender (thesis Fig. 7.8's small game): the same pass from
    // the opponent defender, the rod just beyond the robot's attacker:
    // released rolling (no slip) defender_release_gap beyond the reach of
    // its figures, straight along -x towards the robot's attacker, at a y
    // uniform in the attacker's reach narrowed by defender_y_margin, at a
    // speed uniform in [defender_speed_lo, defender_speed_hi]
    double defender_release_gap = 0.005, defender_y_margin = 0.03;  // m
    double defender_speed_lo = 0.1, defender_speed_hi = 0.3;        // m/s
  } serve;

  static MdpEnvConfig load(const std::filesystem::path& file);
};

struct MdpInfo {
  ActionMask action_mask;               // at the new decision point
  std::vector<Transition> transitions;  // every module transition passed through
  Module module = Module::Opponent;     // the module of the new decision point
  double sim_seconds = 0;               // since reset
  int kicks = 0;                        // since reset
  int goals_for = 0, goals_against = 0; // since reset (0 or 1: a goal ends the episode)
  int goals_overruled = 0;              // since reset: perceived goals the simulation did not confirm
  // since reset: the time dead balls (at rest, not the robot's) lay before
  // they were served again, stall_seconds each (s; counted in sim_seconds)
  double dead_seconds = 0;
  // since reset: the time-of-possession rule (possession.h) as the referee
  // enforced it on the true ball — the robot's violations (the ball given
  // to the opponent), the opponent's (given to the robot), and the longest
  // the robot kept the ball in one zone (s)
  int possession_lost = 0, possession_won = 0;
  double longest_possession = 0;
};

struct MdpStepResult {
  int observation = 0;
  double reward = 0;
  bool terminated = false;
  bool truncated = false;
  MdpInfo info;
};

// builds the opponent named in the config (default: env/opponents' registry)
using OpponentFactory =
    std::function<std::shared_ptr<OpponentPolicy>(const MdpEnvConfig& config)>;
OpponentFactory default_opponent_factory();

// the serve of `s` on `sim`: the ball thrown in near the centre line or
// passed to the robot's attacker from the opponent attacker or the opponent
// defender (s.mode), or
// (at_rod_fraction of the serves) laid at rest in a robot rod's control
// range; every random number is drawn from `rng`. MdpEnv serves with it, and
// so does the virtual table's referee.
void serve_ball(const MdpEnvConfig::Serve& s, std::mt19937_64& rng, SimTable& sim);
// the restart after a possession violation: the ball at rest in front of
// the rod of `to` (possession_given_to), anywhere its figures reach
void restart_ball(const MdpEnvConfig::Serve& s, std::mt19937_64& rng, SimTable& sim, PossessionZone to);

class MdpEnv {
 public:
  explicit MdpEnv(const MdpEnvConfig& config, OpponentFactory factory = {});
  ~MdpEnv();
  MdpEnv(const MdpEnv&) = delete;
  MdpEnv& operator=(const MdpEnv&) = delete;

  std::pair<int, MdpInfo> reset(std::uint64_t seed);
  // an episode that starts from a placement (ball_placement.h: the ball,
  // and a robot rod, put by hand) instead of a serve; later serves are as
  // usual. Unlike reset(seed), the transitions played before the first
  // decision are returned in info.transitions (an Opponent placement's
  // Opponent transition), those of an episode that ended before it too
  // (it is served again, as reset(seed) does).
  std::pair<int, MdpInfo> reset(std::uint64_t seed, const BallPlacement& placement);
  MdpStepResult step(int action);

  Discrete observation_space() const { return {kNumMdpStates}; }
  Discrete action_space() const { return {model_.num_actions()}; }
  std::string_view state_name(int id) const;
  std::string_view action_name(int id) const;

  const MdpEnvConfig& config() const { return config_; }
  const MdpModel& model() const { return model_; }
  SimTable& sim() { return sim_; }
  const Player& player() const { return *player_; }
  OpponentPolicy& opponent() { return *opponent_; }
  // an observer of the table (videos, measurements of the true ball):
  // called after every 20 ms control cycle, also those played while a
  // perceived goal waits for confirmation; it only looks, so the episode is
  // the same with or without it. Unset (the default) it costs one branch.
  void set_cycle_observer(std::function<void(const SimTable&)> f) { on_cycle_ = std::move(f); }

 private:
  void serve();
  std::pair<int, MdpInfo> start(std::uint64_t seed, const BallPlacement* placement);
  // plays cycles until a decision point, a goal or the time limit
  void play(MdpStepResult& r);
  bool goal_confirmed();
  // the time-of-possession rule, once a cycle; true when it moved the ball
  bool enforce_possession();

  MdpEnvConfig config_;
  MdpModel model_;
  SimTable sim_;
  std::unique_ptr<Player> player_;
  std::shared_ptr<OpponentPolicy> opponent_;
  RodCommands commands_{};
  std::mt19937_64 rng_;
  double last_progress_ = 0;
  int overruled_ = 0;  // goals overruled since reset
  double dead_seconds_ = 0;  // since reset: dead balls' wait for their serve (s)
  PossessionClock possession_;  // the referee's, on the true ball
  int possession_lost_ = 0, possession_won_ = 0;
  double longest_possession_ = 0;
  std::function<void(const SimTable&)> on_cycle_;
  bool trace_ = false;  // KICKER_PLAYER_TRACE: serves to stderr
};

// N MdpEnvs on a thread pool (env/gym/vector_env.h)
using MdpVectorEnv = VectorEnv<MdpEnv, int, MdpInfo, MdpStepResult, int>;

}  // namespace kicker
