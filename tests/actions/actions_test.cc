// The atomic actions (thesis chapter 3) as controllers: the turn helpers,
// the "move aside, turn, move back" manoeuvre, and the promise that no
// action ever commands beyond the rod's travel or drive limits.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <functional>
#include <filesystem>

#include "../world/world_test_util.h"

#include <cmath>
#include <memory>
#include <random>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <array>
#include <vector>

#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/kick_actions.h"
#include "kicker/env/actions/lock_actions.h"
#include "kicker/env/actions/pass_actions.h"
#include "kicker/env/actions/rod_motion.h"
#include "kicker/env/world/geometry.h"

namespace kicker {
namespace {

using test::config_path;

TEST(RodMotion, AngleAheadTurnsTheAskedWayToTheSameAngleModTwoPi) {
  EXPECT_NEAR(angle_ahead(0.7, -1.2, +1), 2 * M_PI - 1.2, 1e-12);
  EXPECT_NEAR(angle_ahead(0.7, -1.2, -1), -1.2, 1e-12);
  EXPECT_NEAR(angle_ahead(1.0, 1.0, +1), 1.0, 1e-12);
  EXPECT_NEAR(angle_nearest(6.0, 0.0), 2 * M_PI, 1e-12);
}

TEST(RodMotion, ATurnThroughTheVerticalSweepsTheBallButOneAboveItDoesNot) {
  EXPECT_TRUE(sweeps_low(-1.2, 1.2, 1.0));          // a kick's swing
  EXPECT_FALSE(sweeps_low(0.8, 2 * M_PI - 1.2, 1.0)); // over the top
  EXPECT_TRUE(sweeps_low(1.2, 0.3, 1.0));           // ends low
  EXPECT_FALSE(sweeps_low(1.2, 1.5, 1.0));
}

TEST(RodMotion, ContactAngleGrowsWithTheBallsDistanceFromTheAxis) {
  TableConfig t = TableConfig::load(config_path("table.json"));
  double a20 = contact_angle(t, 0.02), a45 = contact_angle(t, 0.047);  // 0.047: the lock point
  EXPECT_GT(a45, a20);
  EXPECT_GT(a20, 0.5);
  EXPECT_LT(a45, 1.1);  // below LockFast's ready angle: the ball passes under
}

TEST(RodMotion, AProfileTimedToLastLongerRunsSlowerAndTakesThatLong) {
  const double d = 0.25, v = 100, a = 1450;
  const double shortest = profile_time(d, v, a);
  EXPECT_NEAR(shortest, 2 * std::sqrt(d / a), 1e-12) << "a short turn never reaches the top speed";
  EXPECT_NEAR(profile_time(1.0, 2.0, 10.0), 1.0 / 2.0 + 2.0 / 10.0, 1e-12) << "a long one cruises";
  for (double want : {shortest * 1.5, shortest * 3, 0.2}) {
    const double slower = profile_speed_for(d, want, v, a);
    EXPECT_LT(slower, v);
    EXPECT_NEAR(profile_time(d, slower, a), want, 1e-9);
  }
  EXPECT_EQ(profile_speed_for(d, shortest / 2, v, a), v) << "too late already: as fast as allowed";
}

class ActionsTest : public ::testing::Test {
 protected:
  ActionsTest()
      : table_(TableConfig::load(config_path("table.json"))),
        actions_(ActionConfig::load(config_path("actions.json"))),
        world_(table_, WorldModelConfig::load(config_path("world.json"))) {}

  void see(Vec2 p, const RodStates& rods) {
    Observation o;
    time_ += 0.02;
    o.time = time_;
    o.ball_time = time_ - 0.02;
    o.ball = p;
    o.rods = rods;
    world_.update(o);
  }

