// The generated model tests only the ball's contact pairs, and each pair
// carries the parameters of its kind from configs/table.json "contacts"
// (ball–field, ball–figure, ball–wall), never a mix of two geoms' values.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "kicker/env/world/table_config.h"

namespace kicker {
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

void expect_pair(const mjModel* m, int p, const TableConfig::Contact& c, const std::string& name) {
  EXPECT_EQ(m->pair_dim[p], c.condim) << name;
  const mjtNum* f = m->pair_friction + 5 * p;
  EXPECT_DOUBLE_EQ(f[0], c.friction[0]) << name;
  EXPECT_DOUBLE_EQ(f[1], c.friction[0]) << name;
  EXPECT_DOUBLE_EQ(f[2], c.friction[1]) << name;
  EXPECT_DOUBLE_EQ(f[3], c.friction[2]) << name;
  EXPECT_DOUBLE_EQ(f[4], c.friction[2]) << name;
  EXPECT_DOUBLE_EQ(m->pair_solref[mjNREF * p], c.solref[0]) << name;
  EXPECT_DOUBLE_EQ(m->pair_solref[mjNREF * p + 1], c.solref[1]) << name;
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(m->pair_solimp[mjNIMP * p + i], c.solimp[i]) << name;
}

TEST(MjcfWriter, EachContactPairCarriesTheParametersOfItsKind) {
  const TableConfig t = TableConfig::load(KICKER_SOURCE_DIR "/configs/table.json");
  char error[1000] = "";
  mjModel* m = mj_loadXML(KICKER_SOURCE_DIR "/assets/table.xml", nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  int field = 0, figures = 0, walls = 0;
  for (int p = 0; p < m->npair; ++p) {
    const int a = m->pair_geom1[p], b = m->pair_geom2[p];
    const int other = std::string(mj_id2name(m, mjOBJ_GEOM, a)) == "ball" ? b : a;
    const std::string name = mj_id2name(m, mjOBJ_GEOM, other);
    if (name == "surface" || name.starts_with("ramp_") || name.starts_with("strip_")) {
      expect_pair(m, p, t.contacts.ball_field, name);
      ++field;
    } else if (name.find("_figure") != std::string::npos) {
      expect_pair(m, p, t.contacts.ball_figure, name);
      ++figures;
    } else {
      expect_pair(m, p, t.contacts.ball_wall, name);
      ++walls;
    }
  }
  EXPECT_EQ(field, 1 + 4 + 2) << "the field, a ramp in each corner, a strip along each side wall";
  EXPECT_EQ(figures, 4 * 22) << "a foot, a leg and the foot's two flat ends for each of the 22 figures";
  EXPECT_GT(walls, 0);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace kicker
