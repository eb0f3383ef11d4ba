// The SafetySupervisor's rules, cycle by cycle: clamping,
// command timeout → hold → quick stop, camera stale / ball lost → safe pose,
// hard faults → quick stop → disabled, explicit recovery.
#include "kicker/hardware/runner/safety_supervisor.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace kicker {
namespace {

constexpr double kPeriod = 0.02;

struct SupervisorTest : ::testing::Test {
  SupervisorTest()
      : config(RunnerConfig::load(KICKER_SOURCE_DIR "/configs/hardware.json")),
        supervisor(config.safety, config.drives) {}

  // a cycle at time k·period with the camera seeing the ball in every frame
  SafetyInputs healthy(int k) const {
    SafetyInputs in;
    in.time = k * kPeriod;
    in.last_frame = in.time;
    in.last_ball = in.time;
    in.health.fill(AxisHealth::Ok);
    return in;
  }
  static RodCommands some_commands() {
    RodCommands c{};
    for (int i = 0; i < kRodsPerTeam; ++i) {
      c[i].slide = 0.01 * (i + 1);
      c[i].angle = 0.3;
    }
    return c;
  }

  RunnerConfig config;
  SafetySupervisor supervisor;
};

TEST_F(SupervisorTest, PassesFreshCommandsWithLimitsClippedToTheDrives) {
  RodCommands c = some_commands();
  SafetyDecision d = supervisor.supervise(&c, healthy(0));
  EXPECT_EQ(d.state, SafetyState::Active);
  EXPECT_TRUE(d.enable);
  EXPECT_FALSE(d.quick_stop);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    const RodRole rod = static_cast<RodRole>(i);
    EXPECT_DOUBLE_EQ(d.commands[i].slide, c[i].slide);
    EXPECT_DOUBLE_EQ(d.commands[i].slide_speed, config.drives.axis(rod, AxisKind::Slide).max_speed);  // +inf → the drive's
    EXPECT_DOUBLE_EQ(d.commands[i].torque_limit, config.drives.axis(rod, AxisKind::Turn).max_force);
  }
}

TEST_F(SupervisorTest, ClampsSlideTargetsToTheTravel) {
  RodCommands c = some_commands();
  c[0].slide = 5.0;
  c[1].slide = -5.0;
  SafetyDecision d = supervisor.supervise(&c, healthy(0));
  EXPECT_DOUBLE_EQ(d.commands[0].slide, config.drives.axis(RodRole::Goalkeeper, AxisKind::Slide).max_position);
  EXPECT_DOUBLE_EQ(d.commands[1].slide, config.drives.axis(RodRole::Defender, AxisKind::Slide).min_position);
}

// a property over random Player output, NaN and infinities included: what
// leaves the supervisor is finite and inside every limit
TEST_F(SupervisorTest, CommandsNeverExceedLimitsForRandomPlayerOutput) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-50, 50);
  std::uniform_int_distribution<int> pick(0, 9);
  const auto draw = [&]() {
    switch (pick(rng)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      default: return wide(rng);
    }
  };
  int rejected = 0;
  for (int k = 0; k < 5000; ++k) {
    RodCommands c{};
    for (RodCommand& r : c)
      r = {draw(), draw(), draw(), draw(), draw(), draw(), draw(), draw()};
    SafetyDecision d = supervisor.supervise(&c, healthy(k));
    if (d.state != SafetyState::Active) ++rejected;
    for (int i = 0; i < kRodsPerTeam; ++i) {
      const RodRole rod = static_cast<RodRole>(i);
      const AxisConfig& s = config.drives.axis(rod, AxisKind::Slide);
      const AxisConfig& t = config.drives.axis(rod, AxisKind::Turn);
      const RodCommand& o = d.commands[i];
      ASSERT_TRUE(std::isfinite(o.slide) && std::isfinite(o.angle)) << "cycle " << k;
      ASSERT_GE(o.slide, s.min_position);
      ASSERT_LE(o.slide, s.max_position);
      ASSERT_LE(o.slide_speed, s.max_speed);
      ASSERT_LE(o.slide_accel, s.max_accel);
      ASSERT_LE(o.force_limit, s.max_force);
      ASSERT_LE(o.angle_speed, t.max_speed);
      ASSERT_LE(o.angle_accel, t.max_accel);
      ASSERT_LE(o.torque_limit, t.max_force);
      ASSERT_GE(o.slide_speed, 0);
      ASSERT_GE(o.torque_limit, 0);
    }
    if (d.state == SafetyState::QuickStop || d.state == SafetyState::Disabled) {
      ASSERT_TRUE(supervisor.recover());
    }
  }
  // most random commands hold a NaN or an infinite target somewhere: they
  // are not commands, and the supervisor holds or stops
  EXPECT_GT(rejected, 1000);
}

