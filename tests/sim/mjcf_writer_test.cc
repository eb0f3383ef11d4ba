// configs/table.json is the one source of truth: assets/table.xml must be
// exactly what the generator makes of it, and MuJoCo must accept it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <sstream>

#include "kicker/env/sim/mjcf_writer.h"

namespace kicker {
namespace {

std::string read(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MjcfWriter, CommittedModelIsTheGeneratedOne) {
  TableConfig t = TableConfig::load(KICKER_SOURCE_DIR "/configs/table.json");
  EXPECT_EQ(table_mjcf(t), read(KICKER_SOURCE_DIR "/assets/table.xml"))
      << "assets/table.xml is stale: run `kicker mjcf` and commit it";
}

TEST(MjcfWriter, ModelMatchesTheTableConfig) {
  TableConfig t = TableConfig::load(KICKER_SOURCE_DIR "/configs/table.json");
  char error[1000] = "";
  mjModel* m = mj_loadXML(KICKER_SOURCE_DIR "/assets/table.xml", nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  EXPECT_DOUBLE_EQ(m->opt.timestep, t.physics.timestep);
  EXPECT_EQ(m->nu, 16);
  for (Team team : {Team::Robot, Team::Opponent}) {
    for (int i = 0; i < kRodsPerTeam; ++i) {
      RodRole role = static_cast<RodRole>(i);
      std::string name = std::string(team == Team::Robot ? "robot_" : "opponent_") + rod_role_name(role);
      int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
      ASSERT_GE(body, 0) << name;
      EXPECT_NEAR(d->xpos[3 * body], rod_x(t, team, role), 1e-9) << name;
      EXPECT_NEAR(d->xpos[3 * body + 2], t.rod.axis_height, 1e-9) << name;
      int slide = mj_name2id(m, mjOBJ_JOINT, (name + "_slide").c_str());
      ASSERT_GE(slide, 0);
      EXPECT_TRUE(m->jnt_limited[slide]);
      EXPECT_NEAR(m->jnt_range[2 * slide + 1], t.rod_type(role).travel, 1e-9);
      int hinge = mj_name2id(m, mjOBJ_JOINT, (name + "_hinge").c_str());
      ASSERT_GE(hinge, 0);
      EXPECT_FALSE(m->jnt_limited[hinge]) << "the hinge turns without limit";
      // rotary inertia of the compiled body about its axis = the analytic one
      EXPECT_NEAR(m->dof_M0[m->jnt_dofadr[hinge]], hinge_inertia(t, role), 1e-6 * hinge_inertia(t, role) + 1e-9);
      // a vertical foot clears the surface by foot_clearance (72-12-84);
      // foot and leg are capsules as thick as the foot, the foot as wide
      // along the rod as the config says
      for (int f = 0; f < t.rod_type(role).figures; ++f) {
        std::string g = name + "_figure" + std::to_string(f);
        int geom = mj_name2id(m, mjOBJ_GEOM, g.c_str());
        int leg = mj_name2id(m, mjOBJ_GEOM, (g + "_leg").c_str());
        ASSERT_GE(geom, 0) << g;
        ASSERT_GE(leg, 0) << g;
        EXPECT_EQ(m->geom_type[geom], mjGEOM_CAPSULE) << g;
        EXPECT_EQ(m->geom_type[leg], mjGEOM_CAPSULE) << g;
        const double radius = m->geom_size[3 * geom];
        EXPECT_NEAR(2 * radius, t.figure.thickness, 1e-9) << g;
        EXPECT_NEAR(2 * (radius + m->geom_size[3 * geom + 1]), t.figure.width, 1e-9) << g;
        double bottom = d->geom_xpos[3 * geom + 2] - radius;
        EXPECT_NEAR(bottom, t.figure.foot_clearance, 1e-9) << g;
        EXPECT_NEAR(t.rod.axis_height - bottom, t.leg_length(), 1e-9) << g;
        // the foot lies along the rod (its capsule axis is the world y axis)
        EXPECT_NEAR(std::abs(d->geom_xmat[9 * geom + 5]), 1.0, 1e-9) << g;
        EXPECT_NEAR(std::abs(d->geom_xpos[3 * geom + 1]), std::abs(figure_y(t, role, f, 0.0)), 1e-9) << g;
      }
    }
  }
  for (const char* cam : {"below", "top"}) EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, cam), 0) << cam;
  for (const char* site : {"goal_robot", "goal_opponent"}) EXPECT_GE(mj_name2id(m, mjOBJ_SITE, site), 0) << site;
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace kicker
