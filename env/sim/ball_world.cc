#include "kicker/env/sim/ball_world.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "kicker/env/sim/mjcf_writer.h"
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

}  // namespace

BallWorld::BallWorld(const TableConfig& t, const mjModel* table, const std::string& file) {
  const std::string xml = table_mjcf(t, MjcfPart::BallWorld);
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* name = "ball_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw ConfigError(file + ": cannot hold the ball world's model in memory");
  const int f = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[f], xml.data(), xml.size());
  char error[1024] = "";
  m_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  if (!m_) throw ConfigError(file + ": cannot build the ball world from the table config: " + error);
  d_ = mj_makeData(m_);

  auto differs = [&](const std::string& what) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw ConfigError(file + ": " + what + " differs from configs/table.json's; regenerate it with `kicker mjcf`");
  };
  const int ball = mj_name2id(m_, mjOBJ_BODY, "ball"), table_ball = mj_name2id(table, mjOBJ_BODY, "ball");
  const int joint = mj_name2id(m_, mjOBJ_JOINT, "ball"), table_joint = mj_name2id(table, mjOBJ_JOINT, "ball");
  if (ball < 0 || table_ball < 0 || joint < 0 || table_joint < 0) differs("the ball");
  qpos_ = m_->jnt_qposadr[joint];
  dof_ = m_->jnt_dofadr[joint];
  const int tdof = table->jnt_dofadr[table_joint];
  if (m_->body_mass[ball] != table->body_mass[table_ball] ||
      !same(m_->body_inertia + 3 * ball, table->body_inertia + 3 * table_ball, 3) ||
      !same(m_->body_ipos + 3 * ball, table->body_ipos + 3 * table_ball, 3) ||
      !same(m_->dof_damping + dof_, table->dof_damping + tdof, 6) ||
      !same(m_->dof_armature + dof_, table->dof_armature + tdof, 6) ||
      !same(m_->dof_frictionloss + dof_, table->dof_frictionloss + tdof, 6))
    differs("the ball's body");
  // every geom of the ball world is the table's, on the same kind of body
  for (int g = 0; g < m_->ngeom; ++g) {
    const int tg = table_geom(m_, table, g);
    if (tg < 0) differs("geom '" + name_of(m_, mjOBJ_GEOM, g) + "'");
    const bool on_ball = m_->geom_bodyid[g] == ball;
    if (on_ball != (table->geom_bodyid[tg] == table_ball) || (!on_ball && table->geom_bodyid[tg] != 0) ||
        m_->geom_type[g] != table->geom_type[tg] || !same(m_->geom_size + 3 * g, table->geom_size + 3 * tg, 3) ||
        !same(m_->geom_pos + 3 * g, table->geom_pos + 3 * tg, 3) ||
        !same(m_->geom_quat + 4 * g, table->geom_quat + 4 * tg, 4))
      differs("geom '" + name_of(m_, mjOBJ_GEOM, g) + "'");
  }
  // its pairs are the table's pairs between the ball and the world
  int world_pairs = 0;
  for (int p = 0; p < table->npair; ++p)
    world_pairs += table->geom_bodyid[table->pair_geom1[p]] == 0 || table->geom_bodyid[table->pair_geom2[p]] == 0;
  if (world_pairs != m_->npair) differs("the ball's contact pairs with the world");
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
}

BallWorld::~BallWorld() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void BallWorld::step(mjData* d, int ball_qpos, int ball_dof, double dt) {
  std::memcpy(d_->qpos + qpos_, d->qpos + ball_qpos, 7 * sizeof(mjtNum));
  std::memcpy(d_->qvel + dof_, d->qvel + ball_dof, 6 * sizeof(mjtNum));
  std::memcpy(d_->qacc_warmstart + dof_, d->qacc_warmstart + ball_dof, 6 * sizeof(mjtNum));
  d_->time = d->time;
  m_->opt.timestep = dt;
  mj_step(m_, d_);
  std::memcpy(d->qpos + ball_qpos, d_->qpos + qpos_, 7 * sizeof(mjtNum));
  std::memcpy(d->qvel + ball_dof, d_->qvel + dof_, 6 * sizeof(mjtNum));
  std::memcpy(d->qacc + ball_dof, d_->qacc + dof_, 6 * sizeof(mjtNum));
  std::memcpy(d->qacc_warmstart + ball_dof, d_->qacc_warmstart + dof_, 6 * sizeof(mjtNum));
}

}  // namespace kicker