  TableConfig table_;
  ActionConfig actions_;
  WorldModel world_;
  double time_ = 0;
};

TEST_F(ActionsTest, SafeTurnMovesTheFigureAsideBeforeTurningOverTheBall) {
  const RodRole d = RodRole::Defender;
  RodStates rods{};
  const double by = figure_y(table_, d, 1, 0.0);  // the ball right under figure 1
  const double bx = rod_x(table_, Team::Robot, d) + 0.01;
  for (int k = 0; k < 5; ++k) see({bx, by}, rods);
  SafeTurn turn;
  RodCommand c;
  // a turn from hanging to wound-up behind would sweep the foot through the ball
  turn.tick(world_, actions_, d, 1, by, -1.2, c);
  EXPECT_DOUBLE_EQ(c.angle, rods[1].angle) << "no turning before the figure is aside";
  EXPECT_GT(std::abs(figure_y(table_, d, 1, c.slide) - by), actions_.motion.clear_y);
}

TEST_F(ActionsTest, SafeTurnMovesANeighbourStandingOverTheBallAsideTowardsTheSideItEndsOn) {
  // the defender near the end of its travel: figure 1 stands over the ball,
  // figure 0 (far away) is the one asked to the ball's side. Turning there
  // would sweep figure 1's foot through the ball (Touch kicked it away so).
  const RodRole d = RodRole::Defender;
  RodStates rods{};
  rods[1].slide = -0.16;
  rods[1].angle = -1.2;
  const double by = figure_y(table_, d, 1, rods[1].slide);
  const double bx = rod_x(table_, Team::Robot, d) - 0.014;
  for (int k = 0; k < 5; ++k) see({bx, by}, rods);
  SafeTurn turn;
  RodCommand c;
  const double target_y = by - 0.0315;  // figure 0 at the ball's right side
  turn.tick(world_, actions_, d, 0, target_y, -0.2, c);
  EXPECT_DOUBLE_EQ(c.angle, rods[1].angle) << "no turning before the neighbour is aside";
  const double aside = figure_y(table_, d, 1, c.slide);
  EXPECT_GT(aside - by, actions_.motion.clear_y) << "aside on the side figure 1 ends on (+y)";
  const double end = figure_y(table_, d, 1, slide_for(table_, d, 0, target_y));
  EXPECT_GT(end, by);
}

TEST_F(ActionsTest, SafeTurnMovesARaisedFigureRoundTheBallBeforeTurning) {
  // the goalkeeper's one figure, raised, on the ball's left; Touch wants it
  // on the ball's right with its leg down beside the ball. Turning on the
  // way would sweep the lowered leg through the ball (it struck the ball
  // off at 0.6 m/s so).
  const RodRole g = RodRole::Goalkeeper;
  RodStates rods{};
  rods[0].angle = actions_.angles.raised;
  const double by = 0.053;
  const double bx = rod_x(table_, Team::Robot, g) - 0.015;
  for (int k = 0; k < 5; ++k) see({bx, by}, rods);
  SafeTurn turn;
  RodCommand c;
  const double target_y = by + 0.0375;
  EXPECT_FALSE(turn.tick(world_, actions_, g, 0, target_y, -0.19, c));
  EXPECT_DOUBLE_EQ(c.angle, rods[0].angle) << "no turning on the way past the ball";
  EXPECT_NEAR(figure_y(table_, g, 0, c.slide), target_y, 1e-9) << "straight to the target";
  // there, it turns in place
  rods[0].slide = c.slide;
  for (int k = 0; k < 2; ++k) {
    see({bx, by}, rods);
    turn.tick(world_, actions_, g, 0, target_y, -0.19, c);
  }
  EXPECT_DOUBLE_EQ(c.angle, -0.19);
  EXPECT_DOUBLE_EQ(c.slide, rods[0].slide);
}

TEST_F(ActionsTest, NoActionCommandsBeyondTravelOrDriveLimits) {
  std::vector<std::unique_ptr<AtomicAction>> all;
  for (int r = 0; r < kRodsPerTeam; ++r) {
    RodRole role = static_cast<RodRole>(r);
    all.push_back(std::make_unique<DefaultAction>(role, actions_));
    all.push_back(std::make_unique<Block>(role, actions_));
    all.push_back(std::make_unique<Block>(role, actions_, true));
    all.push_back(std::make_unique<BlockAtPos>(role, actions_, 0.5));
    all.push_back(std::make_unique<Clear>(role, actions_));
    all.push_back(std::make_unique<ClearAtPos>(role, actions_, -0.3));
    all.push_back(std::make_unique<LockFast>(role, actions_));
    all.push_back(std::make_unique<LockSlow>(role, actions_));
    for (KickSpeed s : {KickSpeed::Fast, KickSpeed::Slow})
      for (KickDirection dir : {KickDirection::Forward, KickDirection::Left, KickDirection::Right})
        all.push_back(std::make_unique<Kick>(role, actions_, s, dir));
    for (PassDirection dir : {PassDirection::Left, PassDirection::Right}) {
      for (LockedPass::Kind k : {LockedPass::Kind::LongBack, LockedPass::Kind::ShortBack, LockedPass::Kind::Parallel})
        all.push_back(std::make_unique<LockedPass>(role, actions_, k, dir));
      all.push_back(std::make_unique<Touch>(role, actions_, dir));
    }
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(-0.34, 0.34), ua(-4, 4);
  for (auto& action : all) {
    const RodTypeConfig& rt = table_.rod_type(action->rod());
    RodStates rods{};
    RodCommands cmds{};
    for (int k = 0; k < 300; ++k) {
      // the ball wanders (sometimes near the rod), the rod follows its command
      Vec2 p{ux(rng), uy(rng)};
      if (k % 3 == 0) p.x = rod_x(table_, Team::Robot, action->rod()) + 0.04 * (ux(rng) / 0.6);
      see(p, rods);
      action->tick(world_, cmds);
      const RodCommand& c = cmds[static_cast<int>(action->rod())];
      ASSERT_TRUE(std::isfinite(c.slide) && std::isfinite(c.angle)) << action->name();
      ASSERT_LE(std::abs(c.slide), rt.travel + 1e-12) << action->name();
      ASSERT_GT(c.torque_limit, 0) << action->name();
      ASSERT_GT(c.force_limit, 0) << action->name();
      ASSERT_GT(c.angle_speed, 0) << action->name();
      ASSERT_GT(c.slide_speed, 0) << action->name();
      ASSERT_LT(std::abs(c.angle - rods[static_cast<int>(action->rod())].angle), 4 * M_PI) << action->name();
      rods[static_cast<int>(action->rod())].slide = c.slide;
      rods[static_cast<int>(action->rod())].angle += std::clamp(c.angle - rods[static_cast<int>(action->rod())].angle, -2.0, 2.0);
      if (k % 50 == 0) action->reset();
    }
  }
}

TEST_F(ActionsTest, AFarBallMakesAKickABlock) {
  const RodRole a = RodRole::Attacker;
  RodStates rods{};
  const Vec2 far{rod_x(table_, Team::Robot, a) + 0.3, 0.15};
  for (int k = 0; k < 10; ++k) see(far, rods);
  Kick kick(a, actions_, KickSpeed::Fast, KickDirection::Forward);
  RodCommands cmds{};
  EXPECT_EQ(kick.tick(world_, cmds), ActionStatus::Running);
  EXPECT_NEAR(std::remainder(cmds[3].angle, 2 * M_PI), 0.0, 1e-9) << "figures hang down, as in Block";
  int f = figure_for(table_, a, 0.15, -1);
  EXPECT_NEAR(figure_y(table_, a, f, cmds[3].slide), 0.15, 1e-9);
}

// a kick from a pin first lifts the toe off the ball slowly, with a torque
// limit just above what holds the figures up: the drive's reference still
// lies where the lock's press aimed, below the contact, and a full-torque
// lift squeezed the ball out forwards or sprang it beyond the feet's reach
TEST_F(ActionsTest, AKickFromAPinLiftsOffTheBallWithLittleMoreThanTheFiguresWeight) {
  double previous = 0;
  for (RodRole r : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Attacker, RodRole::Midfield}) {
    const double dx = 0.048;  // pinned in the positive lock band
    ASSERT_EQ(band_of(table_, dx), Band::PositiveLock);
    RodStates rods{};
    rods[static_cast<int>(r)].angle = contact_angle(table_, dx);  // the toe on the ball
    const Vec2 ball{rod_x(table_, Team::Robot, r) + dx, figure_y(table_, r, 0, 0.0)};
    for (int k = 0; k < 5; ++k) see(ball, rods);
    Kick kick(r, actions_, KickSpeed::Fast, KickDirection::Left);
    RodCommands cmds{};
    ASSERT_EQ(kick.tick(world_, cmds), ActionStatus::Running);
    const RodCommand& c = cmds[static_cast<int>(r)];
    const ActionConfig mine = actions_.for_rod(r);
    EXPECT_GT(c.angle, rods[static_cast<int>(r)].angle) << rod_role_name(r) << ": lifts forwards";
    EXPECT_DOUBLE_EQ(c.angle_speed, mine.kick.lift_speed) << rod_role_name(r);
    const double arm = 0.5 * (table_.figure.top_offset + table_.leg_length());
    const double weight = table_.rod_type(r).figures * table_.figure.mass * table_.physics.gravity * arm *
                          std::sin(rods[static_cast<int>(r)].angle);
    EXPECT_NEAR(c.torque_limit, weight + mine.kick.lift_margin, 1e-9) << rod_role_name(r);
    EXPECT_LT(c.torque_limit, mine.lock.torque) << rod_role_name(r) << ": no harder than the lock";
    EXPECT_GT(c.torque_limit, previous) << rod_role_name(r) << ": more figures, more torque";
    previous = c.torque_limit;
  }
}

// thesis 3.1: a turn longer than a cycle goes out at the first chance, one
// cycle before it would be late, timed to reach the hover over the lock
// point `lead_time` before the ball does; a slow ball's lock point lies
// nearer the axis (slow_point), where a pinned ball can be passed back
TEST_F(ActionsTest, LockFastStartsItsTurnACycleBeforeItWouldBeLateAndTimesItToTheBall) {
  const RodRole r = RodRole::Defender;
  const ActionConfig::Lock& k = actions_.for_rod(r).lock;
  ASSERT_LT(k.slow_point, k.point);
  const double rod = rod_x(table_, Team::Robot, r), y = figure_y(table_, r, 0, 0.0);
  for (const double v : {0.5, 1.5}) {  // m/s towards the rod: below and above slow_below
    const double point = v < k.slow_below ? k.slow_point : k.point;
    RodStates rods{};
    rods[static_cast<int>(r)].angle = k.ready_angle;
    const double turn = k.ready_angle - (contact_angle(table_, point) + k.hover);
    const double shortest = profile_time(turn, k.turn_speed, k.turn_accel);
    LockFast lock(r, actions_);
    // the ball rolls in from 0.6 m; the turn begins on the first cycle at
    // which waiting one more would make it late
    bool turned = false;
    for (int n = 0; n < 100 && !turned; ++n) {
      const double x = 0.6 - v * 0.02 * n;
      see({rod + x, y}, rods);
      RodCommands cmds{};
      ASSERT_EQ(lock.tick(world_, cmds), ActionStatus::Running) << v;
      const RodCommand& c = cmds[static_cast<int>(r)];
      const std::optional<double> t = world_.time_to_x(rod + point);
      if (!t) continue;  // no speed yet
      const double due = *t - k.lead_time;
      if (c.angle_speed == RodCommand::kMax) {
        EXPECT_GT(due, shortest + 0.02) << v << " m/s: waited although the next cycle is too late";
        continue;
      }
      EXPECT_LE(due, shortest + 0.02 + 1e-9) << v;
      EXPECT_LT(std::abs(c.angle), k.ready_angle) << v << " m/s: turning down";
      EXPECT_NEAR(profile_time(turn, c.angle_speed, c.angle_accel), std::max(due, shortest), 2e-3)
          << v << " m/s: the turn ends when the ball is due at its lock point";
      turned = true;
    }
    EXPECT_TRUE(turned) << v << " m/s: LockFast never turned down";
  }
}

// PassLongBack presses with one of three torques by the locked ball's
// distance from the axis (thesis 3.3): the least near the axis, where a
// strong press kicks the ball away, more farther out, where a weak one lets
// it slip; on every rod with its own parameters
TEST_F(ActionsTest, PassLongBackPressesAFartherBallHarder) {
  for (RodRole r : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    const ActionConfig mine = actions_.for_rod(r);
    const ActionConfig::PressByDistance& p = mine.pass_long_back.press;
    const double lo = table_.bands.kickable, hi = table_.bands.lock_outer;
    const std::array<double, 3> dxs{0.5 * (lo + p.near), 0.5 * (p.near + p.far), 0.5 * (p.far + hi)};
    const std::array<double, 3> want{p.torque_near, p.torque_mid, p.torque_far};
    double previous = 0;
    for (std::size_t i = 0; i < dxs.size(); ++i) {
      ASSERT_EQ(band_of(table_, dxs[i]), Band::PositiveLock) << rod_role_name(r) << " dx " << dxs[i];
      RodStates rods{};
      rods[static_cast<int>(r)].angle = contact_angle(table_, dxs[i]);  // the toe on the ball
      const Vec2 ball{rod_x(table_, Team::Robot, r) + dxs[i], figure_y(table_, r, 0, 0.0)};
      for (int k = 0; k < 5; ++k) see(ball, rods);
      LockedPass pass(r, actions_, LockedPass::Kind::LongBack, PassDirection::Left);
      RodCommands cmds{};
      ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running) << rod_role_name(r);
      const double torque = cmds[static_cast<int>(r)].torque_limit;
      EXPECT_DOUBLE_EQ(torque, want[i]) << rod_role_name(r) << " dx " << dxs[i];
      EXPECT_GE(torque, previous) << rod_role_name(r) << ": a farther ball is pressed no less";
      previous = torque;
    }
    EXPECT_LT(p.torque_near, p.torque_far) << rod_role_name(r) << ": three currents, not one";
  }
}

TEST_F(ActionsTest, SoftBlockIsBlockWithTheLowTorqueLimit) {
  RodStates rods{};
  for (int k = 0; k < 5; ++k) see({0.3, 0.0}, rods);
  Block soft(RodRole::Defender, actions_, true), hard(RodRole::Defender, actions_);
  RodCommands a{}, b{};
  soft.tick(world_, a);
  hard.tick(world_, b);
  EXPECT_DOUBLE_EQ(a[1].torque_limit, actions_.block.soft_torque);
  EXPECT_TRUE(std::isinf(b[1].torque_limit));
  EXPECT_DOUBLE_EQ(a[1].slide, b[1].slide);
  EXPECT_STREQ(soft.name(), "SoftBlock");
}

TEST_F(ActionsTest, APassWithoutALockedBallFails) {
  RodStates rods{};
  for (int k = 0; k < 5; ++k) see({0.3, 0.0}, rods);
  LockedPass pass(RodRole::Defender, actions_, LockedPass::Kind::Parallel, PassDirection::Left);
  RodCommands cmds{};
  EXPECT_EQ(pass.tick(world_, cmds), ActionStatus::Failed);
}

TEST_F(ActionsTest, PassParallelHoldsTheLegWhileItRunsOffTheBall) {
  // the figure ran ahead of the ball it drags: PassParallel escapes
  // sideways with the leg held at full torque where it is; under the move's
  // low torque limit the leg would fall onto the ball's side
  const RodRole d = RodRole::Defender;
  RodStates rods{};
  rods[1].angle = 0.84;
  const double by = figure_y(table_, d, 1, 0.0);
  const Vec2 ball{rod_x(table_, Team::Robot, d) + 0.047, by};
  for (int k = 0; k < 5; ++k) see(ball, rods);
  LockedPass pass(d, actions_, LockedPass::Kind::Parallel, PassDirection::Right);
  RodCommands cmds{};
  ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running);
  EXPECT_DOUBLE_EQ(cmds[1].torque_limit, actions_.pass_parallel.torque) << "pressing while it moves";
  rods[1].slide = -0.02;  // 20 mm ahead of the ball: past slip_offset
  see(ball, rods);
  ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running);
  EXPECT_LT(figure_y(table_, d, 1, cmds[1].slide), figure_y(table_, d, 1, rods[1].slide)) << "running on";
  EXPECT_NEAR(cmds[1].angle, 0.84, 1e-9);
  EXPECT_EQ(cmds[1].torque_limit, RodCommand::kMax);
}

