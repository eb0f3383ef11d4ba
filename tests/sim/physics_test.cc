// The table's physics, each property a test that can fail.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "kicker/env/sim/sim_table.h"
#include "sim_fixture.h"

namespace kicker {
namespace {

using test::clear_the_field;
using test::figures_up;
using test::quiet_sim_config;
using test::rolling_spin;

double speed_xy(const BallState& b) { return std::hypot(b.velocity.x, b.velocity.y); }

// Rolling resistance comes from the surface's rolling friction μr (condim 6):
// a rolling sphere (I = 2/5 m r²) decelerates at a = μr g / (1.4 r).
TEST(Physics, RollingBallDeceleratesAtTheCalibratedRate) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  clear_the_field(sim);
  const double r = t.ball.radius;
  sim.place_ball({-0.45, 0.25, r}, {1.0, 0, 0}, rolling_spin(1.0, 0, r));
  for (int i = 0; i < 5; ++i) sim.write(figures_up());  // settle contact
  double v0 = sim.ball().velocity.x, t0 = sim.time();
  for (int i = 0; i < 40; ++i) sim.write(figures_up());
  double v1 = sim.ball().velocity.x, t1 = sim.time();
  double measured = (v0 - v1) / (t1 - t0);
  double mu_r = t.contacts.ball_field.friction[2];
  double expected = mu_r * t.physics.gravity / (1.4 * r);
  EXPECT_NEAR(measured, expected, 0.25 * expected) << "v0=" << v0 << " v1=" << v1;
  // "a 1 m/s ball rolls several metres"
  EXPECT_GT(1.0 / (2 * measured), 2.0);
}

TEST(Physics, BallReboundsFromTheEndWallWithPlausibleRestitution) {
  SimTable sim(quiet_sim_config());
  const double r = sim.table().ball.radius;
  clear_the_field(sim);
  // beside the goal mouth, towards the opponent's end wall
  sim.place_ball({0.45, 0.2, r}, {1.0, 0, 0}, rolling_spin(1.0, 0, r));
  double v_in = 0, v_out = 0;
  for (int i = 0; i < 60; ++i) {
    BallState before = sim.ball();
    sim.write(figures_up());
    BallState b = sim.ball();
    if (before.velocity.x > 0 && b.velocity.x <= 0 && v_in == 0) v_in = before.velocity.x;
    if (v_in > 0) v_out = std::max(v_out, -b.velocity.x);
    if (v_in > 0 && b.position.x < 0.5) break;
  }
  ASSERT_GT(v_in, 0.8) << "the ball never reached the wall";
  double e = v_out / v_in;
  EXPECT_GT(e, 0.2);
  EXPECT_LT(e, 0.9);
  EXPECT_LT(sim.ball().position.x, 0.6) << "the ball went through the wall";
}

TEST(Physics, AFigureSwungAtFullSpeedKicksARestingBallAtLeast3MetresPerSecond) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  const RodRole role = RodRole::Midfield;
  const int mid = static_cast<int>(role);
  double x = rod_x(t, Team::Robot, role), y = figure_y(t, role, 2, 0.0);
  RodCommands cmd{};
  cmd[mid].angle = -1.2;  // wound up behind the rod
  sim.place_rod(Team::Robot, role, 0, -1.2);
  sim.place_ball({x + 0.01, y, t.ball.radius});
  sim.write(cmd);
  cmd[mid].angle = 1.2;  // full-speed swing forward
  double best = 0;
  for (int i = 0; i < 6; ++i) {
    sim.write(cmd);
    best = std::max(best, sim.ball().velocity.x);
  }
  EXPECT_GE(best, 3.0);
}

