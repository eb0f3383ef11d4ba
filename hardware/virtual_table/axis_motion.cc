#include "kicker/hardware/virtual_table/axis_motion.h"

#include <algorithm>
#include <cmath>

namespace kicker {

double si_from_counts(const AxisConfig& a, double counts) {
  return (counts - a.offset_counts) / (a.direction * a.counts_per_unit);
}

double counts_from_si(const AxisConfig& a, double si) { return a.offset_counts + a.direction * a.counts_per_unit * si; }

AxisMotion AxisFollower::next(const FakeCia402Drive& drive, const AxisConfig& a, const AxisActual& actual,
                              double period, double table_accel) {
  using cia402::State;
  AxisMotion m;
  m.force = drive.max_current() * a.force_per_amp;
  const double scale = a.counts_per_unit;
  const double vmax = drive.speed_limit() / scale;
  const double amax = std::min(drive.accel_limit() / scale, table_accel);
  const State s = drive.state();

  if (s == State::QuickStopActive) {
    const double dec = std::min(drive.quick_stop_deceleration() / scale, table_accel);
    if (!stopping) {
      stopping = true;
      stop_target = actual.position + actual.velocity * std::abs(actual.velocity) / (2 * dec);
    }
    following = false;
    m.target = stop_target;
    m.speed = std::min(vmax, std::abs(actual.velocity));
    m.accel = dec;
    return m;
  }
  stopping = false;

  if (s != State::OperationEnabled || !drive.power_stage_on()) {  // disabled, or no voltage (emergency stop)
    following = false;
    m.target = actual.position;  // the motor holds
    m.speed = std::min(vmax, std::abs(actual.velocity));
    m.accel = amax;
    return m;
  }

  const double target_counts = drive.target();
  m.target = si_from_counts(a, target_counts);
  m.accel = amax;
  if (drive.profile_position()) {
    following = false;
    m.speed = vmax;
    return m;
  }
  // csp: linear interpolation from the previous setpoint at v = Δ/T
  if (!following) {
    last_setpoint = counts_from_si(a, actual.position);
    last_speed = 0;
  }
  following = true;
  const double from = si_from_counts(a, last_setpoint);
  const double v = (m.target - from) / period;
  // the rod behind the previous setpoint (in the direction of travel) makes
  // the lag up while the setpoints accelerate or cruise; while they
  // decelerate it must not, or it would overshoot the end
  const double dir = v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
  const double lag = std::max(0.0, (from - actual.position) * dir);
  const bool slowing = std::abs(v) < last_speed - 1e-9;
  if (v == 0) m.speed = std::abs(m.target - actual.position) / period;  // at rest: the last bit
  else m.speed = std::abs(v) + (slowing ? 0.0 : lag / period);
  m.speed = std::min(vmax, m.speed);
  m.target += v * std::abs(v) / (2 * amax);
  last_setpoint = target_counts;
  last_speed = std::abs(v);
  return m;
}

}  // namespace kicker
