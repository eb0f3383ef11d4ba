#include "kicker/hardware/drives/axis_scaling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kicker {

namespace {
template <class T>
T saturate(double x) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (std::isnan(x)) return 0;
  return static_cast<T>(std::llround(std::clamp(x, lo, hi)));
}
}  // namespace

std::int32_t to_counts(const AxisConfig& a, double position) {
  return saturate<std::int32_t>(a.offset_counts + a.direction * a.counts_per_unit * position);
}

double from_counts(const AxisConfig& a, std::int32_t counts) {
  return (static_cast<double>(counts) - a.offset_counts) / (a.direction * a.counts_per_unit);
}

double velocity_from_counts(const AxisConfig& a, std::int32_t counts_per_s) {
  return static_cast<double>(counts_per_s) / (a.direction * a.counts_per_unit);
}

std::uint32_t speed_to_counts(const AxisConfig& a, double speed) {
  return saturate<std::uint32_t>(std::abs(speed) * a.counts_per_unit);
}

std::uint32_t accel_to_counts(const AxisConfig& a, double accel) {
  return saturate<std::uint32_t>(std::abs(accel) * a.counts_per_unit);
}

std::uint16_t current_limit_permille(const AxisConfig& a, double force_limit) {
  const double force = std::clamp(std::isnan(force_limit) ? 0.0 : force_limit, 0.0, a.max_force);
  return saturate<std::uint16_t>(force / a.force_per_amp / a.rated_current * 1000.0);
}

double force_from_permille(const AxisConfig& a, std::int16_t permille) {
  return a.direction * (permille / 1000.0) * a.rated_current * a.force_per_amp;
}

std::uint32_t rated_current_ma(const AxisConfig& a) { return saturate<std::uint32_t>(a.rated_current * 1000.0); }

}  // namespace kicker