// Lock (thesis §3.1): a forward-tilted figure lowered onto a ball in the
// positive lock band, with a low torque limit, presses it onto the surface.
// With the 12 mm gap of a real table, the toe pins the ball from its top:
// anywhere from the lock point to the band's outer edge.
TEST(Physics, AFigureTiltedForwardPinsABallInThePositiveLockBandForOneSecond) {
  for (double dx0 : {0.042, 0.047, 0.052}) {
    SimTable sim(quiet_sim_config());
    const TableConfig& t = sim.table();
    const RodRole role = RodRole::Defender;
    const int def = static_cast<int>(role);
    double x = rod_x(t, Team::Robot, role), y = figure_y(t, role, 1, 0.0);
    sim.place_rod(Team::Robot, role, 0, 1.2);  // pre-turned, foot raised in front
    sim.place_ball({x + dx0, y, t.ball.radius});
    RodCommands cmd{};
    cmd[def].angle = 0.3;  // past the contact angle: the ball stops the figure
    cmd[def].angle_speed = 5;
    cmd[def].torque_limit = 0.1;
    for (int i = 0; i < 40; ++i) sim.write(cmd);  // lower and settle (0.8 s)
    BallState start = sim.ball();
    double max_speed = 0;
    for (int i = 0; i < 50; ++i) {  // 1 s
      sim.write(cmd);
      max_speed = std::max(max_speed, speed_xy(sim.ball()));
    }
    BallState end = sim.ball();
    double dx = end.position.x - x;
    EXPECT_EQ(band_of(t, dx), Band::PositiveLock) << "dx0=" << dx0 << " dx=" << dx;
    EXPECT_LT(std::hypot(end.position.x - start.position.x, end.position.y - start.position.y), 0.003) << dx0;
    EXPECT_LT(max_speed, t.speed_classes.still) << dx0;
    // the ball, not the drive, holds the figure up: it rests above its target
    EXPECT_GT(sim.rods(Team::Robot)[def].angle, cmd[def].angle + 0.2) << dx0;
    EXPECT_NEAR(end.position.z, t.ball.radius, 0.002) << "pressed onto the surface, not lifted";
  }
}

// The foot strikes the ball at its centre height (72-12-84): a full-speed
// kick never lifts it far. Seeded sweep of where the ball lies, how it
// rolls, and where in the swing the foot meets it.
TEST(Physics, AFullSpeedKickAtAnyPhaseOfTheSwingKeepsTheBallBelowFiveCentimetres) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> dx_of(-0.035, 0.06), dy_of(-0.012, 0.012), v_of(-1.0, 1.0),
      start_of(-1.6, -1.1);
  double highest = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RodRole role = static_cast<RodRole>(trial % kRodsPerTeam);
    const int k = static_cast<int>(role);
    sim.reset(trial);
    clear_the_field(sim);
    const double x = rod_x(t, Team::Robot, role), y = figure_y(t, role, 0, 0.0);
    const double start = start_of(rng);  // wound up behind, the foot above the ball
    sim.place_rod(Team::Robot, role, 0, start);
    const double vx = trial % 2 ? v_of(rng) : 0.0, vy = trial % 3 ? 0.0 : 0.3 * v_of(rng);
    sim.place_ball({x + dx_of(rng), y + dy_of(rng), t.ball.radius}, {vx, vy, 0},
                   rolling_spin(vx, vy, t.ball.radius));
    RodCommands cmd = figures_up();
    cmd[k] = RodCommand{};
    cmd[k].angle = start + 2.8;  // full speed and torque through the ball
    double h = 0;
    for (int i = 0; i < 25; ++i) {
      sim.write(cmd);
      if (std::abs(sim.ball().position.x) < t.field.length / 2) h = std::max(h, sim.ball().position.z);
    }
    highest = std::max(highest, h);
  }
  EXPECT_LT(highest, 0.05);
}

// KickLeft/KickRight hit the ball 10 mm off-centre (thesis §3.2): the
// rounded foot deflects it sideways, away from the foot's centre.
TEST(Physics, AnOffCentreHitDeflectsTheBallSideways) {
  for (double side : {1.0, -1.0}) {
    SimTable sim(quiet_sim_config());
    const TableConfig& t = sim.table();
    const RodRole role = RodRole::Midfield;
    const int mid = static_cast<int>(role);
    clear_the_field(sim);
    const double x = rod_x(t, Team::Robot, role), y = figure_y(t, role, 2, 0.0);
    sim.place_rod(Team::Robot, role, 0, -1.2);
    sim.place_ball({x + 0.01, y + side * 0.01, t.ball.radius});
    RodCommands cmd = figures_up();
    cmd[mid] = RodCommand{};
    cmd[mid].angle = 1.2;
    double angle = 0;
    for (int i = 0; i < 6; ++i) {
      sim.write(cmd);
      const BallState b = sim.ball();
      if (b.velocity.x > 1.0) angle = std::atan2(b.velocity.y, b.velocity.x);
    }
    EXPECT_GT(side * angle, 10.0 * std::numbers::pi / 180) << "side " << side;
    EXPECT_LT(side * angle, 45.0 * std::numbers::pi / 180) << "side " << side;
  }
}

