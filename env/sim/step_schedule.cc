#include "kicker/env/sim/step_schedule.h"

#include <algorithm>
#include <cmath>

#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

StepSchedule::StepSchedule(const TableConfig& t) : table_(t), slot_(t.physics.timestep) {
  switch (t.physics.schedule) {
    case TableConfig::Schedule::Coarse: max_steps_ = 1; break;
    case TableConfig::Schedule::Adaptive:
    case TableConfig::Schedule::Fine:
      max_steps_ = static_cast<int>(std::lround(t.physics.timestep / t.physics.min_timestep));
      break;
  }
  for (Team team : {Team::Robot, Team::Opponent}) {
    for (int i = 0; i < kRodsPerTeam; ++i) {
      const RodRole role = static_cast<RodRole>(i);
      Rod& r = rods_[static_cast<int>(team) * kRodsPerTeam + i];
      r.role = role;
      r.x = rod_x(t, team, role);
      r.mirror = team == Team::Robot ? 1.0 : -1.0;
      const RodInertial in = rod_inertial(t, role);
      r.inv_mass = 1.0 / (in.mass + t.servo.slide_armature);
      r.inv_inertia = 1.0 / hinge_inertia(t, role);
      r.gravity_accel = t.physics.gravity * in.mass * std::abs(in.com_z) * r.inv_inertia;
    }
  }
}

int StepSchedule::steps_for(double gap, double speed) const {
  const TableConfig::Physics& p = table_.physics;
  if (gap > speed * slot_ + p.margin) return 0;
  int n = 1;
  while (n < max_steps_ && speed * slot_ / n > p.max_approach) n *= 2;
  return n;
}

StepSchedule::Slot StepSchedule::plan(const std::array<double, 3>& b, const std::array<double, 3>& v,
                                      const std::array<AxisKinematics, 2 * kRodsPerTeam>& axes) const {
  const TableConfig& t = table_;
  if (t.physics.schedule == TableConfig::Schedule::Coarse) return {1, kAllRods};
  if (t.physics.schedule == TableConfig::Schedule::Fine) return {max_steps_, kAllRods};
  Slot slot;
  const double r = t.ball.radius;
  const double g = t.physics.gravity;
  const double ball_speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + g * slot_;
  int& n = slot.steps;

  // walls, goals and field: only the ball moves
  {
    const double L = t.field.length / 2, W = t.field.width / 2;
    const double ax = std::abs(b[0]), ay = std::abs(b[1]);
    double gap = b[2] - r;  // the field
    if (ax <= L) {
      gap = std::min({gap, W - ay - r, L - ax - r});
    } else {  // inside a goal: its sides, its back and the mouth's posts
      gap = std::min({gap, t.field.goal_width / 2 - ay - r, L + t.field.goal_depth - ax - r, ax - L - r});
    }
    n = std::max(n, steps_for(gap, ball_speed));
  }

  // figures: within width/2 of the segment from top_offset to the foot
  // centre along the leg direction (m sin θ, −cos θ) in the x–z plane
  const double s0 = t.figure.top_offset, s1 = t.foot_centre(), rho = 0.5 * t.figure.width;
  const double reach = s1 + rho;
  const double qz = b[2] - t.rod.axis_height;
  for (std::size_t k = 0; k < rods_.size(); ++k) {
    const Rod& rod = rods_[k];
    const AxisKinematics& a = axes[k];
    const double slide_speed = std::abs(a.slide_velocity) + a.force_limit * rod.inv_mass * slot_;
    const double turn_speed =
        std::abs(a.angle_velocity) + (a.torque_limit * rod.inv_inertia + rod.gravity_accel) * slot_;
    const double speed = ball_speed + slide_speed + turn_speed * reach;
    const double qx = b[0] - rod.x;
    // no figure of this rod can be near: skip its figures
    if (std::abs(qx) - reach - r > speed * slot_ + t.physics.margin) continue;
    const double dx = rod.mirror * std::sin(a.angle), dz = -std::cos(a.angle);
    const double s = std::clamp(qx * dx + qz * dz, s0, s1);
    const double ex = qx - s * dx, ez = qz - s * dz;
    const double e2 = ex * ex + ez * ez;
    const RodTypeConfig& rt = t.rod_type(rod.role);
    for (int f = 0; f < rt.figures; ++f) {
      const double dy = b[1] - rod.mirror * figure_y(t, rod.role, f, a.slide);
      const double gap = std::sqrt(dy * dy + e2) - r - rho;
      const int m = steps_for(gap, speed);
      if (m > 0) slot.rods |= 1u << k;
      n = std::max(n, m);
    }
  }
  return slot;
}

}  // namespace kicker
