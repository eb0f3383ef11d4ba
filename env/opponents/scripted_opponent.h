// ScriptedOpponent: the frame shared by the opponent models of SPEC §7
// (thesis §5.2, §6.3.2). A human at the other side of the table sees the
// ball and the robot's rods, late and not quite where they are; he knows
// where his own hands are. So each cycle the view (already in the
// opponent's own frame, where the robot's geometry and actions apply
// unchanged) is
//   1. delayed by the player's reaction delay (a ring of past views; his
//      own rods stay current),
//   2. blurred by his position error (Gaussian, correlated over a short
//      time: a misjudgement drifts, it does not flicker 50 times a second),
//   3. fed to the opponent's own WorldModel (configs/world.json), which
//      extrapolates the delayed ball as the robot's does over its camera
//      latency: smooth rolling is anticipated, a kick is seen late;
// then a per-model selector (select()) picks, for each of the four rods,
// the atomic action it runs this cycle (the robot's own controllers of
// env/actions, with the player's shot and pass speeds), and the actions
// write the commands. Deterministic given reset(seed): one std::mt19937_64
// per opponent. Nothing is allocated in act().
//
// Episodes and players: reset(seed) starts an episode (the world model, the
// delay line and the actions start afresh); what a player has learnt about
// the robot (Dynamic) survives episodes. set_player(k) brings a new player:
// skills drawn from the profile's skill ranges (seeded by player_seed and
// k), nothing learnt.
//
// The view is SimTable::opponent_view(): the true ball, mirrored; the
// player's own delay and error are all the imperfection of his eyes.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/kick_actions.h"
#include "kicker/env/actions/lock_actions.h"
#include "kicker/env/actions/pass_actions.h"
#include "kicker/env/opponents/back_tap.h"
#include "kicker/env/opponents/opponent_profile.h"
#include "kicker/env/world/opponent_policy.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

// what one rod does this cycle
enum class Play {
  Default,    // DefaultAction: hanging, centred
  Block,      // Block: in the ball's way
  SoftBlock,  // Block with the soft torque limit
  BlockAt,    // BlockAtPos at RodChoice::y
  Clear,      // Clear: figures turned up
  LockFast,
  LockSlow,
  Shoot,      // Kick{Fast}{RodChoice::direction} at the player's shot speed
  Pass,       // KickSlowForward at the profile's pass speed
  BackTap,    // BackTap at the pass speed: a ball behind the rod rolls back to the rod behind
  ShortBack,  // LockedPass ShortBack: a ball locked behind the goalkeeper rolls across (or along) the rod
  Hold,       // DoNothing: the last command stays (a held lock)
};
const char* play_name(Play p);

struct RodChoice {
  Play play = Play::Default;
  KickDirection direction = KickDirection::Forward;  // Shoot
  double y = 0;  // BlockAt: the y (m, own frame); ShortBack: its sign is the direction (+: left)
};
using RodChoices = std::array<RodChoice, kRodsPerTeam>;

class ScriptedOpponent : public OpponentPolicy {
 public:
  ScriptedOpponent(const char* name, const TableConfig& table, const WorldModelConfig& world,
                   const ActionConfig& actions, const OpponentProfile& profile,
                   std::uint64_t player_seed = 0);
  ~ScriptedOpponent() override;
  // the actions hold references into this object
  ScriptedOpponent(const ScriptedOpponent&) = delete;
  ScriptedOpponent& operator=(const ScriptedOpponent&) = delete;

  void reset(std::uint64_t seed) override;
  void act(const Observation& view, RodCommands& commands) override;

  // a new player: index ≥ 0 draws skills from the profile's skill ranges
  // (seeded by player_seed and index; the nominal skills if the profile has
  // none), index < 0 is the profile's nominal player; what was learnt is
  // forgotten. Call it between games: his episode starts at the next reset()
  // (SimTable::reset calls it)
  void set_player(int index);
  int player() const { return player_; }
  const OpponentSkills& skills() const { return skills_; }

