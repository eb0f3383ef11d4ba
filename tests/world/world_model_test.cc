// WorldModel: the robot's discrete facts from noisy camera frames and its own
// encoders, with hysteresis against 3 mm of noise (SPEC §3).
#include "kicker/env/world/world_model.h"

#include <gtest/gtest.h>

#include "world_test_util.h"

#include <cmath>
#include <random>

#include "kicker/env/world/geometry.h"

namespace kicker {
namespace {

using test::config_path;

class WorldModelTest : public ::testing::Test {
 protected:
  WorldModelTest()
      : table_(TableConfig::load(config_path("table.json"))),
        world_(table_, WorldModelConfig::load(config_path("world.json"))) {}

  // one 20 ms cycle with the ball seen at p (plus camera noise)
  void see(Vec2 p, double sigma = 0.003) {
    Observation o;
    time_ += 0.02;
    o.time = time_;
    o.ball_time = time_ - 0.02;
    std::normal_distribution<double> n(0.0, sigma);
    o.ball = Vec2{p.x + n(rng_), p.y + n(rng_)};
    o.rods = rods_;
    world_.update(o);
  }

  TableConfig table_;
  WorldModel world_;
  RodStates rods_{};
  std::mt19937 rng_{7};
  double time_ = 0;
};

TEST_F(WorldModelTest, AStillBallNearABandBoundaryDoesNotFlickerUnderCameraNoise) {
  const double x = rod_x(table_, Team::Robot, RodRole::Defender) + table_.bands.kickable + 0.001;
  for (int k = 0; k < 50; ++k) see({x, 0.1});
  Band first = world_.band(RodRole::Defender);
  int changes = 0;
  Band last = first;
  for (int k = 0; k < 2000; ++k) {
    see({x, 0.1});
    if (world_.band(RodRole::Defender) != last) ++changes;
    last = world_.band(RodRole::Defender);
  }
  EXPECT_LE(changes, 2) << "band flickered " << changes << " times in 2000 cycles";
}

TEST_F(WorldModelTest, AStillBallNearARegionBoundaryKeepsItsRegion) {
  const double x = rod_x(table_, Team::Robot, RodRole::Midfield);
  const double y = 0.5 * table_.regions.width + 0.001;  // Middle | Left0
  for (int k = 0; k < 50; ++k) see({x, y});
  int changes = 0;
  Region last = world_.region(RodRole::Midfield);
  for (int k = 0; k < 2000; ++k) {
    see({x, y});
    if (world_.region(RodRole::Midfield) != last) ++changes;
    last = world_.region(RodRole::Midfield);
  }
  EXPECT_LE(changes, 2);
}

TEST_F(WorldModelTest, AStillBallStaysInTheStillSpeedClass) {
  const double x = rod_x(table_, Team::Robot, RodRole::Attacker);
  for (int k = 0; k < 50; ++k) see({x, 0.0});
  int not_still = 0;
  for (int k = 0; k < 2000; ++k) {
    see({x, 0.0});
    not_still += world_.situation().speed != SpeedClass::Still;
  }
  EXPECT_LE(not_still, 20) << "a still ball left the Still class in " << not_still << " of 2000 cycles";
}

TEST_F(WorldModelTest, ASlowBallInARobotBandIsControlledByThatRod) {
  const double x = rod_x(table_, Team::Robot, RodRole::Defender) + 0.5 * (table_.bands.kickable + table_.bands.lock_outer);
  for (int k = 0; k < 30; ++k) see({x, 0.1 - 0.002 * k});  // 0.1 m/s along the rod
  const Situation& s = world_.situation();
  EXPECT_EQ(s.controller, Controller::Robot);
  EXPECT_EQ(s.rod, RodRole::Defender);
  EXPECT_EQ(s.band, Band::PositiveLock);
  EXPECT_EQ(s.speed, SpeedClass::Slow);
  EXPECT_FALSE(s.locked);
}

TEST_F(WorldModelTest, AStillBallUnderATiltedFigureIsLocked) {
  const RodRole d = RodRole::Defender;
  const double fy = figure_y(table_, d, 1, 0.0);
  rods_[static_cast<int>(d)].angle = 0.84;  // tilted forwards, its toe on the ball ahead
  const double x = rod_x(table_, Team::Robot, d) + 0.047;
  for (int k = 0; k < 40; ++k) see({x, fy});
  EXPECT_TRUE(world_.situation().locked);
  EXPECT_EQ(world_.situation().band, Band::PositiveLock);
  // the same ball with the figure hanging down is only still
  rods_[static_cast<int>(d)].angle = 0.0;
  see({x, fy});
  EXPECT_FALSE(world_.situation().locked);
  EXPECT_EQ(world_.situation().speed, SpeedClass::Still);
}

TEST_F(WorldModelTest, AStillBallAtAnOpponentRodIsTheOpponents) {
  const double x = rod_x(table_, Team::Opponent, RodRole::Attacker) + 0.01;
  for (int k = 0; k < 30; ++k) see({x, 0.05});
  EXPECT_EQ(world_.situation().controller, Controller::Opponent);
  EXPECT_EQ(world_.situation().rod, RodRole::Attacker);
}

TEST_F(WorldModelTest, AFastBallBelongsToNobody) {
  const double x0 = rod_x(table_, Team::Robot, RodRole::Defender) + 0.3;
  for (int k = 0; k < 15; ++k) see({x0 - 0.04 * k, 0.0});  // 2 m/s
  EXPECT_EQ(world_.situation().speed, SpeedClass::Fast);
  EXPECT_EQ(world_.situation().controller, Controller::Nobody);
}

TEST_F(WorldModelTest, ABallBehindTheOpponentsGoalLineIsAGoalForTheRobot) {
  for (int k = 0; k < 10; ++k) see({0.5 * table_.field.length + table_.ball.radius + 0.02, 0.0}, 0.0);
  ASSERT_TRUE(world_.situation().goal_for.has_value());
  EXPECT_EQ(*world_.situation().goal_for, Team::Robot);
}

TEST_F(WorldModelTest, ABallThatVanishesIntoTheMouthIsAGoalOnceItHasBeenLostLongEnough) {
  // 2 m/s towards the robot's own goal, last seen 2 cm before the line
  const double x_last = -0.5 * table_.field.length + 0.02;
  for (int k = 10; k >= 0; --k) see({x_last + 0.04 * k, 0.03}, 0.0);
  ASSERT_FALSE(world_.situation().goal_for.has_value());
  Observation o;
  o.rods = rods_;
  bool goal = false;
  double lost_for = 0;
  for (int k = 0; k < 8 && !goal; ++k) {
    time_ += 0.02;
    lost_for += 0.02;
    o.time = time_;
    o.ball_time = time_ - 0.02;
    o.ball.reset();  // behind the line: out of the camera's view
    world_.update(o);
    goal = world_.situation().goal_for.has_value();
  }
  ASSERT_TRUE(goal);
  EXPECT_EQ(*world_.situation().goal_for, Team::Opponent);
  EXPECT_GE(lost_for, world_.config().goal_unseen);
}

TEST_F(WorldModelTest, ABallBouncingOffAPostIsNoGoal) {
  // 2 m/s into the opponent's goal mouth beside its post, the ball's edge
  // over the post: it turns back 15 mm before the line, never out of view,
  // while its prediction over the camera's latency runs past the line
  const double y = 0.5 * table_.field.goal_width - 0.009;
  const double x_turn = 0.5 * table_.field.length - 0.015;
  for (int k = 12; k >= 0; --k) {
    see({x_turn - 0.04 * k, y}, 0.0);
    EXPECT_FALSE(world_.situation().goal_for.has_value()) << "approaching, " << k << " frames before the post";
  }
  for (int k = 1; k <= 15; ++k) {
    see({x_turn - 0.02 * k, y}, 0.0);
    EXPECT_FALSE(world_.situation().goal_for.has_value()) << k << " frames after the post";
  }
}

TEST_F(WorldModelTest, ABallStruckBackJustBeforeTheLineIsNoGoal) {
  // 2.4 m/s into the middle of the opponent's mouth, struck back by the
  // goalkeeper's toe 18 mm before the line (a traced full-play case): the
  // frame of the hit lies 43 mm short of the filter's prediction, a surprise
  // it does not fuse, so its estimate runs on past the line while the camera
  // still sees the ball on the field
  const double x_last = 0.5 * table_.field.length - 0.023;
  for (int k = 8; k >= 0; --k) see({x_last - 0.048 * k, 0.0}, 0.0);
  const double x_turn = x_last + 0.005;
  for (int k = 0; k <= 15; ++k) {
    see({x_turn - 0.009 * k, 0.01 * k}, 0.0);
    EXPECT_FALSE(world_.situation().goal_for.has_value()) << k << " frames after the goalkeeper's hit";
  }
}

TEST_F(WorldModelTest, ABallRestingHalfInTheMouthIsNoGoal) {
  // its centre 12 mm behind the opponent's goal line: seen, not wholly in
  for (int k = 0; k < 50; ++k) {
    see({0.5 * table_.field.length + 0.012, 0.02});
    EXPECT_FALSE(world_.situation().goal_for.has_value()) << "frame " << k;
  }
}

TEST_F(WorldModelTest, TheActingFigureIsKeptWhileItCanStillReachTheBall) {
  // the defender's two figures both reach the middle of the table
  const RodRole m = RodRole::Defender;
  const double x = rod_x(table_, Team::Robot, m);
  for (int k = 0; k < 10; ++k) see({x, -0.05}, 0.0);
  ASSERT_EQ(world_.figure(m), 0);
  // now nearer to figure 1's centre, but figure 0 can still reach it
  for (int k = 0; k < 200; ++k) {
    see({x, 0.02});
    EXPECT_EQ(world_.figure(m), 0);
  }
}

TEST_F(WorldModelTest, WithoutFramesTheBallBecomesUnknown) {
  see({0.0, 0.0});
  Observation o;
  for (int k = 0; k < 20; ++k) {
    time_ += 0.02;
    o.time = time_;
    o.ball_time = time_ - 0.02;
    o.ball.reset();
    world_.update(o);
  }
  EXPECT_FALSE(world_.ball_known());
  EXPECT_FALSE(world_.situation().ball_known);
}

TEST(WorldModelConfigTest, AMissingKeyIsNamed) {
  std::string text = R"({"filter": {}, "hysteresis": {}, "lock": {}, "goal_margin": 0.01})";
  try {
    JsonConfig doc = JsonConfig::parse(text, "w.json");
    WorldModelConfig::read(doc.root());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("filter."), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
