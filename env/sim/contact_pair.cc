#include "kicker/env/sim/contact_pair.h"

#include <mujoco/mujoco.h>

#include <algorithm>

namespace kicker {

static_assert(mjNREF == 2 && mjNIMP == 5);

ContactPair ContactPair::read(const mjModel* m, int p) {
  ContactPair q;
  q.dim = m->pair_dim[p];
  q.geom1 = m->pair_geom1[p];
  q.geom2 = m->pair_geom2[p];
  q.signature = m->pair_signature[p];
  std::copy_n(m->pair_friction + 5 * p, 5, q.friction.begin());
  std::copy_n(m->pair_solref + mjNREF * p, mjNREF, q.solref.begin());
  std::copy_n(m->pair_solimp + mjNIMP * p, mjNIMP, q.solimp.begin());
  q.margin = m->pair_margin[p];
  q.gap = m->pair_gap[p];
  return q;
}

void ContactPair::write(mjModel* m, int n) const {
  m->pair_dim[n] = dim;
  m->pair_geom1[n] = geom1;
  m->pair_geom2[n] = geom2;
  m->pair_signature[n] = signature;
  std::copy(friction.begin(), friction.end(), m->pair_friction + 5 * n);
  std::copy(solref.begin(), solref.end(), m->pair_solref + mjNREF * n);
  std::copy(solimp.begin(), solimp.end(), m->pair_solimp + mjNIMP * n);
  m->pair_margin[n] = margin;
  m->pair_gap[n] = gap;
}

}  // namespace kicker
