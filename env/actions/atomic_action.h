// AtomicAction: one of the thesis's atomic actions (chapter 3) as a
// multi-cycle controller. Called once per 20 ms cycle with the world model,
// it writes the command of its own rod (slide and angle targets, speed and
// acceleration limits, force/torque limit) and says whether it is still
// running, done or failed. Action selection may interrupt it at any cycle
// (just stop calling tick, or call reset() to start it afresh).
//
// Actions never see the hardware or the simulator: the same controllers
// drive MuJoCo and the real table, and, mirrored, the scripted opponents.
#pragma once

#include "kicker/env/world/rod_command.h"
#include "kicker/env/world/world_model.h"

namespace kicker {

enum class ActionStatus { Running, Done, Failed };
const char* action_status_name(ActionStatus s);

class AtomicAction {
 public:
  explicit AtomicAction(RodRole rod) : rod_(rod) {}
  virtual ~AtomicAction() = default;

  virtual const char* name() const = 0;
  // start afresh (called when the action is (re)selected)
  virtual void reset() {}
  // one cycle: write commands[rod()] and report the status
  virtual ActionStatus tick(const WorldModel& world, RodCommands& commands) = 0;

  RodRole rod() const { return rod_; }

 private:
  RodRole rod_;
};

}  // namespace kicker
