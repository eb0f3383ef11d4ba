// Confidence intervals for the figures of an evaluation: a goal share
// (goals for out of all goals: a binomial proportion, Wilson's score
// interval) and a rate (goals per simulated hour: a Poisson count over an
// exposure, Byar's approximation). Both are closed forms accurate at the
// few dozen goals of an evaluation, where the normal approximation is
// not (kicker curve, kicker smallgame, kicker players); written here because no Debian-packaged statistics library the
// project already uses provides them (Eigen, OpenCV and Ceres do not).
#pragma once

#include <cstdint>

namespace kicker {

struct Interval {
  double lo = 0, hi = 0;
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool overlaps(const Interval& o) const { return lo <= o.hi && o.lo <= hi; }
};

inline constexpr double kZ95 = 1.959963984540054;  // the normal quantile of a two-sided 95 % interval

// k successes in n trials; n = 0 gives [0, 1]
Interval wilson_interval(std::int64_t k, std::int64_t n, double z = kZ95);
// k events over `exposure` (hours): the interval of k / exposure; an
// exposure ≤ 0 gives [0, 0]
Interval poisson_rate_interval(std::int64_t k, double exposure, double z = kZ95);

}  // namespace kicker