// the toe rests on a locked ball at the angle the ball's distance from the
// axis sets: a nearer ball is squeezed back hard, a farther one barely, so
// PassShortBack presses a farther lock harder
TEST_F(ActionsTest, PassShortBackPressesALockFartherFromTheAxisHarder) {
  const RodRole d = RodRole::Defender;
  const ActionConfig::PressByDistance& p = actions_.pass_short_back.press;
  ASSERT_LT(p.torque_near, p.torque_mid);
  ASSERT_LT(p.torque_mid, p.torque_far);
  RodStates rods{};
  rods[1].angle = 0.84;
  const double by = figure_y(table_, d, 1, 0.0);
  const double x = rod_x(table_, Team::Robot, d);
  for (auto [dx, torque] : {std::pair{p.near - 0.003, p.torque_near}, std::pair{p.far + 0.003, p.torque_far},
                            std::pair{0.5 * (p.near + p.far), p.torque_mid}}) {
    for (int k = 0; k < 30; ++k) see({x + dx, by}, rods);  // the filter settled on the new lock
    LockedPass pass(d, actions_, LockedPass::Kind::ShortBack, PassDirection::Right);
    RodCommands cmds{};
    ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running) << dx;
    EXPECT_DOUBLE_EQ(cmds[1].torque_limit, torque) << "locked " << dx << " m out";
  }
}