TEST_F(SupervisorTest, WithoutFreshCommandsHoldsAfterTwoCyclesThenQuickStops) {
  RodCommands c = some_commands();
  supervisor.supervise(&c, healthy(0));
  SafetyInputs in = healthy(1);
  in.rods[2].slide = 0.05;
  // one missed cycle: the last command is repeated
  EXPECT_EQ(supervisor.supervise(nullptr, in).state, SafetyState::Active);
  // two missed cycles: hold where the rods are
  in = healthy(2);
  in.rods[2].slide = 0.05;
  SafetyDecision d = supervisor.supervise(nullptr, in);
  EXPECT_EQ(d.state, SafetyState::Holding);
  EXPECT_EQ(d.cause, SafetyCause::CommandTimeout);
  EXPECT_DOUBLE_EQ(d.commands[2].slide, 0.05);
  EXPECT_FALSE(d.quick_stop);
  // hold_cycles more: quick stop
  int k = 3;
  for (; k < 3 + config.safety.hold_cycles - 1; ++k) EXPECT_EQ(supervisor.supervise(nullptr, healthy(k)).state, SafetyState::Holding);
  d = supervisor.supervise(nullptr, healthy(k));
  EXPECT_EQ(d.state, SafetyState::QuickStop);
  EXPECT_TRUE(d.quick_stop);
  EXPECT_EQ(k, config.safety.command_timeout_cycles + config.safety.hold_cycles);
}

TEST_F(SupervisorTest, HoldingEndsWithTheNextFreshCommand) {
  RodCommands c = some_commands();
  supervisor.supervise(&c, healthy(0));
  supervisor.supervise(nullptr, healthy(1));
  ASSERT_EQ(supervisor.supervise(nullptr, healthy(2)).state, SafetyState::Holding);
  EXPECT_EQ(supervisor.supervise(&c, healthy(3)).state, SafetyState::Active);
}

TEST_F(SupervisorTest, StaleCameraSendsTheRodsToTheSafePoseSlowly) {
  RodCommands c = some_commands();
  SafetyInputs in = healthy(10);
  in.last_frame = in.time - config.safety.camera_stale - 0.01;
  in.last_ball = in.last_frame;
  SafetyDecision d = supervisor.supervise(&c, in);
  EXPECT_EQ(d.state, SafetyState::SafePose);
  EXPECT_EQ(d.cause, SafetyCause::CameraStale);
  EXPECT_TRUE(d.ball_unknown);
  EXPECT_TRUE(d.enable);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    EXPECT_DOUBLE_EQ(d.commands[i].slide, config.safety.safe_slide);
    EXPECT_DOUBLE_EQ(d.commands[i].angle, config.safety.safe_angle);
    EXPECT_LT(d.commands[i].slide_speed, config.drives.axis(static_cast<RodRole>(i), AxisKind::Slide).max_speed);
  }
  // frames back (just within the limit): play resumes by itself
  in = healthy(11);
  in.last_frame = in.time - config.safety.camera_stale;
  EXPECT_EQ(supervisor.supervise(&c, in).state, SafetyState::Active);
}

