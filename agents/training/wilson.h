// The Wilson score interval of a share (successes of n trials): the 95 %
// interval the learning experiments report beside every success rate and
// goal share (kicker smallgame, kicker players). Unlike the normal
// approximation it stays inside [0, 1] and is honest for 0 or n successes.
#pragma once

namespace kicker {

struct Interval {
  double lo = 0, hi = 1;
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool overlaps(const Interval& o) const { return lo <= o.hi && o.lo <= hi; }
};

// z: the normal quantile (1.96: 95 %); n == 0 gives [0, 1]
Interval wilson_interval(double successes, double n, double z = 1.959964);

}  // namespace kicker
