// The reactive actions of KiRo and StarKick (thesis Fig. 2.6, §3.1):
// DefaultAction, Block (BlockBall) and BlockAtPos, Clear (ClearBall) and
// ClearAtPos, SoftBlock, and DoNothing.
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"

namespace kicker {

// figures hanging down, rod centred; done once there
class DefaultAction final : public AtomicAction {
 public:
  DefaultAction(RodRole rod, const ActionConfig& config) : AtomicAction(rod), config_(config.for_rod(rod)) {}
  const char* name() const override { return "DefaultAction"; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
};

// BlockBall: a hanging figure in the ball's way, at the y where the ball
// will cross the rod (or at the ball's y when it is not coming); with a
// torque limit it is SoftBlock: a ball bounced off it is slowed down
class Block final : public AtomicAction {
 public:
  Block(RodRole rod, const ActionConfig& config, bool soft = false)
      : AtomicAction(rod), config_(config.for_rod(rod)), soft_(soft) {}
  const char* name() const override { return soft_ ? "SoftBlock" : "Block"; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  bool soft_;
};

// a hanging figure at a given y (m, team frame)
class BlockAtPos final : public AtomicAction {
 public:
  BlockAtPos(RodRole rod, const ActionConfig& config, double y)
      : AtomicAction(rod), config_(config.for_rod(rod)), y_(y) {}
  const char* name() const override { return "BlockAtPos"; }
  void set_position(double y) { y_ = y; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  double y_;
};

// ClearBall: figures turned up so the ball passes under the rod
class Clear final : public AtomicAction {
 public:
  Clear(RodRole rod, const ActionConfig& config) : AtomicAction(rod), config_(config.for_rod(rod)) {}
  const char* name() const override { return "Clear"; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
};

// ClearAtPos: figures hanging, the rod slid so that y lies midway between
// two figures (or beyond the outermost): a ball rolling along that line
// passes from behind without touching
class ClearAtPos final : public AtomicAction {
 public:
  ClearAtPos(RodRole rod, const ActionConfig& config, double y)
      : AtomicAction(rod), config_(config.for_rod(rod)), y_(y) {}
  const char* name() const override { return "ClearAtPos"; }
  void set_position(double y) { y_ = y; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  double y_;
};

// keep the rod's last command: callers keep their RodCommands from cycle to
// cycle, so the rod stays where it was sent
class DoNothing final : public AtomicAction {
 public:
  explicit DoNothing(RodRole rod) : AtomicAction(rod) {}
  const char* name() const override { return "DoNothing"; }
  ActionStatus tick(const WorldModel&, RodCommands&) override;
};

// where a ball will cross the rod's axis: its y when it arrives within
// `horizon` seconds, else its y now (team frame)
double block_y(const WorldModel& world, RodRole rod, double horizon);

}  // namespace kicker
