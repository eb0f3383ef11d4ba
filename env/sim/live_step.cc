#include "kicker/env/sim/live_step.h"

#include <mujoco/mujoco.h>

namespace kicker {

namespace {

// some value is what mju_isBad calls bad (NaN or beyond ±mjMAXVAL): only
// then can mj_checkPos, mj_checkVel or mj_checkAcc do anything but scan
bool any_bad(const mjtNum* x, int n) {
  bool bad = false;
  for (int i = 0; i < n; ++i) bad |= !(x[i] >= -mjMAXVAL && x[i] <= mjMAXVAL);
  return bad;
}

// a geom's or site's world pose from its body's, as mj_kinematics computes it
void pose_geom(const mjModel* m, mjData* d, int g) {
  mj_local2Global(d, d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_pos + 3 * g, m->geom_quat + 4 * g,
                  m->geom_bodyid[g], m->geom_sameframe[g]);
}

void pose_site(const mjModel* m, mjData* d, int i) {
  mj_local2Global(d, d->site_xpos + 3 * i, d->site_xmat + 9 * i, m->site_pos + 3 * i, m->site_quat + 4 * i,
                  m->site_bodyid[i], m->site_sameframe[i]);
}

}  // namespace

// the sequence below is MuJoCo 2.2.2's (engine_forward.c); another version
// may order or add stages differently
static_assert(mjVERSION_HEADER == 222, "check live_step against this MuJoCo's mj_step");

void live_step(mjModel* m, mjData* d, std::span<const int> geoms, std::span<const int> sites) {
  // MuJoCo 2.2.2's mj_step and mj_fwdPosition, in their order, with
  // mj_kinematics posing the bodies only (ngeom and nsite 0 for the call)
  // and mj_camlight left out
  const bool timed = mjcb_time != nullptr;
  const mjtNum t0 = timed ? mjcb_time() : 0;
  // MuJoCo's checks (warning and reset on a bad value) run only where they
  // would find one: their scans call mju_isBad per value
  if (any_bad(d->qpos, m->nq)) mj_checkPos(m, d);
  if (any_bad(d->qvel, m->nv)) mj_checkVel(m, d);
  const int ngeom = m->ngeom, nsite = m->nsite;
  m->ngeom = 0, m->nsite = 0;
  mj_kinematics(m, d);
  m->ngeom = ngeom, m->nsite = nsite;
  for (int g : geoms) pose_geom(m, d, g);
  for (int i : sites) pose_site(m, d, i);
  mj_comPos(m, d);
  mj_tendon(m, d);
  const mjtNum t1 = timed ? mjcb_time() : 0;
  mj_crb(m, d);
  mj_factorM(m, d);
  const mjtNum t2 = timed ? mjcb_time() : 0;
  mj_collision(m, d);
  const mjtNum t3 = timed ? mjcb_time() : 0;
  mj_makeConstraint(m, d);
  mj_transmission(m, d);
  const mjtNum t4 = timed ? mjcb_time() : 0;
  mj_projectConstraint(m, d);
  const mjtNum t5 = timed ? mjcb_time() : 0;
  mj_sensorPos(m, d);
  if (m->opt.enableflags & mjENBL_ENERGY) mj_energyPos(m, d);
  mj_forwardSkip(m, d, mjSTAGE_POS, 0);  // velocity onwards, as mj_forward
  if (any_bad(d->qacc, m->nv)) mj_checkAcc(m, d);
  if (m->opt.enableflags & mjENBL_FWDINV) mj_compareFwdInv(m, d);
  mj_Euler(m, d);  // the caller checks that the model's integrator is Euler
  if (timed) {
    const mjtNum t6 = mjcb_time();
    auto add = [&](int timer, mjtNum a, mjtNum b) {
      d->timer[timer].duration += b - a;
      ++d->timer[timer].number;
    };
    add(mjTIMER_POS_KINEMATICS, t0, t1), add(mjTIMER_POS_INERTIA, t1, t2), add(mjTIMER_POS_COLLISION, t2, t3);
    add(mjTIMER_POS_MAKE, t3, t4), add(mjTIMER_POS_PROJECT, t4, t5), add(mjTIMER_POSITION, t0, t5);
    add(mjTIMER_STEP, t0, t6);
  }
}

}  // namespace kicker
