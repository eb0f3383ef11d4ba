// trapezoid_step: one step of a speed- and acceleration-limited motion
// towards a target (the trapezoidal reference of the simulator's drives).
// The drive master interpolates cyclic-synchronous setpoints with it, and
// FakeCia402Drive moves its motor with it. Infinite limits are allowed.
#pragma once

namespace kicker {

struct MotionState {
  double position = 0;
  double velocity = 0;
};

// advances `s` by dt towards `target`, never faster than max_speed, never
// changing speed by more than max_accel·dt (by up to 1/8 more in the step
// that lands on the target), and braking so as to stop at the target
// without overshoot
MotionState trapezoid_step(MotionState s, double target, double max_speed, double max_accel, double dt);

}  // namespace kicker
