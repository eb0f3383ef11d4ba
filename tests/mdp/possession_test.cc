// The time-of-possession rule: where each team's zones are, how long each
// may be held, where the ball goes after a violation, and the clock.
#include "kicker/env/mdp/possession.h"

#include <gtest/gtest.h>

#include "../world/world_test_util.h"

#include "kicker/env/world/geometry.h"

namespace kicker {
namespace {

TableConfig table() { return TableConfig::load(test::config_path("table.json")); }

TEST(Possession, EveryRodAxisLiesInItsTeamsZoneAndGoalkeeperAndDefenderAreOne) {
  const TableConfig t = table();
  for (Team team : {Team::Robot, Team::Opponent})
    for (RodRole rod : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
      std::optional<PossessionZone> z = possession_zone(t, rod_x(t, team, rod));
      ASSERT_TRUE(z.has_value()) << rod_role_name(rod);
      EXPECT_EQ(z->team, team);
      EXPECT_EQ(z->rod, rod == RodRole::Goalkeeper ? RodRole::Defender : rod);
    }
  // between the goalkeeper and the defender the ball stays in that one zone
  const double between = 0.5 * (rod_x(t, Team::Robot, RodRole::Goalkeeper) + rod_x(t, Team::Robot, RodRole::Defender));
  EXPECT_EQ(possession_zone(t, between), (PossessionZone{Team::Robot, RodRole::Defender}));
}

TEST(Possession, TheZonesOfTheTwoTeamsDoNotMeetAndTheBallBetweenThemIsNobodys) {
  const TableConfig t = table();
  // midway between neighbouring rods of the two teams
  const double x = 0.5 * (rod_x(t, Team::Robot, RodRole::Midfield) + rod_x(t, Team::Opponent, RodRole::Midfield));
  EXPECT_FALSE(possession_zone(t, x).has_value());
  const double reach = rod_reach(t);
  for (RodRole rod : {RodRole::Midfield, RodRole::Attacker}) {
    EXPECT_EQ(possession_zone(t, rod_x(t, Team::Robot, rod) + 0.99 * reach)->team, Team::Robot);
    EXPECT_EQ(possession_zone(t, rod_x(t, Team::Opponent, rod) - 0.99 * reach)->team, Team::Opponent);
  }
  // the robot's attacker and the opponent's defender, the closest pair
  EXPECT_LT(rod_x(t, Team::Robot, RodRole::Attacker) + reach, rod_x(t, Team::Opponent, RodRole::Defender) - reach);
}

TEST(Possession, TenSecondsOnTheFiveManRodFifteenOnTheOthers) {
  PossessionRule r;
  EXPECT_EQ(possession_limit(r, {Team::Robot, RodRole::Midfield}), 10.0);
  EXPECT_EQ(possession_limit(r, {Team::Robot, RodRole::Attacker}), 15.0);
  EXPECT_EQ(possession_limit(r, {Team::Opponent, RodRole::Defender}), 15.0);
}

TEST(Possession, AfterTheAttackerTheBallGoesToTheOpponentsDefenderOtherwiseToItsMidfield) {
  EXPECT_EQ(possession_given_to({Team::Robot, RodRole::Attacker}), (PossessionZone{Team::Opponent, RodRole::Defender}));
  EXPECT_EQ(possession_given_to({Team::Robot, RodRole::Midfield}), (PossessionZone{Team::Opponent, RodRole::Midfield}));
  EXPECT_EQ(possession_given_to({Team::Robot, RodRole::Defender}), (PossessionZone{Team::Opponent, RodRole::Midfield}));
  EXPECT_EQ(possession_given_to({Team::Opponent, RodRole::Attacker}), (PossessionZone{Team::Robot, RodRole::Defender}));
}

TEST(Possession, TheClockRunsWhileTheBallStaysInOneZoneAndRestartsInTheNext) {
  const TableConfig t = table();
  PossessionClock c;
  const double mid = rod_x(t, Team::Robot, RodRole::Midfield), att = rod_x(t, Team::Robot, RodRole::Attacker);
  c.update(t, 1.0, mid);
  c.update(t, 3.0, mid + 0.01);
  EXPECT_DOUBLE_EQ(c.held(3.0), 2.0);
  c.update(t, 3.5, att);
  EXPECT_DOUBLE_EQ(c.held(3.5), 0.0);
  EXPECT_DOUBLE_EQ(c.held(4.0), 0.5);
  c.reset();
  EXPECT_EQ(c.held(4.0), 0.0);
}

TEST(Possession, TheRobotStopsHoldingTheBallShootMarginBeforeItsTimeIsUp) {
  const TableConfig t = table();
  PossessionRule r;  // 10 s on the midfield, 3 s margin
  PossessionClock c;
  c.update(t, 0.0, rod_x(t, Team::Robot, RodRole::Midfield));
  EXPECT_TRUE(may_hold(r, c, 6.9));
  EXPECT_FALSE(may_hold(r, c, 7.0));
  // the opponent's time is not the robot's concern; nor is a rule that is off
  c.update(t, 7.0, rod_x(t, Team::Opponent, RodRole::Midfield));
  EXPECT_TRUE(may_hold(r, c, 20.0));
  c.update(t, 20.0, rod_x(t, Team::Robot, RodRole::Midfield));
  r.enabled = false;
  EXPECT_TRUE(may_hold(r, c, 40.0));
}

}  // namespace
}  // namespace kicker
