// Player: the control program of thesis Fig. 6.2, the same on the simulated
// and the real table. Every 20 ms cycle it updates the world model,
// finds the module the play is in, runs the transient rules between MDP
// states, and at a decision point stops and waits for an action (from a
// Selector or from MdpEnv::step()). A chosen action runs as a unit: a kick
// until the ball reaches an end state; a Dribble macro action (§5.1.2) as
// passes and locks until its target, a loss, or (Single, TargetList) the
// LockSlow that stops the ball. Each module passage is emitted as a
// Transition, with the learning accelerations of §6.3.4.
//
// Usage, once per cycle:
//   if (player.tick(body.read(), commands)) player.decide(selector.choose(
//       player.decision_state(), player.mask()));
//   body.write(commands);
// The commands of a cycle in which tick() returned true are those of the
// waiting Player (rods hold their positions); decide() starts the action
// with the next tick.
#pragma once

#include <array>
#include <bitset>
#include <memory>
#include <optional>
#include <vector>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/kick_actions.h"
#include "kicker/env/actions/lock_actions.h"
#include "kicker/env/actions/pass_actions.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/player_config.h"
#include "kicker/env/mdp/possession.h"
#include "kicker/env/mdp/transition.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

class Player {
 public:
  Player(const TableConfig& table, const WorldModelConfig& world, const ActionConfig& actions,
         const PlayerConfig& config, const MdpModel& model);
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  void reset();
  // one cycle; true when the Player waits for a decision
  bool tick(const Observation& obs, RodCommands& commands);
  bool awaiting_decision() const { return awaiting_; }
  MdpState decision_state() const { return decision_; }
  Module decision_module() const { return decision_module_; }
  // the decision state's actions; with less than the possession rule's
  // shoot_margin left of the robot's time on the ball, DoNothing is taken
  // out where a kick applies (the robot knows the rule and shoots)
  ActionMask mask() const;
  // starts `action` at the decision state; throws std::invalid_argument
  // (naming the action and the state) if the mask does not allow it
  void decide(MdpAction action);

  // the ball was placed by hand to start in a state of `set` (MdpEnv's
  // reset from a placement, the sweep's exploring starts): while no module
  // runs, a situation that is a state of `set` settles as that state
  // rather than as a KickEndState; any other as usual. KickStart: a still
  // or slow ball in the kick-able band is a DribbleKick decision, as if a
  // dribble had brought it there. Cleared once a state starts, and by reset().
  void start_in(StateSet set) { start_in_ = set; }
  // one cycle in which only the world model sees the frame: no module, no
  // transient rule, no decision (the caller holds the rods). A ball placed
  // by hand is watched for a few cycles first, so that a ball at rest is
  // still (still_cycles) when play starts, not a slow ball settling
  void watch(const Observation& obs) { world_.update(obs); }

  // the ball was moved by hand (a new serve): whatever module runs is
  // dropped without a transition, and play starts afresh
  void abandon();

  // the referee did not give the goal the Player perceived (a lifted ball
  // flying over the end wall leaves the camera's view just like a goal):
  // the transitions that goal emitted are withdrawn, the world model
  // forgets the ball, and play goes on (the ball is served again)
  void overrule_goal();

  // the referee took the ball for a possession violation and gave it to
  // the opponent at `to` (an OpponentStartState): the running module (or
  // the pending decision) ends in `to`, and the Opponent module runs from
  // `to` (the referee lays the ball there, as it does a serve)
  void concede(MdpState to);
  // how long the ball the robot sees has stayed in one possession zone (s)
  const PossessionClock& possession() const { return possession_; }

  // the transitions emitted (in order) since clear_transitions()
  const std::vector<Transition>& transitions() const { return transitions_; }
  void clear_transitions() { transitions_.clear(); }
  // a goal state was entered: the episode is over
  std::optional<MdpState> terminal() const { return terminal_; }

  const WorldModel& world() const { return world_; }
  const MdpModel& model() const { return model_; }
  const PlayerConfig& config() const { return config_; }
  int kicks() const { return kicks_total_; }
  // modules dropped without a transition (timeouts, a new serve)
  int abandoned() const { return abandoned_; }
  // what the control program is doing: "free", "opponent", "kick",
  // "do_nothing", "dribble", "done" (logs and tests)
  const char* mode_name() const;

