// The four opponent models of SPEC §7 (thesis §5.2, §6.3.2, §6.3.4), from
// simple to complex, each a selector over the atomic actions of its rods:
//   Clear     no opponent: every figure turned up, never touching the ball.
//   Centered  figures still, hanging, rods centred; a rod that gets the ball
//             under control passes it back at a friendly medium speed (the
//             rods in front turn up to let it through).
//   Blocked   one consistent, competent player: while the robot controls the
//             ball, every rod between the ball and the own goal stands on
//             the ball's line (BlockAtPos at its y); a ball coming to it is
//             caught (LockFast, LockSlow), held and shot with fixed habits
//             (or, less aggressively, passed); otherwise Block / SoftBlock.
//   Dynamic   Blocked, plus: it remembers, per robot state (the robot rod
//             controlling the ball and its y-region), the direction of the
//             shots that followed; once the same habit came `repeats` times
//             in a row from a state, it stands on the predicted line as soon
//             as the robot has the ball there. set_player(k) brings a new
//             player with skills drawn from the profile.
// Everything is in the opponent's own frame, where its WorldModel calls its
// own team "Robot" and the real robot "Opponent".
#pragma once

#include <array>
#include <optional>

#include "kicker/env/opponents/scripted_opponent.h"

namespace kicker {

// a possession (or a pass) survives this many cycles in which the player's
// belief says otherwise while the ball stays in the rod's reach
inline constexpr int kGraceCycles = 8;

class ClearOpponent final : public ScriptedOpponent {
 public:
  ClearOpponent(const TableConfig& table, const WorldModelConfig& world, const ActionConfig& actions,
                const OpponentProfile& profile, std::uint64_t player_seed = 0)
      : ScriptedOpponent("clear", table, world, actions, profile, player_seed) {}

 protected:
  void select(RodChoices& next) override;
};

class CenteredOpponent final : public ScriptedOpponent {
 public:
  CenteredOpponent(const TableConfig& table, const WorldModelConfig& world,
                   const ActionConfig& actions, const OpponentProfile& profile,
                   std::uint64_t player_seed = 0)
      : ScriptedOpponent("centered", table, world, actions, profile, player_seed) {}
  int passes() const { return passes_; }  // passes begun since the last reset

 protected:
  void select(RodChoices& next) override;
  void on_reset() override;

 private:
  double clear_until_ = -1;  // rods in front of a pass stay turned up until then
  int passing_ = -1;         // the rod passing, or -1
  int last_kicker_ = -1;     // the rod that passed last
  int lost_ = 0;             // cycles the passing rod's control has flickered
  int passes_ = 0;
};

class BlockedOpponent : public ScriptedOpponent {
 public:
  BlockedOpponent(const TableConfig& table, const WorldModelConfig& world,
                  const ActionConfig& actions, const OpponentProfile& profile,
                  std::uint64_t player_seed = 0)
      : BlockedOpponent("blocked", table, world, actions, profile, player_seed) {}
  int shots() const { return shots_; }    // shots begun since the last reset
  int passes() const { return passes_; }  // passes begun since the last reset

 protected:
  BlockedOpponent(const char* name, const TableConfig& table, const WorldModelConfig& world,
                  const ActionConfig& actions, const OpponentProfile& profile,
                  std::uint64_t player_seed)
      : ScriptedOpponent(name, table, world, actions, profile, player_seed) {}
  void select(RodChoices& next) override;
  void on_reset() override;
  // where a guarding rod stands while the robot controls the ball (own frame)
  virtual double guard_y(RodRole rod) const;

 private:
  enum class Phase { None, Control, Kick };
  struct Possession {
    Phase phase = Phase::None;
    int rod = -1;
    bool shoot = true;
    KickDirection direction = KickDirection::Forward;
    double hold_until = -1;
    int lost = 0;  // cycles the control has flickered
  } possession_;
  double clear_until_ = -1;
  int kicking_rod_ = -1;
  int shots_ = 0, passes_ = 0;
};

// Dynamic's memory: per robot state, the lateral slope (dy/dx, own frame)
// of the robot's recent shots from it
class ShotMemory {
 public:
  static constexpr int kStates = kRodsPerTeam * 5;
  static constexpr int kSize = 8;  // shots remembered per state
  static int state(RodRole robot_rod, Region region) {
    return static_cast<int>(robot_rod) * 5 + static_cast<int>(region);
  }
  void clear();
  void record(int state, double slope, int direction_class);
  // the habit of a state: the mean slope of its last `repeats` shots if
  // they all went the same way (−1 right, 0 forward, +1 left)
  std::optional<double> habit(int state, int repeats) const;
  int count(int state) const { return count_[state]; }
  int total() const { return total_; }

 private:
  struct Shot {
    double slope = 0;
    int direction = 0;
  };
  std::array<std::array<Shot, kSize>, kStates> shots_{};
  std::array<int, kStates> count_{};  // shots recorded (the ring holds the last kSize)
  int total_ = 0;
};

class DynamicOpponent final : public BlockedOpponent {
 public:
  DynamicOpponent(const TableConfig& table, const WorldModelConfig& world,
                  const ActionConfig& actions, const OpponentProfile& profile,
                  std::uint64_t player_seed = 0);
  const ShotMemory& memory() const { return memory_; }
  // the robot state it saw last (−1: none), and whether it anticipated a shot from it
  int last_state() const { return state_; }
  int anticipations() const { return anticipations_; }  // shots anticipated so far
  int shots_seen() const { return memory_.total(); }

 protected:
  void observe(const Observation& seen) override;
  void on_reset() override;
  void on_new_player() override;
  double guard_y(RodRole rod) const override;

 private:
  void finish_track();
  OpponentProfile::Memory config_;
  ShotMemory memory_;
  int state_ = -1;           // robot state while the robot controls the ball
  Vec2 start_{};             // the ball there (filtered)
  double release_time_ = 0;  // when the robot's control ended (s)
  bool anticipating_ = false;
  std::optional<double> slope_;  // the habit of the current state
  // a shot being measured: least squares of the lateral over the forward travel
  bool tracking_ = false;
  int track_state_ = -1;
  int track_frames_ = 0;
  double sxx_ = 0, sxy_ = 0;
  int anticipations_ = 0;
};

}  // namespace kicker
