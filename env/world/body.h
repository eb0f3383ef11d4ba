// Body: the one interface between the robot's software and a table, real or
// simulated (ros2_control's read()/write()). read() returns the latest
// observation; write() hands over the four rod commands of this cycle.
// The simulator advances its world by one control period inside write();
// the hardware runner's loop keeps the period with a clock instead.
#pragma once

#include "kicker/env/world/observation.h"
#include "kicker/env/world/rod_command.h"

namespace kicker {

class Body {
 public:
  virtual ~Body() = default;
  virtual Observation read() = 0;
  virtual void write(const RodCommands& commands) = 0;
  virtual double time() const = 0;  // s
};

}  // namespace kicker
