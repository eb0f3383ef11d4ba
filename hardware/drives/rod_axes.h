// The robot's rods as drive axes: the four RodCommands of a cycle become the
// eight AxisSetpoints of the DriveMaster (slide: m, m/s, m/s², N; turn: rad,
// rad/s, rad/s², N·m), and the eight axes' feedback becomes the RodStates of
// an Observation. Index order: axis_index(rod, kind).
#pragma once

#include <array>

#include "kicker/env/world/observation.h"
#include "kicker/env/world/rod_command.h"
#include "kicker/hardware/drives/drive_master.h"

namespace kicker {

using AxisSetpoints = std::array<AxisSetpoint, kAxes>;

AxisSetpoints axis_setpoints(const RodCommands& commands);
RodStates rod_states(const DriveMaster& master);
// the same, each position extrapolated from its TPDO's arrival to `now` with
// the reported velocity (at most `max_age` s): the feedback answers the
// previous cycle's SYNC, one period old when the loop reads it
RodStates rod_states_at(const DriveMaster& master, double now, double max_age);
// true when every axis is AxisHealth::Ok
bool all_axes_ok(const DriveMaster& master);

}  // namespace kicker
