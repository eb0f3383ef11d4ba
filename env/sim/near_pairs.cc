#include "kicker/env/sim/near_pairs.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace kicker {

NearPairs::NearPairs(const mjModel* m, const mjData* d, int ball_geom, double slack)
    : radius_(m->geom_size[3 * ball_geom]),
      // a sphere off its body's origin: its centre within that distance
      slack_(slack + mju_norm3(m->geom_pos + 3 * ball_geom)) {
  for (int p = 0; p < m->npair; ++p) {
    Pair q;
    q.pair = ContactPair::read(m, p);
    const int g1 = q.pair.geom1, g2 = q.pair.geom2;
    const int other = g1 == ball_geom ? g2 : g2 == ball_geom ? g1 : -1;
    if (other >= 0 && m->geom_bodyid[other] == 0 &&
        (m->geom_type[other] == mjGEOM_PLANE || m->geom_type[other] == mjGEOM_BOX)) {
      q.measured = true;
      q.type = m->geom_type[other];
      std::copy_n(d->geom_xpos + 3 * other, 3, q.pos.begin());
      std::copy_n(d->geom_xmat + 9 * other, 9, q.mat.begin());
      std::copy_n(m->geom_size + 3 * other, 3, q.size.begin());
    }
    pairs_.push_back(q);
  }
  use_.assign(pairs_.size(), 0);
}

bool NearPairs::near(const Pair& p, const double c[3]) const {
  if (!p.measured) return true;
  const double r[3] = {c[0] - p.pos[0], c[1] - p.pos[1], c[2] - p.pos[2]};
  // the centre in the geom's frame (the columns of mat are its axes)
  double local[3];
  for (int i = 0; i < 3; ++i) local[i] = r[0] * p.mat[i] + r[1] * p.mat[3 + i] + r[2] * p.mat[6 + i];
  double distance;  // from the centre to the geom's surface (negative: inside a plane's half space)
  if (p.type == mjGEOM_PLANE) {
    distance = local[2];  // a plane is unbounded: its normal is its z axis
  } else {
    double outside = 0;
    for (int i = 0; i < 3; ++i) {
      const double e = std::max(std::abs(local[i]) - p.size[i], 0.0);
      outside += e * e;
    }
    distance = std::sqrt(outside);
  }
  return distance - radius_ < p.pair.margin + slack_;
}

void NearPairs::write(mjModel* m) const {
  int n = 0;
  for (std::size_t i = 0; i < pairs_.size(); ++i)
    if (use_[i]) pairs_[i].pair.write(m, n++);
  m->npair = n;
}

void NearPairs::select(mjModel* m, const double centre[3]) {
  bool changed = in_use_count_ < 0;
  int count = 0;
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const char use = near(pairs_[i], centre) ? 1 : 0;
    changed |= use != use_[i];
    use_[i] = use;
    count += use;
  }
  in_use_count_ = count;
  if (changed) write(m);
}

}  // namespace kicker
