// Geometry of the shipped table (SPEC §1): rod and figure positions, slide
// values, bands, y-regions, speed classes and the robot/opponent mirror.
#include "kicker/env/world/geometry.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>

#include "world_test_util.h"

namespace kicker {
namespace {

constexpr double kTol = 1e-12;

const TableConfig& table() {
  static const TableConfig t = TableConfig::load(test::config_path("table.json"));
  return t;
}

// ---- rods and figures --------------------------------------------------------

TEST(Geometry, RobotRodXIsTheConfiguredX) {
  const TableConfig& t = table();
  EXPECT_NEAR(rod_x(t, Team::Robot, RodRole::Goalkeeper), -0.525, kTol);
  EXPECT_NEAR(rod_x(t, Team::Robot, RodRole::Defender), -0.375, kTol);
  EXPECT_NEAR(rod_x(t, Team::Robot, RodRole::Midfield), -0.075, kTol);
  EXPECT_NEAR(rod_x(t, Team::Robot, RodRole::Attacker), 0.225, kTol);
}

TEST(Geometry, OpponentRodXIsMirrored) {
  const TableConfig& t = table();
  EXPECT_NEAR(rod_x(t, Team::Opponent, RodRole::Goalkeeper), 0.525, kTol);
  EXPECT_NEAR(rod_x(t, Team::Opponent, RodRole::Defender), 0.375, kTol);
  EXPECT_NEAR(rod_x(t, Team::Opponent, RodRole::Midfield), 0.075, kTol);
  EXPECT_NEAR(rod_x(t, Team::Opponent, RodRole::Attacker), -0.225, kTol);
}

TEST(Geometry, RodsOfBothTeamsInterleaveAlongTheTable) {
  // world-frame order from the robot's goal: G D a M m A d g (lower case: opponent)
  const TableConfig& t = table();
  std::array<double, 8> xs = {
      rod_x(t, Team::Robot, RodRole::Goalkeeper),  rod_x(t, Team::Robot, RodRole::Defender),
      rod_x(t, Team::Opponent, RodRole::Attacker), rod_x(t, Team::Robot, RodRole::Midfield),
      rod_x(t, Team::Opponent, RodRole::Midfield), rod_x(t, Team::Robot, RodRole::Attacker),
      rod_x(t, Team::Opponent, RodRole::Defender), rod_x(t, Team::Opponent, RodRole::Goalkeeper)};
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_LT(xs[i - 1], xs[i]) << "rod " << i;
}

TEST(Geometry, MidfieldFiguresAtSlideZeroSpanMinus024To024) {
  const TableConfig& t = table();
  const std::array<double, 5> expected = {-0.24, -0.12, 0.0, 0.12, 0.24};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(figure_y(t, RodRole::Midfield, i, 0.0), expected[static_cast<std::size_t>(i)], kTol)
        << "figure " << i;
}

TEST(Geometry, FiguresAreCentredOnEveryRod) {
  const TableConfig& t = table();
  EXPECT_NEAR(figure_y(t, RodRole::Goalkeeper, 0, 0.0), 0.0, kTol);
  EXPECT_NEAR(figure_y(t, RodRole::Defender, 0, 0.0), -0.12, kTol);
  EXPECT_NEAR(figure_y(t, RodRole::Defender, 1, 0.0), 0.12, kTol);
  EXPECT_NEAR(figure_y(t, RodRole::Attacker, 0, 0.0), -0.205, kTol);
  EXPECT_NEAR(figure_y(t, RodRole::Attacker, 1, 0.0), 0.0, kTol);
  EXPECT_NEAR(figure_y(t, RodRole::Attacker, 2, 0.0), 0.205, kTol);
}

TEST(Geometry, FiguresShiftWithTheSlide) {
  const TableConfig& t = table();
  for (double s : {-0.058, -0.02, 0.03, 0.058})
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(figure_y(t, RodRole::Midfield, i, s), figure_y(t, RodRole::Midfield, i, 0.0) + s, kTol)
          << "figure " << i << " slide " << s;
}

TEST(Geometry, SlideForPutsTheFigureAtTheTarget) {
  const TableConfig& t = table();
  EXPECT_NEAR(slide_for(t, RodRole::Midfield, 2, 0.03), 0.03, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Midfield, 4, 0.26), 0.02, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Defender, 0, -0.2), -0.08, kTol);
  double s = slide_for(t, RodRole::Attacker, 2, 0.15);
  EXPECT_NEAR(figure_y(t, RodRole::Attacker, 2, s), 0.15, kTol);
}