 private:
  enum class Mode { Free, Opponent, Kick, DoNothing, Dribble, Done };
  enum class DribblePhase { Plan, Pass, Lock };
  // every atomic action of one rod, allocated once
  struct RodActions {
    RodActions(RodRole rod, const ActionConfig& c);
    Block block, soft_block;
    Clear clear;
    DefaultAction default_action;
    LockFast lock_fast;
    LockSlow lock_slow;
    std::array<Kick, 6> kicks;          // by BasicAction order
    std::array<LockedPass, 6> passes;   // LongBack L/R, ShortBack L/R, Parallel L/R
    std::array<Touch, 2> touches;       // Left, Right
    std::array<Touch, 2> flat_touches;  // Left, Right, keeping the ball in the kick-able band
    Kick tap;                           // KickSlowForward that reaches beyond the bands
  };

  void run(RodRole rod, AtomicAction* action);
  ActionStatus tick_rods(RodCommands& commands);
  void transient();
  template <class A>
  void all(A RodActions::*which);  // every rod runs its `which`
  AtomicAction* kick_action(RodRole rod, BasicAction kick);
  AtomicAction* pass_action(RodRole rod, BasicAction pass);
  std::optional<RodRole> rolls_to() const;
  void clear_ahead_of(double x);

  std::optional<MdpState> settled(std::optional<MdpState> now);
  void start_from(MdpState state);
  void free_play();
  void emit(Module m, MdpState s, MdpAction a, MdpState next, bool credited = false);
  void end_module(MdpState next);
  void tick_dribble(std::optional<MdpState> end);
  void emit_dribble(MdpState next);  // the dribble's transition, its intermediate states' credited
  MdpState loose_here() const;       // the Loose on the side of the rod the ball lies
  void finish_dribble(MdpState next);
  void fail_dribble(std::optional<MdpState> at);
  std::optional<BasicAction> plan_pass(MdpState at) const;
  bool still_target() const;  // the dribble's target is a Still state

  const TableConfig& table_;
  const ActionConfig& action_config_;
  PlayerConfig config_;
  const MdpModel& model_;
  WorldModel world_;
  std::vector<std::unique_ptr<RodActions>> rods_;
  std::array<AtomicAction*, kRodsPerTeam> active_{};
  std::array<AtomicAction*, kRodsPerTeam> wanted_{};
  std::array<ActionStatus, kRodsPerTeam> status_{};

  Mode mode_ = Mode::Free;
  bool awaiting_ = false;
  MdpState decision_{};
  Module decision_module_ = Module::Opponent;
  std::optional<MdpState> terminal_;
  std::size_t goal_transitions_from_ = 0;  // transitions_[i >= this]: emitted in the goal's cycle

  // the running module
  struct Running {
    Module module = Module::Opponent;
    MdpState start{};
    MdpAction action{};
    RodRole rod = RodRole::Defender;
    double t0 = 0;
    int kicks = 0;
    bool kicked = false;
  } cur_;
  // the running Dribble macro action
  struct Dribbling {
    DribblePhase phase = DribblePhase::Plan;
    std::optional<BasicAction> pass;       // Single / TargetList: the action's pass
    std::optional<BasicAction> sub;        // the pass running now
    double sub_t0 = 0;
    std::bitset<kNumMdpStates> reached;    // KickStart states seen after a pass
    std::vector<MdpState> intermediates;   // Combined: still states on the way
    std::optional<MdpState> last_still;    // Combined: the still state the latest pass started from
    std::optional<double> last_pass_y;     // Combined: the ball's y when the previous pass started
    int retries = 0;                       // passes in a row that left it there
  } dr_;

  std::optional<StateSet> start_in_;  // start_in()
  std::optional<MdpState> candidate_;
  int candidate_count_ = 0;
  PossessionClock possession_;  // on the ball the world model sees
  std::vector<std::uint64_t> decision_mask_;  // mask() at the decision point
  std::vector<Transition> transitions_;
  int kicks_total_ = 0;
  int abandoned_ = 0;
  bool trace_ = false;  // KICKER_PLAYER_TRACE set: transitions and abandons to stderr
};

}  // namespace kicker
