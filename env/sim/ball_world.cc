#include "kicker/env/sim/ball_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "kicker/env/sim/live_step.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/sim/near_pairs.h"
#include "kicker/env/world/config_error.h"

namespace kicker {

namespace {

struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

bool same(const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i)
    if (std::abs(a[i] - b[i]) > 1e-12 * (1.0 + std::abs(a[i]))) return false;
  return true;
}

std::string name_of(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : std::to_string(id);
}

// the table model's geom of the same name as the ball world's `g`
int table_geom(const mjModel* ball, const mjModel* table, int g) {
  const char* n = mj_id2name(ball, mjOBJ_GEOM, g);
  return n ? mj_name2id(table, mjOBJ_GEOM, n) : -1;
}

// the model of MJCF text `xml`, compiled once per process: envs are built
// afresh every training round, and a compile costs what a thousand steps do
std::shared_ptr<const mjModel> compiled(const std::string& xml, const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const mjModel>> models;
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const mjModel>& model = models[xml];
  if (model) return model;
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "ball_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw ConfigError(file + ": cannot hold the ball world's model in memory");
  const int f = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[f], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  if (!m) {
    models.erase(xml);
    throw ConfigError(file + ": cannot build the ball world from the table config: " + error);
  }
  model.reset(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  return model;
}

}  // namespace

BallWorld::BallWorld(const TableConfig& t, const mjModel* table, const std::string& file, std::uint32_t rods,
                     bool with_ball)
    : rods_(rods) {
  const std::string xml = table_mjcf(t, with_ball ? MjcfPart::BallWorld : MjcfPart::RodWorld, rods);
  m_ = mj_copyModel(nullptr, compiled(xml, file).get());
  d_ = mj_makeData(m_);

  auto differs = [&](const std::string& what) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw ConfigError(file + ": " + what + " differs from configs/table.json's; regenerate it with `kicker mjcf`");
  };
  auto table_id = [&](mjtObj type, int id) {
    const char* n = mj_id2name(m_, type, id);
    return n ? mj_name2id(table, type, n) : -1;
  };
  if ((mj_name2id(m_, mjOBJ_JOINT, "ball") >= 0) != with_ball) differs("the ball");
  // every body of the world is the table's, of the same mass
  std::vector<char> in_world(static_cast<std::size_t>(table->nbody), 0);
  in_world[0] = 1;
  for (int b = 1; b < m_->nbody; ++b) {
    const int tb = table_id(mjOBJ_BODY, b);
    if (tb < 0 || table->body_parentid[tb] != 0 || m_->body_parentid[b] != 0 ||
        m_->body_mass[b] != table->body_mass[tb] || !same(m_->body_inertia + 3 * b, table->body_inertia + 3 * tb, 3) ||
        !same(m_->body_ipos + 3 * b, table->body_ipos + 3 * tb, 3) ||
        !same(m_->body_iquat + 4 * b, table->body_iquat + 4 * tb, 4) ||
        !same(m_->body_pos + 3 * b, table->body_pos + 3 * tb, 3) ||
        !same(m_->body_quat + 4 * b, table->body_quat + 4 * tb, 4))
      differs("body '" + name_of(m_, mjOBJ_BODY, b) + "'");
    in_world[static_cast<std::size_t>(tb)] = 1;
  }
  // its joints and their degrees of freedom
  for (int j = 0; j < m_->njnt; ++j) {
    const int tj = table_id(mjOBJ_JOINT, j);
    const int nq = m_->jnt_type[j] == mjJNT_FREE ? 7 : 1, nv = m_->jnt_type[j] == mjJNT_FREE ? 6 : 1;
    if (tj < 0 || m_->jnt_type[j] != table->jnt_type[tj] || m_->jnt_limited[j] != table->jnt_limited[tj] ||
        !same(m_->jnt_range + 2 * j, table->jnt_range + 2 * tj, 2) ||
        !same(m_->jnt_axis + 3 * j, table->jnt_axis + 3 * tj, 3) ||
        !same(m_->jnt_pos + 3 * j, table->jnt_pos + 3 * tj, 3) ||
        !same(m_->dof_damping + m_->jnt_dofadr[j], table->dof_damping + table->jnt_dofadr[tj], nv) ||
        !same(m_->dof_armature + m_->jnt_dofadr[j], table->dof_armature + table->jnt_dofadr[tj], nv) ||
        !same(m_->dof_frictionloss + m_->jnt_dofadr[j], table->dof_frictionloss + table->jnt_dofadr[tj], nv))
      differs("joint '" + name_of(m_, mjOBJ_JOINT, j) + "'");
    joints_.push_back({m_->jnt_qposadr[j], m_->jnt_dofadr[j], nq, nv, table->jnt_qposadr[tj], table->jnt_dofadr[tj]});
  }
  // its actuators
  for (int a = 0; a < m_->nu; ++a) {
    const int ta = table_id(mjOBJ_ACTUATOR, a);
    if (ta < 0 || m_->actuator_forcelimited[a] != table->actuator_forcelimited[ta] ||
        m_->actuator_ctrllimited[a] != table->actuator_ctrllimited[ta] ||
        m_->actuator_biastype[a] != table->actuator_biastype[ta] ||
        !same(m_->actuator_gainprm + mjNGAIN * a, table->actuator_gainprm + mjNGAIN * ta, mjNGAIN) ||
        !same(m_->actuator_biasprm + mjNBIAS * a, table->actuator_biasprm + mjNBIAS * ta, mjNBIAS) ||
        !same(m_->actuator_forcerange + 2 * a, table->actuator_forcerange + 2 * ta, 2) ||
        !same(m_->actuator_ctrlrange + 2 * a, table->actuator_ctrlrange + 2 * ta, 2))
      differs("actuator '" + name_of(m_, mjOBJ_ACTUATOR, a) + "'");
    table_actuator_.push_back(ta);
  }
  // every geom of the ball world is the table's, on the same body
  for (int g = 0; g < m_->ngeom; ++g) {
    const int tg = table_geom(m_, table, g);
    if (tg < 0) differs("geom '" + name_of(m_, mjOBJ_GEOM, g) + "'");
    const int b = m_->geom_bodyid[g], tb = table->geom_bodyid[tg];
    if ((b == 0) != (tb == 0) || (b != 0 && table_id(mjOBJ_BODY, b) != tb) ||
        m_->geom_type[g] != table->geom_type[tg] || !same(m_->geom_size + 3 * g, table->geom_size + 3 * tg, 3) ||
        !same(m_->geom_pos + 3 * g, table->geom_pos + 3 * tg, 3) ||
        !same(m_->geom_quat + 4 * g, table->geom_quat + 4 * tg, 4))
      differs("geom '" + name_of(m_, mjOBJ_GEOM, g) + "'");
  }
  if (m_->opt.integrator != mjINT_EULER) differs("the integrator");
  // the geoms that move (the world's stay where this first full position
  // stage leaves them)
  mj_forward(m_, d_);
  for (int g = 0; g < m_->ngeom; ++g)
    if (m_->geom_bodyid[g] != 0 && with_ball) moving_geoms_.push_back(g);  // a rod world tests no pair
  // its pairs are the table's pairs among its bodies
  int world_pairs = 0;
  for (int p = 0; p < table->npair; ++p)
    world_pairs += in_world[static_cast<std::size_t>(table->geom_bodyid[table->pair_geom1[p]])] &&
                   in_world[static_cast<std::size_t>(table->geom_bodyid[table->pair_geom2[p]])];
  if (world_pairs != m_->npair) differs("the ball's contact pairs");
  for (int p = 0; p < m_->npair; ++p) {
    const int g1 = table_geom(m_, table, m_->pair_geom1[p]), g2 = table_geom(m_, table, m_->pair_geom2[p]);
    int tp = -1;
    for (int q = 0; q < table->npair; ++q)
      if (table->pair_geom1[q] == g1 && table->pair_geom2[q] == g2) tp = q;
    const std::string pair = "the contact pair of '" + name_of(m_, mjOBJ_GEOM, m_->pair_geom1[p]) + "'";
    if (tp < 0 || m_->pair_dim[p] != table->pair_dim[tp] ||
        !same(m_->pair_friction + 5 * p, table->pair_friction + 5 * tp, 5) ||
        !same(m_->pair_solref + mjNREF * p, table->pair_solref + mjNREF * tp, mjNREF) ||
        !same(m_->pair_solimp + mjNIMP * p, table->pair_solimp + mjNIMP * tp, mjNIMP) ||
        m_->pair_margin[p] != table->pair_margin[tp] || m_->pair_gap[p] != table->pair_gap[tp])
      differs(pair);
  }
  // the physics options, but the Jacobian's layout
  const mjOption &a = m_->opt, &b = table->opt;
  if (a.timestep != b.timestep || a.impratio != b.impratio || a.tolerance != b.tolerance ||
      !same(a.gravity, b.gravity, 3) || !same(a.o_solref, b.o_solref, mjNREF) ||
      !same(a.o_solimp, b.o_solimp, mjNIMP) || a.o_margin != b.o_margin || a.integrator != b.integrator ||
      a.collision != b.collision || a.cone != b.cone || a.solver != b.solver || a.iterations != b.iterations ||
      a.noslip_iterations != b.noslip_iterations || a.disableflags != b.disableflags ||
      a.enableflags != b.enableflags || a.density != b.density || a.viscosity != b.viscosity)
    differs("the physics options");
  // the ball alone may take another solver of the same problem
  // (physics.free_solver): one ball's few contacts are cheaper by CG, but
  // for a slow ball, which only Newton brings to rest (step())
  if (!with_ball) return;
  cg_ = rods == 0 && t.physics.free_solver == TableConfig::Physics::Solver::CG;
  newton_below_ = t.physics.newton_below;
  radius_ = t.ball.radius;
  const int ball = mj_name2id(m_, mjOBJ_JOINT, "ball");
  ball_qpos_ = table->jnt_qposadr[mj_name2id(table, mjOBJ_JOINT, "ball")];
  ball_dof_ = table->jnt_dofadr[mj_name2id(table, mjOBJ_JOINT, "ball")];
  if (t.physics.near_pairs) {
    int ball_geom = -1;
    for (int g = 0; g < m_->ngeom; ++g)
      if (m_->geom_bodyid[g] == m_->jnt_bodyid[ball] && m_->geom_type[g] == mjGEOM_SPHERE) ball_geom = g;
    if (ball_geom < 0) differs("the ball's sphere");
    near_ = std::make_unique<NearPairs>(m_, d_, ball_geom, t.physics.near_pair_slack);
  }
}