TEST(Geometry, SlideForClampsToTheTravel) {
  const TableConfig& t = table();
  EXPECT_NEAR(slide_for(t, RodRole::Midfield, 2, 0.2), 0.058, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Midfield, 2, -0.2), -0.058, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Goalkeeper, 0, 0.3), 0.095, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Goalkeeper, 0, -0.3), -0.095, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Defender, 1, 0.34), 0.178, kTol);
  EXPECT_NEAR(slide_for(t, RodRole::Attacker, 0, 0.34), 0.09, kTol);
}

TEST(Geometry, FigureForPicksTheNearestFigureThatCanReach) {
  const TableConfig& t = table();
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.0), 2);
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.13), 3);
  EXPECT_EQ(figure_for(t, RodRole::Midfield, -0.25), 0);
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.3), 4);
  EXPECT_EQ(figure_for(t, RodRole::Defender, 0.01), 1);
  EXPECT_EQ(figure_for(t, RodRole::Defender, -0.01), 0);
  EXPECT_EQ(figure_for(t, RodRole::Goalkeeper, 0.25), 0);
}

TEST(Geometry, FigureForPrefersThePreferredFigureWhenItCanReach) {
  const TableConfig& t = table();
  // both defender figures reach y in [-0.058, 0.058]: the preferred one wins
  // even where the other figure is nearer
  EXPECT_EQ(figure_for(t, RodRole::Defender, 0.05), 1);
  EXPECT_EQ(figure_for(t, RodRole::Defender, 0.05, 0), 0);
  EXPECT_EQ(figure_for(t, RodRole::Defender, -0.05), 0);
  EXPECT_EQ(figure_for(t, RodRole::Defender, -0.05, 1), 1);
  // midfield figure 2 reaches up to 0.058
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.055, 2), 2);
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.065, 2), 3);
}

TEST(Geometry, FigureForIgnoresAPreferredFigureThatCannotReach) {
  const TableConfig& t = table();
  EXPECT_EQ(figure_for(t, RodRole::Defender, 0.1, 0), 1);   // figure 0 reaches up to 0.058
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.1, 0), 3);
  EXPECT_EQ(figure_for(t, RodRole::Attacker, -0.2, 2), 0);
}

TEST(Geometry, FigureForIgnoresAnInvalidPreference) {
  const TableConfig& t = table();
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.12, 7), 3);
  EXPECT_EQ(figure_for(t, RodRole::Midfield, 0.12, -1), 3);
  EXPECT_EQ(figure_for(t, RodRole::Goalkeeper, 0.0, 1), 0);
}

TEST(Geometry, FigureForPicksTheNearestWhenNoFigureCanReach) {
  const TableConfig& t = table();
  // attacker figures reach [-0.295, -0.115], [-0.09, 0.09], [0.115, 0.295]
  EXPECT_EQ(figure_for(t, RodRole::Attacker, 0.095), 1);
  EXPECT_EQ(figure_for(t, RodRole::Attacker, 0.11), 2);
  EXPECT_EQ(figure_for(t, RodRole::Attacker, -0.11), 0);
  EXPECT_EQ(figure_for(t, RodRole::Goalkeeper, 0.3), 0);
}

TEST(Geometry, RodReachIsBetween5And9Centimetres) {
  double r = rod_reach(table());
  EXPECT_GT(r, 0.05);
  EXPECT_LT(r, 0.09);
}

TEST(Geometry, RodReachCoversTheLockBands) {
  EXPECT_GT(rod_reach(table()), table().bands.lock_outer);
}