TEST_F(SupervisorTest, BallNotSeenIsBallLost) {
  RodCommands c = some_commands();
  SafetyInputs in = healthy(20);
  in.last_ball = in.time - 0.5;
  SafetyDecision d = supervisor.supervise(&c, in);
  EXPECT_EQ(d.state, SafetyState::SafePose);
  EXPECT_EQ(d.cause, SafetyCause::BallLost);
  EXPECT_TRUE(d.ball_unknown);
}

struct HardFault {
  const char* name;
  void (*inject)(SafetyInputs&);
  SafetyCause cause;
};

class SupervisorHardFaultTest : public SupervisorTest, public ::testing::WithParamInterface<HardFault> {};

TEST_P(SupervisorHardFaultTest, QuickStopsAtOnceThenDisablesAndRecoversOnlyExplicitly) {
  RodCommands c = some_commands();
  supervisor.supervise(&c, healthy(0));
  SafetyInputs bad = healthy(1);
  GetParam().inject(bad);
  SafetyDecision d = supervisor.supervise(&c, bad);
  EXPECT_EQ(d.state, SafetyState::QuickStop);  // in the cycle it is seen
  EXPECT_EQ(d.cause, GetParam().cause);
  EXPECT_TRUE(d.quick_stop);
  EXPECT_TRUE(d.ball_unknown);
  // the cause persists: recovery refused
  EXPECT_FALSE(supervisor.recover());
  // stop_seconds later: disabled
  int k = 2;
  const int stop_cycles = static_cast<int>(std::ceil(config.safety.stop_seconds / kPeriod - 1e-9));
  for (; k <= stop_cycles; ++k) {
    bad.time = k * kPeriod;
    EXPECT_EQ(supervisor.supervise(&c, bad).state, SafetyState::QuickStop) << k;
  }
  bad.time = k * kPeriod;
  d = supervisor.supervise(&c, bad);
  EXPECT_EQ(d.state, SafetyState::Disabled);
  EXPECT_FALSE(d.enable);
  // the cause gone: still disabled until the operator recovers
  d = supervisor.supervise(&c, healthy(k + 1));
  EXPECT_EQ(d.state, SafetyState::Disabled);
  EXPECT_TRUE(supervisor.recover());
  EXPECT_EQ(supervisor.supervise(&c, healthy(k + 2)).state, SafetyState::Active);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, SupervisorHardFaultTest,
    ::testing::Values(HardFault{"BusOff", [](SafetyInputs& in) { in.bus = BusState::BusOff; }, SafetyCause::BusOff},
                      HardFault{"HeartbeatLost", [](SafetyInputs& in) { in.health[3] = AxisHealth::HeartbeatLost; },
                                SafetyCause::HeartbeatLost},
                      HardFault{"DriveFault", [](SafetyInputs& in) { in.health[5] = AxisHealth::Fault; },
                                SafetyCause::DriveFault},
                      HardFault{"EmergencyStop", [](SafetyInputs& in) { in.emergency_stop = true; },
                                SafetyCause::EmergencyStop}),
    [](const ::testing::TestParamInfo<HardFault>& p) { return std::string(p.param.name); });

TEST(VoltageLost, IsAPoweredStateWithoutTheVoltageBit) {
  AxisFeedback f;
  f.state = cia402::State::OperationEnabled;
  f.statusword = cia402::statusword_bits(cia402::State::OperationEnabled);
  EXPECT_FALSE(voltage_lost(f));
  f.statusword &= static_cast<std::uint16_t>(~cia402::kSwVoltageEnabled);
  EXPECT_TRUE(voltage_lost(f));
  f.state = cia402::State::SwitchOnDisabled;  // not powered anyway
  EXPECT_FALSE(voltage_lost(f));
}

}  // namespace
}  // namespace kicker