// once the ball is squeezed out from under the foot the leg is lifted: held
// by the pass's low torque it would swing down through the vertical and a
// figure would strike the ball rolling back
TEST_F(ActionsTest, PassShortBackLiftsTheLegOnceTheBallIsOut) {
  const RodRole d = RodRole::Defender;
  RodStates rods{};
  rods[1].angle = 0.84;
  const double by = figure_y(table_, d, 1, 0.0);
  const double bx = rod_x(table_, Team::Robot, d) + 0.047;
  for (int k = 0; k < 5; ++k) see({bx, by}, rods);
  LockedPass pass(d, actions_, LockedPass::Kind::ShortBack, PassDirection::Right);
  RodCommands cmds{};
  ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running);
  EXPECT_NEAR(cmds[1].angle, actions_.pass_short_back.angle, 1e-9) << "pressing while it moves";
  // the figure moved on 10 mm (towards -y), the ball was squeezed out behind it
  rods[1].slide = -0.01;
  for (int k = 0; k < 10 && std::abs(cmds[1].angle - actions_.angles.raised) > 1e-9; ++k) {
    see({bx - 0.01, by + actions_.pass_short_back.release}, rods);  // the filter follows in a few cycles
    ASSERT_EQ(pass.tick(world_, cmds), ActionStatus::Running);
  }
  EXPECT_NEAR(cmds[1].angle, actions_.angles.raised, 1e-9) << "lifted";
  EXPECT_EQ(cmds[1].torque_limit, RodCommand::kMax);
  EXPECT_DOUBLE_EQ(cmds[1].slide, rods[1].slide) << "and no longer moving";
}