// ---- bands -------------------------------------------------------------------

TEST(Geometry, BandIsKickableWithinTwoCentimetres) {
  const TableConfig& t = table();
  EXPECT_EQ(band_of(t, 0.0), Band::Kickable);
  EXPECT_EQ(band_of(t, 0.019), Band::Kickable);
  EXPECT_EQ(band_of(t, -0.019), Band::Kickable);
  EXPECT_EQ(band_of(t, t.bands.kickable), Band::Kickable);
  EXPECT_EQ(band_of(t, -t.bands.kickable), Band::Kickable);
}

TEST(Geometry, BandAheadOfTheKickableBandIsPositiveLock) {
  const TableConfig& t = table();
  EXPECT_EQ(band_of(t, t.bands.kickable + 1e-4), Band::PositiveLock);
  EXPECT_EQ(band_of(t, 0.5 * (t.bands.kickable + t.bands.lock_outer)), Band::PositiveLock);
  EXPECT_EQ(band_of(t, t.bands.lock_outer), Band::PositiveLock);
}

TEST(Geometry, BandBehindTheKickableBandIsNegativeLock) {
  const TableConfig& t = table();
  EXPECT_EQ(band_of(t, -t.bands.kickable - 1e-4), Band::NegativeLock);
  EXPECT_EQ(band_of(t, -0.5 * (t.bands.kickable + t.bands.lock_outer)), Band::NegativeLock);
  EXPECT_EQ(band_of(t, -t.bands.lock_outer), Band::NegativeLock);
}

TEST(Geometry, BandBeyondTheLockBandsIsNone) {
  const TableConfig& t = table();
  EXPECT_EQ(band_of(t, t.bands.lock_outer + 1e-4), Band::None);
  EXPECT_EQ(band_of(t, -t.bands.lock_outer - 1e-4), Band::None);
  EXPECT_EQ(band_of(t, 0.3), Band::None);
  EXPECT_EQ(band_of(t, -0.3), Band::None);
}

TEST(Geometry, BandNames) {
  EXPECT_STREQ(band_name(Band::None), "None");
  EXPECT_STREQ(band_name(Band::NegativeLock), "NegativeLock");
  EXPECT_STREQ(band_name(Band::Kickable), "Kickable");
  EXPECT_STREQ(band_name(Band::PositiveLock), "PositiveLock");
}

// ---- regions -----------------------------------------------------------------

TEST(Geometry, FiveRegionsOfWidth0136CoverTheField) {
  const TableConfig& t = table();
  const RodRole m = RodRole::Midfield;
  EXPECT_EQ(region_of(t, m, 0.0), Region::Middle);
  EXPECT_EQ(region_of(t, m, 0.067), Region::Middle);
  EXPECT_EQ(region_of(t, m, -0.067), Region::Middle);
  EXPECT_EQ(region_of(t, m, 0.069), Region::Left0);
  EXPECT_EQ(region_of(t, m, 0.203), Region::Left0);
  EXPECT_EQ(region_of(t, m, 0.205), Region::Left1);
  EXPECT_EQ(region_of(t, m, 0.34), Region::Left1);
  EXPECT_EQ(region_of(t, m, -0.069), Region::Right0);
  EXPECT_EQ(region_of(t, m, -0.203), Region::Right0);
  EXPECT_EQ(region_of(t, m, -0.205), Region::Right1);
  EXPECT_EQ(region_of(t, m, -0.34), Region::Right1);
}

TEST(Geometry, RegionsAreTheSameForEveryOutfieldRod) {
  const TableConfig& t = table();
  for (RodRole r : {RodRole::Defender, RodRole::Attacker}) {
    EXPECT_EQ(region_of(t, r, 0.3), Region::Left1);
    EXPECT_EQ(region_of(t, r, 0.1), Region::Left0);
    EXPECT_EQ(region_of(t, r, 0.0), Region::Middle);
    EXPECT_EQ(region_of(t, r, -0.1), Region::Right0);
    EXPECT_EQ(region_of(t, r, -0.3), Region::Right1);
  }
}