TEST(Physics, GoalsAreDetectedAtBothEnds) {
  for (double dir : {1.0, -1.0}) {
    SimTable sim(quiet_sim_config());
    const double r = sim.table().ball.radius;
    clear_the_field(sim);
    sim.place_ball({dir * 0.4, 0.03, r}, {dir * 1.5, 0, 0}, rolling_spin(dir * 1.5, 0, r));
    for (int i = 0; i < 50 && sim.goal() == GoalEvent::None; ++i) sim.write(figures_up());
    EXPECT_EQ(sim.goal(), dir > 0 ? GoalEvent::RobotScored : GoalEvent::OpponentScored);
  }
}

TEST(Physics, ABallBesideTheGoalMouthIsNoGoal) {
  SimTable sim(quiet_sim_config());
  const double r = sim.table().ball.radius;
  clear_the_field(sim);
  sim.place_ball({0.4, 0.2, r}, {1.5, 0, 0}, rolling_spin(1.5, 0, r));
  for (int i = 0; i < 50; ++i) sim.write(figures_up());
  EXPECT_EQ(sim.goal(), GoalEvent::None);
  EXPECT_FALSE(sim.ball_out_of_play());
}

// A hard plastic ball on a hard field barely gives: pressed with 100 N (a
// figure at full torque) it sinks under a millimetre, and stores too little
// to jump when the press lets go (MuJoCo's default impedance: 2.8 mm, and a
// spring that throws the ball up)
TEST(Physics, ABallPressedHardIntoTheFieldSinksUnderAMillimetreAndDoesNotJumpWhenReleased) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  clear_the_field(sim);
  const double r = t.ball.radius;
  sim.place_ball({0.1, 0.05, r});
  mjData* d = sim.data();
  const int body = mj_name2id(sim.model(), mjOBJ_BODY, "ball");
  d->xfrc_applied[6 * body + 2] = -100.0;
  for (int i = 0; i < 10; ++i) sim.write(figures_up());
  const double sunk = r - sim.ball().position.z;
  EXPECT_GT(sunk, 0.0);
  EXPECT_LT(sunk, 0.001);
  sim.data()->xfrc_applied[6 * body + 2] = 0.0;
  double highest = 0;
  for (int i = 0; i < 10; ++i) {
    sim.write(figures_up());
    highest = std::max(highest, sim.ball().position.z);
  }
  EXPECT_LT(highest, r + 0.0005);
}

// SPEC §1: a German "Soccer" table's raised corners and side strips, so that
// no ball rests dead in a corner or against a wall
TEST(Physics, TheRaisedBorderIsWhereTheTableConfigPutsIt) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  clear_the_field(sim);
  const double L = t.field.length, W = t.field.width;
  // open field, the foot of a ramp, up a ramp, near a corner, on a strip
  for (auto [x, y] : {std::pair{0.1, 0.05}, {0.45, 0.25}, {-0.55, -0.25}, {0.57, -0.31}, {-0.57, 0.31},
                      {0.0, 0.3215}, {0.3, -0.32}}) {
    sim.place_ball({x, y, t.rest_height(x, y)});
    sim.write(figures_up());
    EXPECT_NEAR(sim.ball().position.z, t.rest_height(x, y), 3e-4) << "at " << x << ", " << y;
  }
  EXPECT_EQ(t.raised(0.0, 0.0), 0.0);
  EXPECT_GT(t.raised(L / 2 - 0.02, W / 2 - 0.02), 0.8 * t.field.corner_ramp_height);
}

TEST(Physics, ABallLeftInACornerRollsOutOfIt) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  clear_the_field(sim);
  const double L = t.field.length, W = t.field.width, r = t.ball.radius;
  for (auto [ex, sy] : {std::pair{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {-1.0, -1.0}}) {
    const double x = ex * (L / 2 - r - 0.001), y = sy * (W / 2 - r - 0.001);
    sim.place_ball({x, y, t.rest_height(x, y)});
    for (int i = 0; i < 150; ++i) sim.write(figures_up());
    const Vec3 p = sim.ball().position;
    EXPECT_LT(t.raised(p.x, p.y), 0.1 * t.field.corner_ramp_height) << "still in the corner " << x << ", " << y;
    EXPECT_LT(std::abs(p.y), std::abs(y) - 0.05) << "did not roll towards the middle from " << x << ", " << y;
  }
}

