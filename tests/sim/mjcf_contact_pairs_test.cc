// The generated model tests only the ball's contact pairs, and each pair
// carries the parameters MuJoCo itself would mix from its two geoms, so the
// physics is the one the actions were calibrated on (env/sim/mjcf_writer).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>

namespace {

TEST(MjcfWriter, OnlyTheBallsContactPairsAreTested) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(KICKER_SOURCE_DIR "/assets/table.xml", nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->opt.collision, mjCOL_PAIR);
  const int ball = mj_name2id(m, mjOBJ_GEOM, "ball");
  // every geom but the ball has exactly one pair, and it is with the ball
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == ball) continue;
    int pairs = 0;
    for (int p = 0; p < m->npair; ++p) {
      const int a = m->pair_geom1[p], b = m->pair_geom2[p];
      EXPECT_TRUE(a == ball || b == ball) << "pair " << p;
      if (a == g || b == g) ++pairs;
    }
    EXPECT_EQ(pairs, 1) << mj_id2name(m, mjOBJ_GEOM, g);
  }
  EXPECT_EQ(m->npair, m->ngeom - 1);
  mj_deleteModel(m);
}

TEST(MjcfWriter, ContactPairsCarryTheParametersMujocoWouldMixFromTheirGeoms) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(KICKER_SOURCE_DIR "/assets/table.xml", nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  for (int p = 0; p < m->npair; ++p) {
    const int a = m->pair_geom1[p], b = m->pair_geom2[p];
    const std::string name = std::string(mj_id2name(m, mjOBJ_GEOM, a)) + "/" + mj_id2name(m, mjOBJ_GEOM, b);
    // equal priority and solmix: MuJoCo 2.2.2's mj_contactParam
    ASSERT_EQ(m->geom_priority[a], m->geom_priority[b]) << name;
    ASSERT_EQ(m->geom_solmix[a], m->geom_solmix[b]) << name;
    EXPECT_EQ(m->pair_dim[p], std::max(m->geom_condim[a], m->geom_condim[b])) << name;
    const mjtNum* fa = m->geom_friction + 3 * a;
    const mjtNum* fb = m->geom_friction + 3 * b;
    const mjtNum* f = m->pair_friction + 5 * p;
    EXPECT_EQ(f[0], std::max(fa[0], fb[0])) << name;
    EXPECT_EQ(f[1], std::max(fa[0], fb[0])) << name;
    EXPECT_EQ(f[2], std::max(fa[1], fb[1])) << name;
    EXPECT_EQ(f[3], std::max(fa[2], fb[2])) << name;
    EXPECT_EQ(f[4], std::max(fa[2], fb[2])) << name;
    for (int i = 0; i < mjNREF; ++i)
      EXPECT_EQ(m->pair_solref[mjNREF * p + i],
                0.5 * m->geom_solref[mjNREF * a + i] + 0.5 * m->geom_solref[mjNREF * b + i]) << name;
    for (int i = 0; i < mjNIMP; ++i) {
      EXPECT_EQ(m->pair_solimp[mjNIMP * p + i], m->geom_solimp[mjNIMP * a + i]) << name;
      EXPECT_EQ(m->pair_solimp[mjNIMP * p + i], m->geom_solimp[mjNIMP * b + i]) << name;
    }
    EXPECT_EQ(m->pair_margin[p], m->geom_margin[a] + m->geom_margin[b]) << name;
    EXPECT_EQ(m->pair_gap[p], m->geom_gap[a] + m->geom_gap[b]) << name;
  }
  mj_deleteModel(m);
}

}  // namespace
