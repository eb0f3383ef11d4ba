// Free steps (SimTable with physics.free_steps): while no figure can reach
// the ball, the rods are stepped by FreeAxes and the ball by BallWorld, and
// each follows mj_step of the whole table to within the solver's tolerance.
// Partial steps (physics.partial_steps): while only some rods' figures can,
// the ball and those rods are stepped by a BallWorld holding them, the
// other rods by FreeAxes, to within the same tolerance.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <vector>

#include "kicker/env/sim/ball_world.h"
#include "kicker/env/sim/free_axes.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/config_error.h"
#include "kicker/env/world/geometry.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

const std::string kTableFile = KICKER_SOURCE_DIR "/assets/table.xml";

struct Model {
  mjModel* m = nullptr;
  explicit Model(const std::string& file) {
    char error[1024] = "";
    m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    EXPECT_NE(m, nullptr) << error;
  }
  ~Model() { mj_deleteModel(m); }
};

// a model from MJCF text (through a file, as a user's model would come)
Model model_from(const std::string& xml) {
  const std::string file = ::testing::TempDir() + "/free_steps_model.xml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(xml.c_str(), f);
  std::fclose(f);
  return Model(file);
}

std::vector<int> rod_joints(const mjModel* m) {
  std::vector<int> joints;
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_SLIDE || m->jnt_type[j] == mjJNT_HINGE) joints.push_back(j);
  return joints;
}

TEST(FreeAxes, StepsEveryRodAxisAsMjStepOfTheWholeTableDoes) {
  Model table(kTableFile);
  mjData* whole = mj_makeData(table.m);
  mjData* free = mj_makeData(table.m);
  const std::vector<int> joints = rod_joints(table.m);
  ASSERT_EQ(joints.size(), 16u);
  FreeAxes axes(table.m, joints, kTableFile);
  // the ball out of every figure's way, falling below the table
  for (mjData* d : {whole, free}) {
    d->qpos[2] = -0.5;
    mj_forward(table.m, d);
  }
  // set points as the motor model gives them, smooth: slides within their
  // travel, hinges turning through whole swings
  double worst = 0;
  for (int step = 0; step < 3000; ++step) {
    const double t = step * table.m->opt.timestep;
    for (int a = 0; a < table.m->nu; ++a) {
      const int j = table.m->actuator_trnid[2 * a];
      const bool slide = table.m->jnt_type[j] == mjJNT_SLIDE;
      const double set = slide ? 0.6 * table.m->jnt_range[2 * j + 1] * std::sin(2.0 * t + a)
                               : 3.0 * std::sin(5.0 * t + a);
      whole->ctrl[a] = free->ctrl[a] = set;
    }
    mj_step(table.m, whole);
    ASSERT_TRUE(axes.clear_of_limits(free)) << "step " << step;
    axes.step(free, table.m->opt.timestep);
    for (int j : joints) {
      const int q = table.m->jnt_qposadr[j], v = table.m->jnt_dofadr[j];
      worst = std::max({worst, std::abs(whole->qpos[q] - free->qpos[q]), 1e-2 * std::abs(whole->qvel[v] - free->qvel[v])});
    }
  }
  // the whole table's solver converges to its tolerance, not exactly
  EXPECT_LT(worst, 1e-7);
  mj_deleteData(whole);
  mj_deleteData(free);
}

TEST(FreeAxes, SeesARodAtItsTravelLimit) {
  Model table(kTableFile);
  mjData* d = mj_makeData(table.m);
  FreeAxes axes(table.m, rod_joints(table.m), kTableFile);
  mj_forward(table.m, d);
  EXPECT_TRUE(axes.clear_of_limits(d));
  const int slide = mj_name2id(table.m, mjOBJ_JOINT, "robot_midfield_slide");
  d->qpos[table.m->jnt_qposadr[slide]] = table.m->jnt_range[2 * slide + 1] + 1e-4;
  EXPECT_FALSE(axes.clear_of_limits(d));
  mj_deleteData(d);
}

