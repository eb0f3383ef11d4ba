// Referee on a SimTable (robot rods held centred, the sim's default
// opponent): the ball out of view during startup, then MdpEnv's serve; a
// goal counted for or against, the ball out of view, served again after
// serve_delay; a ball at rest for stall_seconds, or out of play, served again.
#include "kicker/hardware/virtual_table/referee.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kicker/hardware/virtual_table/virtual_table.h"
#include "virtual_table_test_util.h"

namespace kicker {
namespace {

struct Game {
  explicit Game(double serve_delay = 1.0, double startup = 0.5, double stall = 4.0)
      : env(make_env(stall)), sim(env.sim), referee(env, serve_delay, startup) {
    sim.reset(1);
    referee.reset(9, sim);
  }
  static MdpEnvConfig make_env(double stall) {
    MdpEnvConfig e = test::shipped_virtual_table().env;
    e.stall_seconds = stall;
    return e;
  }
  void period() {
    sim.write(RodCommands{});
    referee.after_period(sim, stats);
  }
  // periods until `done` holds (true) or `max` pass (false)
  template <class F>
  bool until(F done, int max) {
    for (int i = 0; i < max; ++i) {
      period();
      if (done()) return true;
    }
    return false;
  }
  double radius() const { return sim.table().ball.radius; }

  MdpEnvConfig env;
  SimTable sim;
  Referee referee;
  VirtualTableStats stats;
};

TEST(Referee, KeepsTheBallOutOfViewDuringStartupThenServesWithinTheServeRanges) {
  Game g(1.0, 0.5);
  const double t0 = g.sim.time();
  for (int i = 0; i < 24; ++i) {
    g.period();
    EXPECT_GT(g.sim.ball().position.z, 5.0) << i;
    EXPECT_FALSE(g.referee.ball_in_play());
  }
  g.period();  // 0.5 s
  EXPECT_NEAR(g.sim.time() - t0, 0.5, 1e-9);
  EXPECT_EQ(g.stats.serves, 1);
  EXPECT_TRUE(g.referee.ball_in_play());
  const BallState b = g.sim.ball();
  const MdpEnvConfig::Serve& s = g.env.serve;
  EXPECT_NEAR(b.position.z, g.radius(), 1e-9);
  EXPECT_GE(b.position.x, s.x_lo);
  EXPECT_LE(b.position.x, s.x_hi);
  EXPECT_GE(b.position.y, s.y_lo);
  EXPECT_LE(b.position.y, s.y_hi);
  const double v = std::hypot(b.velocity.x, b.velocity.y);
  EXPECT_GE(v, s.speed_lo - 1e-9);
  EXPECT_LE(v, s.speed_hi + 1e-9);
}

TEST(Referee, TheSameSeedServesTheSameBall) {
  Game a, b;
  a.until([&] { return a.stats.serves == 1; }, 30);
  b.until([&] { return b.stats.serves == 1; }, 30);
  EXPECT_EQ(a.sim.ball().position.x, b.sim.ball().position.x);
  EXPECT_EQ(a.sim.ball().velocity.y, b.sim.ball().velocity.y);
}

TEST(Referee, CountsTheRobotsGoalAndServesAgainAfterServeDelay) {
  Game g(1.0, 0.0);
  g.period();
  ASSERT_EQ(g.stats.serves, 1);
  // rolling into the opponent's goal, behind its goalkeeper
  g.sim.place_ball({0.58, 0.0, g.radius()}, {1.0, 0, 0}, {0, 1.0 / g.radius(), 0});
  ASSERT_TRUE(g.until([&] { return g.stats.goals_for == 1; }, 25));
  const double t_goal = g.sim.time();
  EXPECT_EQ(g.stats.goals_against, 0);
  EXPECT_FALSE(g.referee.ball_in_play());
  EXPECT_EQ(g.sim.goal(), GoalEvent::None);  // cleared: counted once
  g.until([&] { return g.stats.serves == 2; }, 100);
  EXPECT_EQ(g.stats.serves, 2);
  EXPECT_NEAR(g.sim.time() - t_goal, 1.0, 1e-9);  // out of view until then
  EXPECT_EQ(g.stats.goals_for, 1);
  EXPECT_EQ(g.stats.stalls, 0);
}

TEST(Referee, CountsTheOpponentsGoalAgainstTheRobot) {
  Game g(0.2, 0.0);
  g.period();
  g.sim.place_ball({-0.58, 0.0, g.radius()}, {-1.0, 0, 0}, {0, -1.0 / g.radius(), 0});
  ASSERT_TRUE(g.until([&] { return g.stats.goals_against == 1; }, 25));
  EXPECT_EQ(g.stats.goals_for, 0);
  const double t_goal = g.sim.time();
  ASSERT_TRUE(g.until([&] { return g.stats.serves == 2; }, 20));
  EXPECT_NEAR(g.sim.time() - t_goal, 0.2, 1e-9);
}

TEST(Referee, ABallAtRestForStallSecondsIsServedAgain) {
  Game g(1.0, 0.0, 1.0);
  g.period();
  // at rest between the midfield rods, where no figure reaches
  g.sim.place_ball({0.0, 0.31, g.radius()});
  const double t0 = g.sim.time();
  ASSERT_TRUE(g.until([&] { return g.stats.stalls == 1; }, 80));
  EXPECT_NEAR(g.sim.time() - t0, 1.0, 0.03);
  EXPECT_EQ(g.stats.serves, 2);
  EXPECT_TRUE(g.referee.ball_in_play());
}

TEST(Referee, ABallAtRestThatTheRobotControlsIsNotServedAgain) {
  Game g(1.0, 0.0, 1.0);
  g.period();
  // at rest just ahead of the robot's attacker, under its middle figure (as MdpEnv: the robot plays it)
  g.sim.place_ball({0.225 + 0.03, 0.0, g.radius()});
  for (int k = 0; k < 100; ++k) g.period();  // 2 s, twice the stall time
  EXPECT_EQ(g.stats.stalls, 0);
  EXPECT_EQ(g.stats.serves, 1);
}

TEST(Referee, ABallOutOfPlayIsServedAgainAtOnce) {
  Game g(1.0, 0.0);
  g.period();
  g.sim.place_ball({0.0, 0.0, 0.6});  // above the table's box
  g.period();
  EXPECT_EQ(g.stats.stalls, 1);
  EXPECT_EQ(g.stats.serves, 2);
  EXPECT_LT(g.sim.ball().position.z, 0.1);
}

}  // namespace
}  // namespace kicker