  const char* name() const { return name_; }
  const OpponentProfile& profile() const { return profile_; }
  // the opponent's belief, in its own frame ("Robot" there is the opponent itself)
  const WorldModel& world() const { return world_; }
  // this cycle's choice, action and status per rod
  const RodChoices& choices() const { return current_; }
  const char* action_name(RodRole r) const;
  ActionStatus status(RodRole r) const { return status_[static_cast<int>(r)]; }
  // the ball as the player perceived it this cycle (delayed, with his error)
  const std::optional<Vec2>& perceived_ball() const { return seen_.ball; }

 protected:
  // fills `next` (preset to this cycle's defaults: last cycle's choices)
  virtual void select(RodChoices& next) = 0;
  // every perceived frame, after the world model's update and before select()
  virtual void observe(const Observation& seen) { (void)seen; }
  virtual void on_reset() {}
  virtual void on_new_player() {}

  std::mt19937_64& rng() { return rng_; }
  const TableConfig& table() const { return table_; }
  const ActionConfig& actions() const { return actions_; }
  double now() const { return world_.time(); }
  // rod axis x in the opponent's own frame: its own rods and the robot's
  double own_x(RodRole r) const { return world_.rod_x(r); }
  double robot_x(RodRole r) const;
  // the own rod lies between the ball and the own goal, beyond the reach of its feet
  bool guards(RodRole r) const;
  // a figure of the own rod can get to a ball at y (within its travel)
  bool can_reach(RodRole r, double y) const;
  // the own rod that the moving ball will reach next, within the block horizon
  std::optional<RodRole> arriving_rod() const;
  // a controlled ball at `rod` brought in front of it and still: a ball
  // behind the rod is tapped back to the rod behind (BackTap); behind the
  // goalkeeper, in the goal mouth, it is locked (LockSlow) and rolled along
  // the rod away from the middle (PassShortBack, thesis §3.3); a moving one
  // is caught (LockFast / LockSlow).
  // Writes the manoeuvre into `c` and returns false while one is needed;
  // true when the ball lies ready to be kicked (still in the kick-able or
  // positive lock band, or locked there). `flicker`: the belief lost the
  // control this cycle; whatever the rod does goes on
  bool ready_to_kick(RodRole rod, bool flicker, RodChoice& c) const;
  // a y on the field: predictions folded at the side walls
  double fold(double y) const;
  // the direction of the next shot: the habit, spoilt by the accuracy
  KickDirection shot_direction();

 private:
  struct RodActions;
  void apply_skills();
  // one perceived frame: the ball of `late` (with the error), the own rods of `now_view`
  void perceive(const Observation& late, const Observation& now_view);
  AtomicAction& action_for(int rod, const RodChoice& c);

  const char* name_;
  TableConfig table_;
  WorldModelConfig world_config_;
  ActionConfig base_actions_;
  ActionConfig actions_;  // with the player's shot and pass speeds
  OpponentProfile profile_;
  std::uint64_t player_seed_;
  int player_ = -1;
  OpponentSkills skills_;
  WorldModel world_;
  std::array<std::unique_ptr<RodActions>, kRodsPerTeam> rods_;
  RodChoices current_{};
  std::array<AtomicAction*, kRodsPerTeam> active_{};
  std::array<ActionStatus, kRodsPerTeam> status_{};
  RodCommands last_{};  // the commands of the last cycle
  std::array<Observation, kMaxReactionDelayCycles + 1> ring_{};
  int head_ = 0, stored_ = 0;
  Observation seen_{};
  Vec2 error_{};  // the current misjudgement of the ball's position (m)
  bool error_started_ = false;
  double error_frame_ = -1;  // the camera time the error was last advanced for
  double period_ = 0.02;  // s between views (the control period)
  std::mt19937_64 rng_;
  int alternate_ = 0;
};

}  // namespace kicker