TEST(FreeAxes, RefusesAnAxisWhoseMassIsCoupledToAnother) {
  // a slide across the hinge's axis, the mass below it: turning the hinge
  // moves mass along the slide
  Model coupled = model_from(R"(<mujoco><worldbody><body pos="0 0 1">
      <joint name="slide" type="slide" axis="1 0 0"/><joint name="hinge" type="hinge" axis="0 1 0"/>
      <geom type="sphere" size="0.01" pos="0 0 -0.05" mass="0.2"/></body></worldbody>
      <actuator><general joint="slide" gainprm="10" biastype="affine" biasprm="0 -10 -1"/>
      <general joint="hinge" gainprm="10" biastype="affine" biasprm="0 -10 -1"/></actuator></mujoco>)");
  try {
    FreeAxes axes(coupled.m, rod_joints(coupled.m), "coupled.xml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("coupled.xml: joint 'slide'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coupled"), std::string::npos) << e.what();
  }
}

// the ball rolled along the table and off the side wall for 1 s, every
// figure turned up, by mj_step of the whole table and by a ball world of
// `c`: the largest difference of the ball's position, and how far it rolled
struct Roll {
  double worst = 0, bounce_y = 0;
};
Roll roll_past_turned_up_figures(const SimConfig& c) {
  Model table(kTableFile);
  BallWorld world(c.table, table.m, kTableFile);
  mjData* whole = mj_makeData(table.m);
  mjData* free = mj_makeData(table.m);
  const int joint = mj_name2id(table.m, mjOBJ_JOINT, "ball");
  const int q = table.m->jnt_qposadr[joint], v = table.m->jnt_dofadr[joint];
  for (mjData* d : {whole, free}) {
    for (int j = 0; j < table.m->njnt; ++j)
      if (table.m->jnt_type[j] == mjJNT_HINGE) d->qpos[table.m->jnt_qposadr[j]] = std::numbers::pi / 2;
    d->qpos[q] = -0.45, d->qpos[q + 1] = 0.1, d->qpos[q + 2] = c.table.ball.radius;
    const Vec3 w = test::rolling_spin(1.2, 0.5, c.table.ball.radius);
    d->qvel[v] = 1.2, d->qvel[v + 1] = 0.5, d->qvel[v + 3] = w.x, d->qvel[v + 4] = w.y;
    for (int a = 0; a < table.m->nu; ++a)
      d->ctrl[a] = table.m->jnt_type[table.m->actuator_trnid[2 * a]] == mjJNT_HINGE ? std::numbers::pi / 2 : 0;
    mj_forward(table.m, d);
  }
  Roll r;
  for (int step = 0; step < 500; ++step) {  // 1 s
    mj_step(table.m, whole);
    world.step(free, table.m->opt.timestep);
    for (int i = 0; i < 3; ++i) r.worst = std::max(r.worst, std::abs(whole->qpos[q + i] - free->qpos[q + i]));
    r.bounce_y = std::max(r.bounce_y, whole->qpos[q + 1]);
  }
  mj_deleteData(whole);
  mj_deleteData(free);
  return r;
}

TEST(BallWorld, RollsTheBallAsTheWholeTableDoesWhileNoFigureIsNear) {
  const Roll r = roll_past_turned_up_figures(test::quiet_sim_config());
  EXPECT_GT(r.bounce_y, 0.3) << "the ball reached the side wall";
  EXPECT_LT(r.worst, 1e-6);
}

TEST(BallWorld, RollsTheBallAsTheWholeTableDoesWithTheConjugateGradientSolver) {
  // physics.free_solver CG: the same contact problem solved by another
  // method to its tolerance; the wall bounce makes the difference 1.0e-5 m
  // (Newton's tolerance against itself on the whole table: below 1e-6)
  SimConfig c = test::quiet_sim_config();
  c.table.physics.free_solver = TableConfig::Physics::Solver::CG;
  const Roll r = roll_past_turned_up_figures(c);
  EXPECT_GT(r.bounce_y, 0.3) << "the ball reached the side wall";
  EXPECT_LT(r.worst, 5e-5);
}

TEST(BallWorld, StepsTheBallAndARodThatItHitsAsTheWholeTableDoes) {
  SimConfig c = test::quiet_sim_config();
  Model table(kTableFile);
  const int attacker = static_cast<int>(RodRole::Attacker);  // the robot's: bit 3
  BallWorld world(c.table, table.m, kTableFile, 1u << attacker);
  FreeAxes axes(table.m, rod_joints(table.m), kTableFile);
  const std::uint32_t others = FreeAxes::kEveryAxis & ~(3u << (2 * attacker));
  mjData* whole = mj_makeData(table.m);
  mjData* part = mj_makeData(table.m);
  const int joint = mj_name2id(table.m, mjOBJ_JOINT, "ball");
  const int q = table.m->jnt_qposadr[joint], v = table.m->jnt_dofadr[joint];
  const int hinge = table.m->jnt_qposadr[mj_name2id(table.m, mjOBJ_JOINT, "robot_attacker_hinge")];
  // the ball rolls into the attacker's middle foot, hanging still, and back
  for (mjData* d : {whole, part}) {
    d->qpos[q] = 0.13, d->qpos[q + 2] = c.table.ball.radius;
    const Vec3 w = test::rolling_spin(1.0, 0.0, c.table.ball.radius);
    d->qvel[v] = 1.0, d->qvel[v + 3] = w.x, d->qvel[v + 4] = w.y;
    mj_forward(table.m, d);
  }
  double worst = 0, swing = 0;
  for (int step = 0; step < 100; ++step) {  // 0.2 s
    mj_step(table.m, whole);
    world.step(part, table.m->opt.timestep);
    axes.step(part, table.m->opt.timestep, others);
    for (int i = 0; i < table.m->nq; ++i) worst = std::max(worst, std::abs(whole->qpos[i] - part->qpos[i]));
    swing = std::max(swing, std::abs(whole->qpos[hinge]));
  }
  EXPECT_LT(whole->qvel[v], 0.0) << "the ball came back from the foot";
  EXPECT_GT(whole->qpos[q], 0.1) << "clear of the opponent's midfield";
  EXPECT_GT(swing, 1e-4) << "the hit turned the rod";
  EXPECT_LT(worst, 1e-6);
  mj_deleteData(whole);
  mj_deleteData(part);
}

TEST(BallWorld, RefusesATableModelWhoseWorldIsNotTheConfigs) {
  SimConfig c = test::quiet_sim_config();
  TableConfig other = c.table;
  other.contacts.ball_wall.friction[0] = 0.4;
  Model table = model_from(table_mjcf(other));
  try {
    BallWorld world(c.table, table.m, "old_table.xml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("old_table.xml: the contact pair of '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kicker mjcf"), std::string::npos) << e.what();
  }
}

// the table of `c` stepped whole throughout: the reference every shortcut
// is held to
SimConfig whole_steps(SimConfig c) {
  c.table.physics.free_steps = false;
  c.table.physics.partial_steps = false;
  return c;
}

// the same slow swings of the robot's rods (slide and angle amplitudes) on
// every table, cycle by cycle
void swing_rods(std::initializer_list<SimTable*> tables, int cycles, double slide, double angle) {
  RodCommands cmd{};
  for (int cycle = 0; cycle < cycles; ++cycle) {
    for (int i = 0; i < kRodsPerTeam; ++i) {
      cmd[i].slide = slide * std::sin(0.05 * cycle + i);
      cmd[i].angle = angle * std::sin(0.08 * cycle + i);
    }
    for (SimTable* t : tables) t->write(cmd);
  }
}

// the robot's rods and the ball where the whole-model steps left them
void expect_same_rods_and_ball(const SimTable& a, const SimTable& b) {
  const RodStates ra = a.rods(Team::Robot), rb = b.rods(Team::Robot);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    EXPECT_NEAR(ra[i].slide, rb[i].slide, 1e-6) << i;
    EXPECT_NEAR(ra[i].angle, rb[i].angle, 1e-6) << i;
  }
  EXPECT_NEAR(a.ball().position.x, b.ball().position.x, 1e-6);
  EXPECT_NEAR(a.ball().position.y, b.ball().position.y, 1e-6);
}

TEST(SimTable, FreeStepsMoveTheRodsAsWholeStepsDoAndAreCounted) {
  // the ball at rest in a corner, out of every figure's reach, while the
  // robot's rods move: free steps, and the rods end where whole steps leave
  // them
  SimConfig on = test::quiet_sim_config();
  SimTable a(on), b(whole_steps(on));
  for (SimTable* s : {&a, &b}) s->place_ball({-0.57, 0.31, on.table.ball.radius});
  swing_rods({&a, &b}, 150, 0.04, 0.8);
  EXPECT_GT(a.step_counts().free_steps, a.step_counts().steps / 2);
  EXPECT_EQ(b.step_counts().free_steps, 0);
  expect_same_rods_and_ball(a, b);
}

TEST(SimTable, PartialStepsPlayABallHitByAFigureAsWholeStepsDoAndAreCounted) {
  // the ball rolled at the robot's attacker, whose rods turn and slide: the
  // steps near a foot are partial, and the ball and rods end where whole
  // steps leave them
  SimConfig on = test::quiet_sim_config();
  on.table.physics.partial_steps = true;  // off by default
  SimTable a(on), b(whole_steps(on));
  for (SimTable* s : {&a, &b}) s->place_ball({0.13, 0.0, on.table.ball.radius}, {1.0, 0.0, 0.0},
                                             test::rolling_spin(1.0, 0.0, on.table.ball.radius));
  swing_rods({&a, &b}, 10, 0.01, 0.1);
  EXPECT_GT(a.step_counts().partial_steps, 0);
  EXPECT_EQ(b.step_counts().partial_steps, 0);
  EXPECT_LT(a.ball().velocity.x, 0.0) << "the ball came back from the foot";
  expect_same_rods_and_ball(a, b);
}

TEST(SimTable, RestStepsLeaveAStillBallWhereWholeStepsDoAndAreCounted) {
  // the ball put down between the goalkeeper and the side wall, out of
  // every figure's reach, while the robot's rods move: it settles on the
  // field in stepped free steps, then rests in rest steps, and ends where
  // whole steps leave it
  SimConfig on = test::quiet_sim_config();
  on.table.physics.rest_steps = true;  // off by default
  SimTable a(on), b(whole_steps(on));
  for (SimTable* s : {&a, &b}) s->place_ball({-0.48, 0.15, on.table.ball.radius});
  swing_rods({&a, &b}, 150, 0.04, 0.8);
  EXPECT_GT(a.step_counts().rest_steps, a.step_counts().free_steps / 2);
  EXPECT_LT(a.step_counts().rest_steps, a.step_counts().free_steps) << "the ball settled in stepped free steps";
  EXPECT_EQ(b.step_counts().rest_steps, 0);
  expect_same_rods_and_ball(a, b);
  EXPECT_NEAR(a.ball().position.z, b.ball().position.z, 1e-9);
}

TEST(SimTable, RestStepsStepABallThatIsStillButAccelerating) {
  // the ball let go above the field, still: its acceleration is gravity's,
  // so it falls, bounces and settles as whole steps have it
  SimConfig on = test::quiet_sim_config();
  on.table.physics.rest_steps = true;
  SimTable a(on), b(whole_steps(on));
  for (SimTable* s : {&a, &b}) s->place_ball({-0.48, 0.15, 0.05});
  RodCommands still{};
  double lowest = 1;
  for (int cycle = 0; cycle < 150; ++cycle) {
    a.write(still);
    b.write(still);
    lowest = std::min(lowest, a.ball().position.z);
    EXPECT_NEAR(a.ball().position.z, b.ball().position.z, 1e-6) << "cycle " << cycle;
  }
  EXPECT_LT(lowest, 1.001 * on.table.ball.radius) << "the ball reached the field";
  EXPECT_GT(a.step_counts().rest_steps, 0) << "and came to rest";
}

TEST(SimTable, RestStepsFindABallSettledByTheConjugateGradientSolver) {
  // with free_solver CG a slow ball is solved by Newton (newton_below),
  // which brings it to rest (CG leaves a ball that rolled to a stop
  // trembling): the ball rolled slowly towards the side wall stops, rests
  // in rest steps, and lies where whole steps leave it
  SimConfig on = test::quiet_sim_config();
  on.table.physics.rest_steps = true;
  on.table.physics.free_solver = TableConfig::Physics::Solver::CG;
  SimTable a(on), b(whole_steps(on));
  const double r = on.table.ball.radius;
  for (SimTable* s : {&a, &b}) s->place_ball({-0.48, 0.15, r}, {0, 0.06, 0}, test::rolling_spin(0, 0.06, r));
  RodCommands still{};
  for (int cycle = 0; cycle < 150; ++cycle) {
    a.write(still);
    b.write(still);
  }
  EXPECT_GT(a.ball().position.y, 0.155) << "the ball rolled";
  EXPECT_GT(a.step_counts().rest_steps, a.step_counts().free_steps / 2);
  EXPECT_NEAR(a.ball().position.x, b.ball().position.x, 1e-6);
  EXPECT_NEAR(a.ball().position.y, b.ball().position.y, 1e-6);
  EXPECT_NEAR(a.ball().position.z, b.ball().position.z, 1e-9);
}

TEST(SimTable, LimitWorldsStepRodsAtTheirTravelLimitsAsWholeStepsDo) {
  // the ball at rest out of every figure's reach while the robot's rods are
  // driven end to end, into their travel limits: with limit_worlds no step
  // is the whole table's, and the rods end where whole steps leave them
  SimConfig on = test::quiet_sim_config(), plain = on;
  on.table.physics.limit_worlds = true;  // off by default
  SimTable a(on), b(whole_steps(on)), c(plain);
  for (SimTable* s : {&a, &b, &c}) s->place_ball({-0.48, 0.15, on.table.ball.radius});
  swing_rods({&a, &b, &c}, 200, 0.3, 0.8);
  auto whole = [](const SimTable& s) {
    const SimTable::StepCounts& n = s.step_counts();
    return n.steps - n.free_steps - n.partial_steps;
  };
  EXPECT_GT(whole(c), c.step_counts().steps / 10) << "the limits make whole steps without limit worlds";
  EXPECT_EQ(whole(a), 0);
  expect_same_rods_and_ball(a, b);
}

TEST(SimTable, ContactStepsPlayABallHitByAFigureAsWholeStepsDo) {
  // the ball rolled at the robot's attacker, whose rods turn and slide:
  // with contact_steps only the steps that start with a figure touching the
  // ball are partial, and the ball and rods end where whole steps leave them
  SimConfig on = test::quiet_sim_config(), reach = on;
  on.table.physics.partial_steps = reach.table.physics.partial_steps = true;
  on.table.physics.contact_steps = true;  // off by default
  SimTable a(on), b(whole_steps(on)), c(reach);
  for (SimTable* s : {&a, &b, &c}) s->place_ball({0.13, 0.0, on.table.ball.radius}, {1.0, 0.0, 0.0},
                                                 test::rolling_spin(1.0, 0.0, on.table.ball.radius));
  swing_rods({&a, &b, &c}, 10, 0.01, 0.1);
  EXPECT_GT(a.step_counts().partial_steps, 0) << "the foot's hit";
  EXPECT_LT(a.step_counts().partial_steps, c.step_counts().partial_steps);
  EXPECT_LT(a.ball().velocity.x, 0.0) << "the ball came back from the foot";
  expect_same_rods_and_ball(a, b);
}

TEST(SimTable, ContactStepsHoldABallPressedAgainstAFootAsWholeStepsDo) {
  // the ball at rest against the front of the robot's defender's foot, the
  // rod holding still: every step starts with the foot touching the ball,
  // so every step is partial, and the ball stays where whole steps keep it
  SimConfig on = test::quiet_sim_config();
  on.table.physics.partial_steps = on.table.physics.contact_steps = true;
  SimTable a(on), b(whole_steps(on));
  const double r = on.table.ball.radius;
  const double x = rod_x(on.table, Team::Robot, RodRole::Defender) + on.table.foot_radius() + r;
  for (SimTable* s : {&a, &b}) s->place_ball({x, figure_y(on.table, RodRole::Defender, 0, 0.0), r});
  RodCommands still{};
  for (int cycle = 0; cycle < 50; ++cycle) {
    a.write(still);
    b.write(still);
  }
  EXPECT_EQ(a.step_counts().free_steps, 0);
  expect_same_rods_and_ball(a, b);
}

}  // namespace
}  // namespace kicker
