#include "kicker/hardware/drives/rod_axes.h"

#include <algorithm>

namespace kicker {

AxisSetpoints axis_setpoints(const RodCommands& commands) {
  AxisSetpoints out{};
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodCommand& c = commands[static_cast<std::size_t>(r)];
    const auto role = static_cast<RodRole>(r);
    out[static_cast<std::size_t>(axis_index(role, AxisKind::Slide))] = {c.slide, c.slide_speed, c.slide_accel,
                                                                         c.force_limit};
    out[static_cast<std::size_t>(axis_index(role, AxisKind::Turn))] = {c.angle, c.angle_speed, c.angle_accel,
                                                                        c.torque_limit};
  }
  return out;
}

RodStates rod_states(const DriveMaster& master) {
  RodStates out{};
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const auto role = static_cast<RodRole>(r);
    const AxisFeedback& s = master.axis(role, AxisKind::Slide).feedback();
    const AxisFeedback& t = master.axis(role, AxisKind::Turn).feedback();
    out[static_cast<std::size_t>(r)] = {s.position, t.position, s.velocity, t.velocity};
  }
  return out;
}

RodStates rod_states_at(const DriveMaster& master, double now, double max_age) {
  RodStates out = rod_states(master);
  const auto age = [&](const AxisFeedback& f) { return std::clamp(now - f.timestamp, 0.0, max_age); };
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const auto role = static_cast<RodRole>(r);
    const AxisFeedback& s = master.axis(role, AxisKind::Slide).feedback();
    const AxisFeedback& t = master.axis(role, AxisKind::Turn).feedback();
    RodState& o = out[static_cast<std::size_t>(r)];
    o.slide += s.velocity * age(s);
    o.angle += t.velocity * age(t);
  }
  return out;
}

bool all_axes_ok(const DriveMaster& master) {
  for (int i = 0; i < kAxes; ++i)
    if (master.axis(i).health() != AxisHealth::Ok) return false;
  return true;
}

}  // namespace kicker
