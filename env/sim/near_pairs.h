// NearPairs: of a model's contact pairs between the ball and the world's
// fixed geoms (field, border, walls, goals), only those near the ball are
// handed to MuJoCo each step. With collision="predefined" MuJoCo tests
// every listed pair in every step and makes a contact only where the
// pair's distance at the start of the step is below its margin, so leaving
// out a pair whose geom is farther than that from the ball changes
// nothing: the contacts, in the same order, and so the step are bit for
// bit those of all pairs (tests/sim/near_pairs_test.cc). Pairs of other
// geoms (the figures') and world geoms of a shape it does not measure are
// always kept.
//
// Written by hand because MuJoCo 2.2.2 has no per-step choice of pairs and
// its broadphase (collision="all") costs more than testing these pairs: in
// the ball's world a free step tests some twenty of them, of which one to
// three can touch the ball.
#pragma once

#include <array>
#include <vector>

#include "kicker/env/sim/contact_pair.h"

struct mjModel_;
struct mjData_;

namespace kicker {

class NearPairs {
 public:
  // `m`'s pairs as they are now, and the poses of its world geoms in `d`
  // (after mj_forward); `ball_geom` the ball's sphere, centred on its body;
  // `slack` (m) added to every pair's margin
  NearPairs(const mjModel_* m, const mjData_* d, int ball_geom, double slack);

  // writes into `m`'s pair arrays (and npair) the pairs that can touch a
  // ball centred at `centre`, in their order (only when they change)
  void select(mjModel_* m, const double centre[3]);
  // how many pairs the last select() kept
  int in_use() const { return in_use_count_; }

 private:
  struct Pair {
    ContactPair pair;
    // the world geom's shape when the pair is the ball's with it (else
    // always kept): plane or box, its pose and half sizes
    bool measured = false;
    int type = 0;
    std::array<double, 3> pos{}, size{};
    std::array<double, 9> mat{};
  };
  // the pair can touch the ball: its geom closer than margin + slack
  bool near(const Pair& p, const double centre[3]) const;
  void write(mjModel_* m) const;

  std::vector<Pair> pairs_;
  std::vector<char> use_;  // pairs_[i] is in the model's arrays
  int in_use_count_ = -1;  // -1: nothing written yet
  double radius_ = 0, slack_ = 0;
};

}  // namespace kicker
