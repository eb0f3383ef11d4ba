// Gymnasium-style spaces: Box (continuous, with per-element bounds) and
// Discrete (n actions). Infinite bounds are allowed, as in Gymnasium.
#pragma once

#include <cstdint>
#include <vector>

namespace kicker {

struct Box {
  std::vector<double> low, high;
  std::vector<int> shape;  // {n} for a flat vector
  bool contains(const std::vector<double>& x) const {
    if (x.size() != low.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!(x[i] >= low[i] && x[i] <= high[i])) return false;
    return true;
  }
};

struct Discrete {
  std::int64_t n = 0;
  bool contains(std::int64_t a) const { return a >= 0 && a < n; }
};

}  // namespace kicker
