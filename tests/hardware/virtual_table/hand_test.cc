// The simulated person of the calibration routine: with the robot's figures
// all up it rolls the ball from a side wall across the field, within the
// configured speeds; with the kicking rod waiting wound up (the others up)
// it lays the ball still in front of it; with the figures down it does
// nothing.
#include "kicker/hardware/virtual_table/hand.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

struct Table {
  SimTable sim{SimConfig::load(data_path("configs/sim.json"))};
  HandConfig hand = HandConfig::load(data_path("configs/hand.json"));
  RodCommands commands{};
  // the robot's rods posed at `angles` and held there; the ball lying mid-field
  explicit Table(const std::array<double, kRodsPerTeam>& angles) {
    sim.set_opponent(std::make_shared<LiftedOpponent>());
    sim.reset(3);
    for (int i = 0; i < kRodsPerTeam; ++i) {
      sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0, angles[static_cast<std::size_t>(i)]);
      commands[static_cast<std::size_t>(i)] = RodCommand{0, angles[static_cast<std::size_t>(i)]};
    }
    sim.place_ball({0.1, 0.0, sim.table().ball.radius});
  }
  // `seconds` of periods, the hand acting after each; true once the ball was moved by it
  bool run(Hand& h, double seconds) {
    const int before = h.rolls() + h.laid();
    for (int k = 0; k < static_cast<int>(std::lround(seconds / sim.config().control_period)); ++k) {
      sim.write(commands);
      h.after_period(sim);
      if (h.rolls() + h.laid() > before) return true;
    }
    return false;
  }
};

constexpr double kUp = 0.5 * std::numbers::pi;

TEST(Hand, WithTheFiguresUpItRollsTheBallFromASideWallAcrossTheField) {
  Table t({kUp, kUp, kUp, kUp});
  Hand hand(t.hand, 5);
  ASSERT_TRUE(t.run(hand, t.hand.settle + 0.1));
  EXPECT_EQ(hand.rolls(), 1);
  const BallState b = t.sim.ball();
  const double edge = 0.5 * t.sim.table().field.width - t.sim.table().field.side_strip_width;
  EXPECT_GT(std::abs(b.position.y), edge - t.hand.edge_gap - 0.05);  // at most a period's roll from the wall
  EXPECT_LT(b.position.y * b.velocity.y, 0.0);                      // into the field
  const double speed = std::hypot(b.velocity.x, b.velocity.y);
  EXPECT_GT(speed, 0.9 * t.hand.speed_range[0]);
  EXPECT_LT(speed, t.hand.speed_range[1]);
}

TEST(Hand, WithTheKickingRodWoundUpItLaysTheBallStillInFrontOfIt) {
  Table t({-1.2, kUp, kUp, kUp});  // configs/hand.json place.wound_angle
  Hand hand(t.hand, 5);
  ASSERT_TRUE(t.run(hand, t.hand.place.wait + 0.1));
  EXPECT_EQ(hand.laid(), 1);
  EXPECT_EQ(hand.rolls(), 0);
  const BallState b = t.sim.ball();
  EXPECT_NEAR(b.position.x, rod_x(t.sim.table(), Team::Robot, RodRole::Goalkeeper) + t.hand.place.dx, 0.005);
  EXPECT_LT(std::hypot(b.velocity.x, b.velocity.y), 0.05);
}

TEST(Hand, WithTheFiguresDownItDoesNothing) {
  Table t({0, 0, 0, 0});
  Hand hand(t.hand, 5);
  EXPECT_FALSE(t.run(hand, 3.0));
}

}  // namespace
}  // namespace kicker
