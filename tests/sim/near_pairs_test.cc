// Near pairs (physics.near_pairs): a ball world that tests only the ball's
// pairs with the world geoms near it steps exactly as one that tests them
// all, because MuJoCo makes no contact of a pair farther than its margin.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <numbers>

#include "kicker/env/sim/ball_world.h"
#include "kicker/env/sim/near_pairs.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

const std::string kTableFile = KICKER_SOURCE_DIR "/assets/table.xml";

struct Table {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Table() {
    char error[1024] = "";
    m = mj_loadXML(kTableFile.c_str(), nullptr, error, sizeof error);
    EXPECT_NE(m, nullptr) << error;
    d = mj_makeData(m);
    mj_forward(m, d);
  }
  ~Table() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  int geom(const char* name) const { return mj_name2id(m, mjOBJ_GEOM, name); }
};

// the pairs `near` keeps for a ball at `centre`, by the world geom's name
std::vector<std::string> kept(NearPairs& near, mjModel* m, const double centre[3]) {
  near.select(m, centre);
  std::vector<std::string> out;
  const int ball = mj_name2id(m, mjOBJ_GEOM, "ball");
  for (int p = 0; p < m->npair; ++p) {
    const int other = m->pair_geom1[p] == ball ? m->pair_geom2[p] : m->pair_geom1[p];
    out.push_back(mj_id2name(m, mjOBJ_GEOM, other));
  }
  return out;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(NearPairs, KeepsTheFieldAndWhatTheBallIsNearAndEveryFigurePair) {
  Table t;
  const int all = t.m->npair;
  NearPairs near(t.m, t.d, t.geom("ball"), 0.001);
  const double r = 0.0175;
  // on the field in the middle: the field and every figure pair, no wall
  const double middle[3] = {0.05, 0.02, r};
  std::vector<std::string> k = kept(near, t.m, middle);
  EXPECT_TRUE(has(k, "surface"));
  EXPECT_TRUE(has(k, "robot_attacker_figure0"));
  EXPECT_FALSE(has(k, "wall_left"));
  EXPECT_FALSE(has(k, "goal_opponent_back"));
  EXPECT_LT(near.in_use(), all);
  // half a millimetre from the left wall: the wall joins
  const double by_wall[3] = {0.05, 0.34 - r - 0.0005, r + 0.005};
  k = kept(near, t.m, by_wall);
  EXPECT_TRUE(has(k, "wall_left"));
  EXPECT_FALSE(has(k, "wall_right"));
  // high above the field, out of everything's reach: the figures' pairs only
  const double above[3] = {0.05, 0.02, 0.5};
  k = kept(near, t.m, above);
  EXPECT_FALSE(has(k, "surface"));
  EXPECT_TRUE(has(k, "opponent_goalkeeper_figure0"));
}

// a fast ball's path about the field: off the side walls, up the border
// and the corner ramps, into the end walls and a goal; `near` with near
// pairs or without, the state after every step compared bit for bit
TEST(NearPairs, ABallWorldStepsBitForBitAsWithEveryPair) {
  SimConfig with = test::quiet_sim_config(), without = with;
  with.table.physics.near_pairs = true;
  without.table.physics.near_pairs = false;
  Table t;
  BallWorld a(with.table, t.m, kTableFile), b(without.table, t.m, kTableFile);
  mjData* da = mj_makeData(t.m);
  mjData* db = mj_makeData(t.m);
  const int joint = mj_name2id(t.m, mjOBJ_JOINT, "ball");
  const int q = t.m->jnt_qposadr[joint], v = t.m->jnt_dofadr[joint];
  for (mjData* d : {da, db}) {
    d->qpos[q] = -0.2, d->qpos[q + 1] = 0.1, d->qpos[q + 2] = with.table.ball.radius;
    const Vec3 w = test::rolling_spin(-2.5, 1.7, with.table.ball.radius);
    d->qvel[v] = -2.5, d->qvel[v + 1] = 1.7, d->qvel[v + 2] = 0.3, d->qvel[v + 3] = w.x, d->qvel[v + 4] = w.y;
    mj_forward(t.m, d);
  }
  double reach_x = 0, reach_y = 0;
  for (int step = 0; step < 3000; ++step) {  // 6 s
    a.step(da, t.m->opt.timestep);
    b.step(db, t.m->opt.timestep);
    ASSERT_EQ(std::memcmp(da->qpos, db->qpos, sizeof(mjtNum) * static_cast<std::size_t>(t.m->nq)), 0) << "step " << step;
    ASSERT_EQ(std::memcmp(da->qvel, db->qvel, sizeof(mjtNum) * static_cast<std::size_t>(t.m->nv)), 0) << "step " << step;
    reach_x = std::max(reach_x, std::abs(da->qpos[q]));
    reach_y = std::max(reach_y, std::abs(da->qpos[q + 1]));
  }
  EXPECT_GT(reach_x, 0.55) << "the ball reached an end of the table";
  EXPECT_GT(reach_y, 0.3) << "and a side wall";
  mj_deleteData(da);
  mj_deleteData(db);
}

}  // namespace
}  // namespace kicker
