// StepSchedule: how finely SimTable steps the next slot of a control cycle.
//
// A figure's toe swings at up to 7–8 m/s. Stepped at 2 ms, its contact with
// the ball is found up to 16 mm late, in the follow-through, and pushes the
// ball from below; about 0.5 ms (0.25 ms above 8 m/s) is needed. Paying for
// that everywhere would cost 4–8× the physics, so each slot (the model's
// coarse timestep) is split only when a contact can happen in it:
//
//   for each figure: a conservative bound on the distance between the ball
//   and the figure (its leg and foot lie within width/2 of the segment from
//   top_offset to the foot centre), against what the two can close in one
//   slot: the ball's speed plus the fastest point of the figure, its rod's
//   slide and turn speeds raised by the largest acceleration the drive's
//   force/torque limit allows in a slot; the same for the ball and the walls
//   and field. Where a contact is possible, the slot is halved until no step
//   lets the two close more than max_approach, down to min_timestep.
//
// The same bound tells which rods' figures can touch the ball in the slot at
// all: SimTable tests only those rods' contact pairs (with a 22-figure
// table, most slots need one or two rods' pairs of the eight).
//
// Exact where it matters: when no contact is possible, a coarse step
// integrates the ball and the rods as a fine one would, up to integration
// error of free motion. Contacts already in touch (a pinned ball) are
// stepped by their relative speed, which is small. The schedule is a pure
// function of the state, so save()/restore() stays bit for bit.
#pragma once

#include <array>
#include <cstdint>

#include "kicker/env/world/table_config.h"

namespace kicker {

// one rod axis as the schedule sees it (world frame: slide along the team's
// +y, angle positive towards the team's forward)
struct AxisKinematics {
  double slide = 0, slide_velocity = 0;
  double angle = 0, angle_velocity = 0;
  double force_limit = 0, torque_limit = 0;  // what the drive may apply now
};

class StepSchedule {
 public:
  explicit StepSchedule(const TableConfig& table);

  struct Slot {
    int steps = 1;           // equal steps the slot takes: a power of two
    std::uint32_t rods = 0;  // bit k: rod k's figures can touch the ball in the slot
  };
  // how to step the next slot (table.physics.timestep); axes are robot rods
  // 0–3 then opponent rods 0–3 (RodRole order). The fine and coarse
  // schedules step every slot alike and test every rod.
  Slot plan(const std::array<double, 3>& ball_position, const std::array<double, 3>& ball_velocity,
            const std::array<AxisKinematics, 2 * kRodsPerTeam>& axes) const;
  // plan(...).steps
  int steps(const std::array<double, 3>& ball_position, const std::array<double, 3>& ball_velocity,
            const std::array<AxisKinematics, 2 * kRodsPerTeam>& axes) const {
    return plan(ball_position, ball_velocity, axes).steps;
  }
  static constexpr std::uint32_t kAllRods = (1u << (2 * kRodsPerTeam)) - 1;

  int max_steps() const { return max_steps_; }

 private:
  // steps needed for a gap closing at up to `speed` within the slot (0:
  // the gap cannot close in the slot)
  int steps_for(double gap, double speed) const;

  const TableConfig& table_;
  double slot_ = 0;
  int max_steps_ = 1;
  struct Rod {
    double x = 0, mirror = 1;           // axis x (world), +1 robot / −1 opponent
    double inv_mass = 0, inv_inertia = 0;  // slide mass and hinge inertia, armature included
    double gravity_accel = 0;           // largest angular acceleration gravity gives the figures
    RodRole role = RodRole::Goalkeeper;
  };
  std::array<Rod, 2 * kRodsPerTeam> rods_{};
};

}  // namespace kicker
