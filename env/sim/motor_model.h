// The drive of one rod axis (SPEC §1, "motor limits"): a trapezoidal
// reference profile that moves towards the commanded target within the
// speed and acceleration limits, tracked by the PD servo of the MJCF
// actuator, whose output is clipped to the commanded force/torque limit
// (the thesis's "peak motor current").
#pragma once

namespace kicker {

// reference position and velocity of one axis
struct TrapezoidProfile {
  double position = 0;
  double velocity = 0;
  // advance by dt towards target with |v| ≤ vmax and |a| ≤ amax
  void step(double target, double vmax, double amax, double dt);
};

// the actuator control that makes a PD servo (force = kp·ctrl − kp·q − kv·qd)
// follow the profile with velocity feed-forward, clipped so that
// |force| ≤ force_limit at the current joint state (q, qd), and so that it
// only brakes an axis already at speed_limit (the motor's top speed, a
// drive's "max motor speed"): a reference left far from a torque-limited
// rod is caught up with at that speed, not at whatever full torque reaches
double servo_control(const TrapezoidProfile& ref, double kp, double kv, double q, double qd,
                     double force_limit, double speed_limit);

}  // namespace kicker
