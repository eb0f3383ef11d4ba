#include "kicker/agents/training/intervals.h"

#include <algorithm>
#include <cmath>

namespace kicker {

Interval wilson_interval(std::int64_t k, std::int64_t n, double z) {
  if (n <= 0) return {0, 1};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval poisson_rate_interval(std::int64_t k, double exposure, double z) {
  if (!(exposure > 0)) return {0, 0};
  const double x = static_cast<double>(k);
  double lo = 0;
  if (k > 0) lo = x * std::pow(1 - 1 / (9 * x) - z / (3 * std::sqrt(x)), 3);
  const double x1 = x + 1;
  const double hi = x1 * std::pow(1 - 1 / (9 * x1) + z / (3 * std::sqrt(x1)), 3);
  return {std::max(0.0, lo) / exposure, hi / exposure};
}

}  // namespace kicker
