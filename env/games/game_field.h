// GameField: the table as the action games (thesis §6.2.2) play on it, and
// nothing more: set a trial up, run one 20 ms cycle with an atomic action,
// and what the referee sees. The games (action_games.h) count outcomes
// through this interface only, so the same counting runs on the simulated
// table (GameTable) and on the hardware runner (the real table, or the
// virtual table standing in for it: agents/cli/runner_game.h), as
// ros2_control's controllers run on mock and real hardware alike. The
// actions see only the world model, fed from what the robot senses.
#pragma once

#include <cstdint>

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

// the ball as the referee sees it: the simulator's truth where there is
// one, else the robot's own estimate (world frame)
struct FieldBall {
  Vec2 position;
  double height = 0;  // m above the surface (0 where unknown)
  Vec2 velocity;      // m/s
};

class GameField {
 public:
  virtual ~GameField() = default;

  // a new trial for `rod`: every other rod (and every opponent rod) turned
  // up out of the ball's way, the ball off the field until the trial puts it
  // there; `seed` makes the simulated table's trial repeatable
  virtual void reset(std::uint64_t seed, RodRole rod) = 0;
  // the ball rolling (or at rest) at p with velocity v (world frame); the
  // real table asks the operator and waits until the camera sees it so
  virtual void roll_ball(Vec2 p, Vec2 v) = 0;
  // `rod` at slide 0 with its figures at `angle` (rad) before the trial
  virtual void place_rod(RodRole rod, double angle) = 0;
  // one control cycle: observe, update the world model, let `action` (if
  // any) write its rod's command, send the commands; the action's status
  virtual ActionStatus cycle(AtomicAction* action) = 0;

  virtual const WorldModel& world() const = 0;
  virtual RodCommands& commands() = 0;
  virtual const ActionConfig& actions() const = 0;
  virtual const TableConfig& table() const = 0;
  virtual RodRole rod() const = 0;          // the rod of the trial (reset())
  virtual double period() const = 0;        // s, one cycle
  virtual double trial_time() const = 0;    // s since the last reset()

  // the referee: the ball, a goal since the trial began, the ball out of play
  virtual FieldBall ball() const = 0;
  virtual bool goal() const = 0;
  virtual bool ball_out_of_play() const = 0;
  // the games end early (the run was stopped): trials not yet begun are not played
  virtual bool stopped() const { return false; }

  // the opponent rod nearest to `rod` that is at least `min_distance` ahead
  // of it releases a rolling ball towards target_y on the rod (world frame)
  void pass(double speed, double target_y, double min_distance, double release_offset);
};

}  // namespace kicker