TEST(Physics, ABallRestingAgainstASideWallRollsOffIt) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  clear_the_field(sim);
  const double W = t.field.width, r = t.ball.radius;
  for (double s : {1.0, -1.0}) {
    const double y = s * (W / 2 - r - 0.0005);
    sim.place_ball({0.0, y, t.rest_height(0.0, y)});
    for (int i = 0; i < 100; ++i) sim.write(figures_up());
    EXPECT_LT(std::abs(sim.ball().position.y), std::abs(y) - 0.01) << "side " << s;
  }
}

TEST(Physics, SlideNeverLeavesItsTravel) {
  // joint limits are soft constraints: allow half a millimetre
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  RodCommands cmd{};
  for (int k = 0; k < 150; ++k) {
    if (k % 7 == 0)
      for (int i = 0; i < kRodsPerTeam; ++i) {
        cmd[i].slide = u(rng) * t.rods[i].travel;  // up to 3× beyond the travel
        cmd[i].angle = u(rng);
      }
    sim.write(cmd);
    RodStates rods = sim.rods(Team::Robot);
    for (int i = 0; i < kRodsPerTeam; ++i)
      ASSERT_LE(std::abs(rods[i].slide), t.rods[i].travel + 5e-4) << "rod " << i << " at cycle " << k;
  }
}

TEST(Physics, DriveForceNeverExceedsTheCommandedTorqueLimit) {
  SimTable sim(quiet_sim_config());
  const int att = static_cast<int>(RodRole::Attacker);
  RodCommands cmd{};
  cmd[att].angle = 3.0;
  cmd[att].torque_limit = 0.05;
  int act = mj_name2id(sim.model(), mjOBJ_ACTUATOR, "robot_attacker_hinge");
  ASSERT_GE(act, 0);
  for (int k = 0; k < 20; ++k) {
    sim.write(cmd);
    EXPECT_LE(std::abs(sim.data()->actuator_force[act]), 0.05 + 1e-9);
  }
  // with so little torque the rod turns slowly: well short of its target
  EXPECT_LT(sim.rods(Team::Robot)[att].angle, 3.0);
}

// The drive never turns the rod faster than the motor's top speed (the
// rotary speed limit): not even when a torque-limited action before left
// its reference far from the rod, and full torque is then given back.
TEST(Physics, ARodNeverTurnsFasterThanItsMotorsTopSpeed) {
  SimTable sim(quiet_sim_config());
  const TableConfig& t = sim.table();
  const int att = static_cast<int>(RodRole::Attacker);
  RodCommands cmd = figures_up();
  cmd[att] = RodCommand{};
  cmd[att].angle = 3 * 2 * std::numbers::pi;  // three turns on, with too little torque to follow
  cmd[att].torque_limit = 0.02;
  for (int k = 0; k < 25; ++k) sim.write(cmd);
  ASSERT_LT(sim.rods(Team::Robot)[att].angle, std::numbers::pi) << "the rod followed";
  cmd[att].torque_limit = std::numeric_limits<double>::infinity();
  const int dof = sim.model()->jnt_dofadr[mj_name2id(sim.model(), mjOBJ_JOINT, "robot_attacker_hinge")];
  double fastest = 0;
  for (int k = 0; k < 100; ++k) {
    sim.write(cmd);
    fastest = std::max(fastest, std::abs(sim.data()->qvel[dof]));
  }
  // (the drive sees the speed at the start of a step: one step at full
  // torque adds a few rad/s; without the limit it reached 270 rad/s)
  EXPECT_LE(fastest, 1.1 * t.rotary.speed);
  EXPECT_NEAR(sim.rods(Team::Robot)[att].angle, cmd[att].angle, 0.05) << "the rod arrives all the same";
}

TEST(Physics, FiguresCollideWithTheBallOnly) {
  SimTable sim(quiet_sim_config());
  const mjModel* m = sim.model();
  int ball = mj_name2id(m, mjOBJ_GEOM, "ball");
  auto collide = [&](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  int figures = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == ball) continue;
    EXPECT_TRUE(collide(g, ball)) << mj_id2name(m, mjOBJ_GEOM, g);
    for (int h = g + 1; h < m->ngeom; ++h)
      if (h != ball) {
        EXPECT_FALSE(collide(g, h)) << mj_id2name(m, mjOBJ_GEOM, g) << " / " << mj_id2name(m, mjOBJ_GEOM, h);
      }
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name && std::string(name).find("_figure") != std::string::npos) ++figures;
  }
  EXPECT_EQ(figures, 2 * 4 * (1 + 2 + 5 + 3)) << "a foot, a leg and the foot's two flat ends per figure";
}

}  // namespace
}  // namespace kicker
