// VirtualTable with the real DriveMaster on its bus, as the runner plays
// through it: the emulated drives boot, the simulated rods go where the
// master commands them within the limits and the master's feedback is the
// simulated rods; a quick stop brings a moving rod to rest; the rendered
// camera shows the ball where the sim has it after calibrate() and nothing
// during startup; same seed, same game.
#include "kicker/hardware/virtual_table/virtual_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "kicker/hardware/camera/ball_locator.h"
#include "virtual_table_test_util.h"

namespace kicker {
namespace {

using test::TableRig;

TEST(VirtualTable, DrivesBootToOperationalOnTheirOwnPorts) {
  TableRig rig;
  rig.boot_and_enable();
  for (int i = 0; i < kAxes; ++i) {
    EXPECT_EQ(rig.table.drive(i).nmt_state(), canopen::NmtState::Operational);
    EXPECT_EQ(rig.table.drive(i).state(), cia402::State::OperationEnabled);
    EXPECT_TRUE(rig.table.drive(i).external_motion());
  }
  EXPECT_LT(rig.cycles, 60);
}

TEST(VirtualTable, CommandedSlideAndAngleMoveTheSimulatedRodThereWithinTheLimits) {
  TableRig rig;
  rig.boot_and_enable();
  const TableConfig& t = rig.table.sim().table();
  const RodRole role = RodRole::Defender;
  const std::size_t r = static_cast<std::size_t>(role);
  rig.commands[r].slide = 0.12;
  rig.commands[r].angle = 1.0;
  double top_slide_speed = 0, top_angle_speed = 0;
  for (int i = 0; i < 50; ++i) {  // 1 s
    rig.cycle();
    const RodState s = rig.table.sim().rods(Team::Robot)[r];
    top_slide_speed = std::max(top_slide_speed, std::abs(s.slide_velocity));
    top_angle_speed = std::max(top_angle_speed, std::abs(s.angle_velocity));
  }
  const RodState s = rig.table.sim().rods(Team::Robot)[r];
  EXPECT_NEAR(s.slide, 0.12, 1e-3);
  EXPECT_NEAR(s.angle, 1.0, 0.01);
  EXPECT_GT(top_slide_speed, 0.3);  // it moved at speed, not crept
  EXPECT_LE(top_slide_speed, 1.05 * t.rod_type(role).slide_speed);
  EXPECT_LE(top_angle_speed, 1.05 * t.rotary.speed);
  // the other rods stay centred
  EXPECT_NEAR(rig.table.sim().rods(Team::Robot)[0].slide, 0.0, 1e-3);
  // the master's feedback is the simulated rod (to the encoder's count)
  rig.run(2);
  const RodStates fb = rod_states(rig.master);
  const RodStates sim = rig.table.sim().rods(Team::Robot);
  for (std::size_t k = 0; k < kRodsPerTeam; ++k) {
    EXPECT_NEAR(fb[k].slide, sim[k].slide, 1.0 / 240000 + 1e-6) << k;
    EXPECT_NEAR(fb[k].angle, sim[k].angle, 1.0 / 6366 + 1e-6) << k;
  }
}

TEST(VirtualTable, FeedbackAtCycleKIsTheRodAtTheSyncOfCycleKMinus1) {
  TableRig rig;
  rig.boot_and_enable();
  const std::size_t r = static_cast<std::size_t>(RodRole::Midfield);
  rig.commands[r].slide = 0.05;
  std::vector<double> rod_at_cycle;  // the rod when cycle k's SYNC is sent
  std::vector<double> feedback;      // what the master read in cycle k
  for (int i = 0; i < 20; ++i) {
    rod_at_cycle.push_back(rig.table.sim().rods(Team::Robot)[r].slide);
    rig.cycle();
    feedback.push_back(rod_states(rig.master)[r].slide);
  }
  EXPECT_GT(rod_at_cycle.back(), 0.03);  // it moved during the window
  for (std::size_t k = 1; k < feedback.size(); ++k) EXPECT_NEAR(feedback[k], rod_at_cycle[k - 1], 1e-5) << k;
}

// the sim's drive model accelerates at most at the table's limit, the
// master's per-cycle profile asks up to twice that in a step: the rod trails
// by up to ~v·T/2 while speeding up (and the servo tracks its reference at
// the middle of each physics step), and ends on the last setpoint
TEST(VirtualTable, TheRodFollowsCspSetpointsWithinMillimetresAndEndsOnTheLastWithoutOvershoot) {
  TableRig rig;
  rig.boot_and_enable();
  const std::size_t r = static_cast<std::size_t>(RodRole::Attacker);
  const auto i = static_cast<std::size_t>(axis_index(RodRole::Attacker, AxisKind::Slide));
  rig.commands[r].slide = 0.08;
  double worst = 0, furthest = 0;
  for (int k = 0; k < 25; ++k) {
    rig.cycle();
    // the drive's setpoint of this period vs the rod at its end
    const double setpoint = (rig.table.drive(static_cast<int>(i)).target() - rig.master.config().axes[i].offset_counts) /
                            rig.master.config().axes[i].counts_per_unit;
    worst = std::max(worst, std::abs(rig.table.sim().rods(Team::Robot)[r].slide - setpoint));
    furthest = std::max(furthest, rig.table.sim().rods(Team::Robot)[r].slide);
  }
  EXPECT_NEAR(rig.table.sim().rods(Team::Robot)[r].slide, 0.08, 1e-3);
  EXPECT_LT(worst, 0.005);  // the rod follows the csp interpolation within a few mm
  EXPECT_LT(furthest, 0.08 + 5e-4);
}

TEST(VirtualTable, InProfilePositionTheRodRunsTheDrivesProfileToTheTarget) {
  VirtualTableConfig c = test::shipped_virtual_table();
  c.drives.mode = DrivesConfig::Mode::ProfilePosition;
  TableRig rig(c);
  rig.boot_and_enable();
  EXPECT_TRUE(rig.table.drive(0).profile_position());
  const std::size_t r = static_cast<std::size_t>(RodRole::Goalkeeper);
  rig.commands[r].slide = -0.06;
  rig.commands[r].slide_speed = 0.3;  // the profile's 0x6081
  double top = 0;
  for (int i = 0; i < 40; ++i) {
    rig.cycle();
    top = std::max(top, std::abs(rig.table.sim().rods(Team::Robot)[r].slide_velocity));
  }
  EXPECT_NEAR(rig.table.sim().rods(Team::Robot)[r].slide, -0.06, 1e-3);
  EXPECT_GT(top, 0.25);
  EXPECT_LT(top, 0.33);
}

TEST(VirtualTable, QuickStopBringsAMovingRodToRestShortOfItsTarget) {
  TableRig rig;
  rig.boot_and_enable();
  const std::size_t r = static_cast<std::size_t>(RodRole::Defender);
  rig.commands[r].slide = -0.17;
  rig.run(25);
  rig.commands[r].slide = 0.17;
  rig.run(12);  // moving fast towards +0.17
  const double v0 = rig.table.sim().rods(Team::Robot)[r].slide_velocity;
  ASSERT_GT(v0, 0.4);
  rig.master.set_quick_stop(true);
  rig.run(2);
  const auto i = axis_index(RodRole::Defender, AxisKind::Slide);
  EXPECT_EQ(rig.table.drive(i).state(), cia402::State::QuickStopActive);
  rig.run(25);  // 0.5 s: v0 / a is at most 0.25 s
  const RodState s = rig.table.sim().rods(Team::Robot)[r];
  EXPECT_LT(std::abs(s.slide_velocity), 0.005);
  EXPECT_LT(s.slide, 0.16);
  const double at_rest = s.slide;
  rig.run(10);
  EXPECT_NEAR(rig.table.sim().rods(Team::Robot)[r].slide, at_rest, 1e-4);  // stays at rest
}

TEST(VirtualTable, ADisabledDriveHoldsItsRod) {
  TableRig rig;
  rig.boot_and_enable();
  const std::size_t r = static_cast<std::size_t>(RodRole::Goalkeeper);
  rig.commands[r].slide = 0.05;
  rig.run(30);
  rig.master.set_enabled(false);
  rig.commands[r].slide = -0.05;
  rig.run(20);
  EXPECT_NE(rig.table.drive(axis_index(RodRole::Goalkeeper, AxisKind::Slide)).state(),
            cia402::State::OperationEnabled);
  EXPECT_NEAR(rig.table.sim().rods(Team::Robot)[r].slide, 0.05, 1e-3);
}

// the ball positions the sim had, by time
struct BallLog {
  std::vector<std::pair<double, Vec3>> at;
  const Vec3* find(double t) const {
    for (const auto& [time, p] : at)
      if (std::abs(time - t) < 1e-9) return &p;
    return nullptr;
  }
};

TEST(VirtualTable, CameraShowsNothingDuringStartupThenTheBallWhereTheSimHasIt) {
  TableRig rig(test::shipped_virtual_table(), true);
  rig.table.reset(11);
  const Calibration cal = rig.table.calibrate();
  EXPECT_LT(cal.rms, 0.004);
  const VirtualTableConfig& c = rig.table.config();
  BallLocator locator(c.camera.detector, cal);
  BallLog log;
  rig.table.set_frame_callback([&](const SimTable& sim) { log.at.push_back({sim.time(), sim.ball().position}); });
  const int startup = static_cast<int>(std::lround(c.startup_seconds / rig.table.period()));
  int frames = 0, seen_in_startup = 0, located = 0;
  double worst = 0;
  for (int k = 0; k < startup + 8; ++k) {
    rig.cycle();
    std::optional<Frame> f = rig.table.camera().next();
    if (k < c.env.sim.camera.latency_cycles) {
      EXPECT_FALSE(f) << "a frame before its latency is over";
      continue;
    }
    ASSERT_TRUE(f) << k;
    EXPECT_EQ(f->index, frames++);
    EXPECT_EQ(f->image.cols, c.camera.source.width);
    EXPECT_NEAR(rig.table.to_clock_time(f->time), rig.clock.now() - c.env.sim.camera.latency_cycles * rig.table.period(),
                1e-9);
    const Vec3* truth = log.find(f->time);
    ASSERT_NE(truth, nullptr) << "frame time " << f->time << " is no period's end";
    std::optional<BallFix> fix = locator.locate(*f);
    if (truth->z > 1.0) {
      if (fix) ++seen_in_startup;
      continue;
    }
    if (!fix || !locator.detector().background().ready()) continue;
    ++located;
    worst = std::max(worst, std::hypot(fix->table.x - truth->x, fix->table.y - truth->y));
  }
  EXPECT_TRUE(locator.detector().background().ready());
  EXPECT_EQ(seen_in_startup, 0);
  EXPECT_EQ(rig.table.stats().serves, 1);
  EXPECT_GE(located, 5);
  EXPECT_LT(worst, 0.006);
  EXPECT_FALSE(rig.table.camera().next());  // taken: nothing new until the next advance
}

TEST(VirtualTable, TheSameSeedPlaysTheSameFramesAndBallTrajectory) {
  auto play = [](std::uint64_t seed, std::vector<Vec3>& trajectory, cv::Mat& last) {
    TableRig rig(test::shipped_virtual_table(), false);
    rig.table.reset(seed);
    rig.run(24);
    rig.table.set_rendering(true);
    for (int k = 0; k < 12; ++k) {
      rig.cycle();
      trajectory.push_back(rig.table.sim().ball().position);
      if (auto f = rig.table.camera().next()) last = f->image.clone();
    }
  };
  std::vector<Vec3> a, b, c;
  cv::Mat fa, fb, fc;
  play(3, a, fa);
  play(3, b, fb);
  play(4, c, fc);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x, b[k].x) << k;
    EXPECT_EQ(a[k].y, b[k].y) << k;
  }
  ASSERT_FALSE(fa.empty());
  EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0);
  EXPECT_NE(a.back().x, c.back().x);  // another seed, another serve
  EXPECT_GT(cv::norm(fa, fc, cv::NORM_INF), 0.0);
}

TEST(VirtualTable, CalibrateLeavesTheSimulationAsItWas) {
  TableRig rig(test::shipped_virtual_table(), false);
  rig.table.reset(2);
  rig.run(30);  // served, rolling
  const Vec3 before = rig.table.sim().ball().position;
  const double t = rig.table.sim().time();
  rig.table.calibrate();
  EXPECT_EQ(rig.table.sim().ball().position.x, before.x);
  EXPECT_EQ(rig.table.sim().ball().position.y, before.y);
  EXPECT_EQ(rig.table.sim().time(), t);
  EXPECT_EQ(rig.table.sim().rods(Team::Robot)[0].angle, 0.0);  // not left turned up
}

}  // namespace
}  // namespace kicker
