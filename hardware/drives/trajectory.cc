#include "kicker/hardware/drives/trajectory.h"

#include <algorithm>
#include <cmath>

namespace kicker {

MotionState trapezoid_step(MotionState s, double target, double max_speed, double max_accel, double dt) {
  if (!(dt > 0)) return s;
  if (!(max_accel > 0) || !(max_speed > 0)) return {s.position + s.velocity * dt, s.velocity};
  const double d = target - s.position;
  const double dv_max = max_accel * dt;
  // close enough to arrive and stop within this step
  if (std::abs(s.velocity) <= dv_max && std::abs(d) <= std::min(dv_max, max_speed) * dt) return {target, 0.0};
  // the fastest speed from which stepping at −max_accel per step still stops
  // at the target: v = a·dt·k after a distance a·dt²·k(k+1)/2
  double braking = max_speed;
  if (std::isfinite(max_accel)) {
    const double k = -0.5 + std::sqrt(0.25 + 2.0 * std::abs(d) / (max_accel * dt * dt));
    braking = max_accel * dt * k;
  }
  const double wanted = (d >= 0 ? 1.0 : -1.0) * std::min({max_speed, braking, std::abs(d) / dt});
  const double v = s.velocity + std::clamp(wanted - s.velocity, -dv_max, dv_max);
  // the last step of a move: a speed that would carry past the target but
  // could stop within one step lands on it (its change of speed exceeds
  // max_accel·dt by at most 1/8)
  if (std::abs(v) * dt > std::abs(d) && v * d > 0 && std::abs(v) <= dv_max) return {target, d / dt};
  return {s.position + v * dt, v};
}

}  // namespace kicker