TEST(Geometry, GoalkeeperFoldsOuterRegionsIntoTheInnerOnes) {
  const TableConfig& t = table();
  const RodRole g = RodRole::Goalkeeper;
  EXPECT_EQ(region_of(t, g, 0.3), Region::Left0);
  EXPECT_EQ(region_of(t, g, 0.205), Region::Left0);
  EXPECT_EQ(region_of(t, g, 0.1), Region::Left0);
  EXPECT_EQ(region_of(t, g, 0.0), Region::Middle);
  EXPECT_EQ(region_of(t, g, -0.1), Region::Right0);
  EXPECT_EQ(region_of(t, g, -0.205), Region::Right0);
  EXPECT_EQ(region_of(t, g, -0.3), Region::Right0);
}

TEST(Geometry, RegionOffTheFieldIsNullopt) {
  const TableConfig& t = table();
  for (RodRole r : {RodRole::Goalkeeper, RodRole::Midfield}) {
    EXPECT_EQ(region_of(t, r, 0.341), std::nullopt);
    EXPECT_EQ(region_of(t, r, -0.341), std::nullopt);
    EXPECT_EQ(region_of(t, r, 1.0), std::nullopt);
  }
}

TEST(Geometry, RegionNames) {
  EXPECT_STREQ(region_name(Region::Right1), "Right1");
  EXPECT_STREQ(region_name(Region::Right0), "Right0");
  EXPECT_STREQ(region_name(Region::Middle), "Middle");
  EXPECT_STREQ(region_name(Region::Left0), "Left0");
  EXPECT_STREQ(region_name(Region::Left1), "Left1");
}

// ---- speed classes -------------------------------------------------------------

TEST(Geometry, SpeedClassThresholdsAre003And03And13) {
  const TableConfig& t = table();
  EXPECT_EQ(speed_class(t, 0.0), SpeedClass::Still);
  EXPECT_EQ(speed_class(t, 0.0299), SpeedClass::Still);
  EXPECT_EQ(speed_class(t, 0.03), SpeedClass::Slow);
  EXPECT_EQ(speed_class(t, 0.299), SpeedClass::Slow);
  EXPECT_EQ(speed_class(t, 0.3), SpeedClass::Medium);
  EXPECT_EQ(speed_class(t, 1.299), SpeedClass::Medium);
  EXPECT_EQ(speed_class(t, 1.3), SpeedClass::Fast);
  EXPECT_EQ(speed_class(t, 10.0), SpeedClass::Fast);
}

TEST(Geometry, SpeedClassNames) {
  EXPECT_STREQ(speed_class_name(SpeedClass::Still), "Still");
  EXPECT_STREQ(speed_class_name(SpeedClass::Slow), "Slow");
  EXPECT_STREQ(speed_class_name(SpeedClass::Medium), "Medium");
  EXPECT_STREQ(speed_class_name(SpeedClass::Fast), "Fast");
}

// ---- mirror --------------------------------------------------------------------

TEST(Geometry, MirrorNegatesBothCoordinates) {
  Vec2 p = mirror({0.1, -0.2});
  EXPECT_DOUBLE_EQ(p.x, -0.1);
  EXPECT_DOUBLE_EQ(p.y, 0.2);
}

TEST(Geometry, MirrorIsItsOwnInverse) {
  Vec2 p{0.37, 0.11};
  Vec2 q = mirror(mirror(p));
  EXPECT_DOUBLE_EQ(q.x, p.x);
  EXPECT_DOUBLE_EQ(q.y, p.y);
}

TEST(Geometry, MirrorMapsARobotRodOntoTheOpponentRod) {
  const TableConfig& t = table();
  for (RodRole r : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    Vec2 robot{rod_x(t, Team::Robot, r), 0.05};
    EXPECT_NEAR(mirror(robot).x, rod_x(t, Team::Opponent, r), kTol) << rod_role_name(r);
  }
}

}  // namespace
}  // namespace kicker
