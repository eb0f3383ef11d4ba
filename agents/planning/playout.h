// Playouts of the planning tree: one (action, reaction) pair played on a
// restored copy of the planning simulator, with the robot's own Player and
// action controllers, until the next planning state (the robot waits for a
// decision again), a goal, the opponent gaining control, or the horizon.
//
// A PlanningNode is where a playout starts: the planning simulator's whole
// state (SimTable::save) and the rods the robot holds while it waits. The
// root node is built from what the robot knows (DecisionContext: its ball
// estimate and encoders); the opponent's rods, which it cannot see, start
// centred and are played by the reaction hypothesis (which may first settle
// them, the ball held: PlannerConfig::opponent_settle_cycles). A playout
// restores the node, lets a fresh Player watch the ball for a few cycles
// with the rods held (as a waiting Player holds them), lets it reach its
// decision, and decides the action.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kicker/agents/planning/planner_config.h"
#include "kicker/agents/planning/reaction_counts.h"
#include "kicker/env/actions/action_config.h"
#include "kicker/env/mdp/decision_context.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/player.h"
#include "kicker/env/mdp/player_config.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/env/world/opponent_policy.h"

namespace kicker {

// what the planner simulates with: the planning simulator (possibly
// mismatched with the table it plays, model_error.h) and the robot's own
// world model, actions and transient rules
struct PlanningModel {
  SimConfig sim;
  WorldModelConfig world;
  ActionConfig actions;
  PlayerConfig player;
  std::filesystem::path opponents_dir;  // profiles of registry reactions (<dir>/<name>.json)
};

// an ActionMask that owns its bits (a Player's mask() is a view of its
// own buffer, which the next decision overwrites)
struct OwnedMask {
  OwnedMask() = default;
  explicit OwnedMask(const ActionMask& m) : words(m.words().begin(), m.words().end()), size(m.size()) {}
  ActionMask view() const { return ActionMask(words, size); }
  std::vector<std::uint64_t> words;
  int size = 0;
};

struct PlanningNode {
  SimState sim;
  RodCommands hold{};  // the robot's rods while it waits
  MdpState state{};    // the robot's decision state there
  // the root: the opponent's rods are not known (and its ball, placed as
  // estimated, is held there while the reaction settles them)
  bool root = false;
};

struct PlayoutResult {
  bool played = false;  // false: the playout's Player did not reach a decision allowing the action
  Outcome outcome = Outcome::Undecided;
  std::optional<MdpState> end_state;  // the MDP state it ended in (planning state, opponent's, goal)
  double seconds = 0;                 // of play after the decision
  // the leaf's facts for the hand heuristic: the ball's x (world frame)
  // and who controls it, as the playout's Player sees it
  double ball_x = 0;
  Controller controller = Controller::Nobody;
  // RobotControl: the next planning node and its actions
  std::optional<PlanningNode> next;
  OwnedMask next_mask;
};

class PlayoutWorker {
 public:
  PlayoutWorker(const PlanningModel& model, const MdpModel& mdp, const PlannerConfig& config);
  PlayoutWorker(const PlayoutWorker&) = delete;
  PlayoutWorker& operator=(const PlayoutWorker&) = delete;

  // the root node: the ball where the robot estimates it, its rods where
  // its encoders read them; nullopt when the robot does not know the ball
  std::optional<PlanningNode> root(const DecisionContext& context, MdpState state);
  // plays `action` from `node` with reaction hypothesis `reaction`.
  // `settle_key` names (node, reaction, seed) within one decision: the
  // playouts of one node and reaction share their watch and settle cycles
  // (played once, then replayed to the Player and the reaction without the
  // simulator, bit for bit); forget() before a new decision
  PlayoutResult play(const PlanningNode& node, MdpAction action, int reaction, std::uint64_t seed,
                     std::uint64_t settle_key);
  void forget() { settled_.clear(); }

  int reactions() const { return static_cast<int>(reactions_.size()); }
  std::int64_t cycles() const { return cycles_; }  // control cycles simulated

 private:
  // the watch and settle cycles of one (node, reaction, seed): what the
  // Player read and what the reaction saw and was given, each cycle, and
  // the simulator where they ended
  struct Settled {
    std::uint64_t key = 0;
    std::size_t opponent_settle = 0;   // leading view / incoming entries: the reaction settling alone
    std::vector<Observation> robot;    // read() before each of the Player's watch() / tick()
    std::vector<Observation> view;     // the reaction's view at each cycle
    std::vector<RodCommands> incoming; // the reaction's commands before its act()
    bool waiting = false;
    RodCommands commands{};
    SimState end;
  };
  // brings the Player and the reaction to the end of the watch and settle
  // cycles, from the record when there is one; true when the Player waits
  bool settle(const PlanningNode& node, OpponentPolicy& reaction, std::uint64_t key);
  void cycle(const RodCommands& commands);
  void leaf_facts(PlayoutResult& r) const;

  const PlannerConfig& config_;
  SimTable sim_;
  Player player_;
  std::vector<std::shared_ptr<OpponentPolicy>> reactions_;
  RodCommands commands_{};
  std::int64_t cycles_ = 0;
  std::vector<Settled> settled_;  // this decision's records
};

// a reaction hypothesis by name: "hold", or an opponent of the registry
std::shared_ptr<OpponentPolicy> make_reaction(const std::string& name, const PlanningModel& model);

}  // namespace kicker