BallWorld::~BallWorld() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void BallWorld::step(mjData* d, double dt) {
  for (const Joint& j : joints_) {
    std::memcpy(d_->qpos + j.qpos, d->qpos + j.table_qpos, static_cast<std::size_t>(j.nq) * sizeof(mjtNum));
    std::memcpy(d_->qvel + j.dof, d->qvel + j.table_dof, static_cast<std::size_t>(j.nv) * sizeof(mjtNum));
    std::memcpy(d_->qacc_warmstart + j.dof, d->qacc_warmstart + j.table_dof,
                static_cast<std::size_t>(j.nv) * sizeof(mjtNum));
  }
  for (int a = 0; a < m_->nu; ++a) d_->ctrl[a] = d->ctrl[table_actuator_[static_cast<std::size_t>(a)]];
  d_->time = d->time;
  m_->opt.timestep = dt;
  if (near_) near_->select(m_, d->qpos + ball_qpos_);
  if (cg_) {
    const mjtNum* v = d->qvel + ball_dof_;
    const double speed = std::max(mju_norm3(v), radius_ * mju_norm3(v + 3));
    m_->opt.solver = speed < newton_below_ ? mjSOL_NEWTON : mjSOL_CG;
  }
  live_step(m_, d_, moving_geoms_, {});
  for (const Joint& j : joints_) {
    const std::size_t q = static_cast<std::size_t>(j.nq) * sizeof(mjtNum);
    const std::size_t v = static_cast<std::size_t>(j.nv) * sizeof(mjtNum);
    std::memcpy(d->qpos + j.table_qpos, d_->qpos + j.qpos, q);
    std::memcpy(d->qvel + j.table_dof, d_->qvel + j.dof, v);
    std::memcpy(d->qacc + j.table_dof, d_->qacc + j.dof, v);
    std::memcpy(d->qacc_warmstart + j.table_dof, d_->qacc_warmstart + j.dof, v);
  }
}

}  // namespace kicker
