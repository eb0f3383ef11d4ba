// ContactPair: one of a model's contact pairs as mjModel holds it, read at
// one index of the pair arrays and written at another. SimTable and
// NearPairs choose the pairs MuJoCo tests in a step by rewriting the
// model's pair arrays (and npair) with a subset of its pairs, in order.
#pragma once

#include <array>

struct mjModel_;

namespace kicker {

struct ContactPair {
  int dim = 0, geom1 = 0, geom2 = 0, signature = 0;
  std::array<double, 5> friction{};
  std::array<double, 2> solref{};
  std::array<double, 5> solimp{};
  double margin = 0, gap = 0;

  // the model's pair p
  static ContactPair read(const mjModel_* m, int p);
  // this pair as the model's pair n
  void write(mjModel_* m, int n) const;
};

}  // namespace kicker
