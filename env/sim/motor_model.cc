#include "kicker/env/sim/motor_model.h"

#include <algorithm>
#include <cmath>

namespace kicker {

void TrapezoidProfile::step(double target, double vmax, double amax, double dt) {
  double e = target - position;
  double dv_max = amax * dt;
  // arrived: close enough to stop within one step
  if (std::abs(e) <= 0.5 * dv_max * dt && std::abs(velocity) <= dv_max) {
    position = target;
    velocity = 0;
    return;
  }
  // fastest velocity from which the target can still be reached by braking
  // at amax (the velocity computed for the middle of the step), capped at vmax
  double brake = std::sqrt(std::max(0.0, 2 * amax * std::abs(e) + 0.25 * dv_max * dv_max)) - 0.5 * dv_max;
  double v_des = std::copysign(std::min(vmax, brake), e);
  const double v_before = velocity;
  velocity += std::clamp(v_des - velocity, -dv_max, dv_max);
  double next = position + velocity * dt;
  // do not step across the target when we can stop there within one step
  if ((target - next) * e < 0 && std::abs(v_before) <= dv_max) {
    position = target;
    velocity = 0;
    return;
  }
  position = next;
}

double servo_control(const TrapezoidProfile& ref, double kp, double kv, double q, double qd,
                     double force_limit, double speed_limit) {
  double ctrl = ref.position + (kv / kp) * ref.velocity;
  // force = kp (ctrl − q) − kv qd; keep it within ±force_limit
  double bias = kp * q + kv * qd;
  double lo = (bias - force_limit) / kp, hi = (bias + force_limit) / kp;
  // at top speed the force may only brake (ctrl = bias / kp is no force)
  if (qd >= speed_limit) hi = bias / kp;
  if (qd <= -speed_limit) lo = bias / kp;
  return std::clamp(ctrl, lo, hi);
}

}  // namespace kicker