TEST(ActionConfigTest, AnOutOfRangeValueIsNamed) {
  std::ifstream in(config_path("actions.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto at = text.find("\"aside\": 0.06");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "\"aside\": 5.0");
  try {
    JsonConfig doc = JsonConfig::parse(text, "actions.json");
    ActionConfig::read(doc.root());
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motion.aside"), std::string::npos) << e.what();
  }
}

// per-rod parameters: "rods" overrides keys of the shared sections for one
// rod; the other rods play the shared values
std::filesystem::path write_actions(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(config_path("actions.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  edit(j);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << j.dump(2);
  return file;
}

TEST(ActionConfigTest, ARodsOverrideChangesThatRodOnly) {
  const auto file = write_actions("kicker_actions_rods.json", [](nlohmann::json& j) {
    j["rods"] = {{"attacker", {{"kick", {{"side_offset", 0.02}}}}}};
  });
  const ActionConfig c = ActionConfig::load(file);
  EXPECT_DOUBLE_EQ(c.for_rod(RodRole::Attacker).kick.side_offset, 0.02);
  EXPECT_DOUBLE_EQ(c.for_rod(RodRole::Defender).kick.side_offset, c.kick.side_offset);
  EXPECT_DOUBLE_EQ(c.for_rod(RodRole::Attacker).kick.fast_speed, c.kick.fast_speed);
  std::filesystem::remove(file);
}

// the message ActionConfig::load gives for a file `edit` made
std::string load_error(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  const auto file = write_actions(name, edit);
  std::string what;
  try {
    ActionConfig::load(file);
  } catch (const ConfigError& e) {
    what = e.what();
  }
  std::filesystem::remove(file);
  return what;
}

TEST(ActionConfigTest, ARodsOverrideOfAnUnknownKeyOrRodIsNamed) {
  const std::string typo = load_error("kicker_actions_typo.json", [](nlohmann::json& j) {
    j["rods"] = {{"midfield", {{"kick", {{"side_ofset", 0.02}}}}}};
  });
  EXPECT_NE(typo.find("rods.midfield.kick.side_ofset"), std::string::npos) << typo;
  const std::string rod = load_error("kicker_actions_rod.json", [](nlohmann::json& j) {
    j["rods"] = {{"striker", {{"kick", {{"side_offset", 0.02}}}}}};
  });
  EXPECT_NE(rod.find("rods.striker"), std::string::npos) << rod;
  const std::string range = load_error("kicker_actions_range.json", [](nlohmann::json& j) {
    j["rods"] = {{"midfield", {{"kick", {{"side_offset", 0.5}}}}}};
  });
  EXPECT_NE(range.find("rods.midfield"), std::string::npos) << range;
  EXPECT_NE(range.find("kick.side_offset"), std::string::npos) << range;
}

TEST(ActionConfigTest, APassLongBackPressFallingWithTheBallsDistanceIsNamed) {
  const std::string shared = load_error("kicker_actions_plb.json", [](nlohmann::json& j) {
    j["pass_long_back"]["torque_near"] = 0.2;
    j["pass_long_back"]["torque_mid"] = 0.1;
    j["pass_long_back"]["torque_far"] = 0.1;
    j.erase("rods");
  });
  EXPECT_NE(shared.find("pass_long_back.torque_mid"), std::string::npos) << shared;
  const std::string rod = load_error("kicker_actions_plb_rod.json", [](nlohmann::json& j) {
    j["rods"] = {{"defender", {{"pass_long_back", {{"torque_far", 0.5 * j["pass_long_back"]["torque_mid"].get<double>()}}}}}};
  });
  EXPECT_NE(rod.find("rods.defender"), std::string::npos) << rod;
  EXPECT_NE(rod.find("pass_long_back.torque_far"), std::string::npos) << rod;
}

}  // namespace
}  // namespace kicker
