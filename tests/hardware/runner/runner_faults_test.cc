// Fault injection into the running hardware runner: each fault
// is injected into a runner that plays (drives enabled, the camera seeing
// the ball), and its reaction and timing are asserted in control cycles
// (20 ms). Faults the master sees end in a commanded quick stop within two
// cycles of being seen; faults that cut the master off the drives (bus-off,
// a hung loop) end in the drives' own stop, their SYNC watchdog (2.5
// periods), within two cycles of the fault.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "kicker/hardware/drives/rod_axes.h"
#include "runner_rig.h"

namespace kicker {
namespace {

using test::RunnerRig;

constexpr int kSafeStopCycles = 2;  // the bound: a safe stop within 2 cycles (40 ms)

// cycles from now until the supervisor has left Active for `state`
int cycles_to_state(RunnerRig& rig, SafetyState state, int max_cycles = 100) {
  return rig.cycles_until([&] { return rig.runner->supervisor().state() == state; }, max_cycles);
}

// cycles from now until every drive has stopped following setpoints
int cycles_to_drives_stopped(RunnerRig& rig, int max_cycles = 100) {
  return rig.cycles_until([&] { return rig.drives_stopped(); }, max_cycles);
}

// the measured reaction, for docs/hardware.md
void report(const char* fault, int seen, int stopped) {
  std::printf("[ reaction ] %s: seen after %d cycles, drives stopped %d cycles later\n", fault, seen, stopped);
}

TEST(RunnerFaults, EmcyFromOneDriveQuickStopsEveryDriveWithinTwoCycles) {
  RunnerRig rig;
  rig.boot();
  rig.drives[5]->raise_fault(0x2310);  // continuous over-current
  const int seen = cycles_to_state(rig, SafetyState::QuickStop);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, kSafeStopCycles);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::DriveFault);
  report("EMCY", seen, 0);
  // the others brake in quick stop; the faulted one is in Fault
  EXPECT_TRUE(rig.drives_stopped());
  for (int i = 0; i < kAxes; ++i)
    EXPECT_EQ(rig.drives[i]->state(), i == 5 ? cia402::State::Fault : cia402::State::QuickStopActive) << i;
}

TEST(RunnerFaults, LostHeartbeatIsSeenWithinTheTimeoutAndStopsWithinTwoCyclesOfIt) {
  RunnerRig rig;
  rig.boot();
  rig.drives[3]->set_heartbeat_silent(true);
  const int seen = rig.cycles_until(
      [&] { return rig.master->axis(3).health() == AxisHealth::HeartbeatLost; }, 50);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, rig.config.drives.heartbeat_timeout_cycles + 2);
  // the supervisor reacts in the cycle it is seen; the drives follow at the next SYNC
  EXPECT_EQ(rig.runner->supervisor().state(), SafetyState::QuickStop);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::HeartbeatLost);
  const int stopped = rig.drives_stopped() ? 0 : cycles_to_drives_stopped(rig, 10);
  ASSERT_GE(stopped, 0);
  EXPECT_LE(stopped, kSafeStopCycles);
  report("lost heartbeat", seen, stopped);
}

TEST(RunnerFaults, BusOffQuickStopsAtOnceAndTheDrivesStopThemselvesWithinTwoCycles) {
  RunnerRig rig;
  rig.boot();
  FaultPlan plan;
  FaultRule off;
  off.kind = FaultKind::ForceState;
  off.state = BusState::BusOff;
  off.port = "master";
  off.start = rig.clock.now();
  plan.add(off);
  rig.bus.set_fault_plan(plan);
  const int seen = cycles_to_state(rig, SafetyState::QuickStop);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, kSafeStopCycles);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::BusOff);
  // nothing reaches the drives now: they stop on the lost SYNC
  const int stopped = rig.drives_stopped() ? 0 : cycles_to_drives_stopped(rig, 50);
  ASSERT_GE(stopped, 0);
  EXPECT_LE(seen + stopped, kSafeStopCycles);
  for (const auto& d : rig.drives) EXPECT_EQ(d->state(), cia402::State::Fault);
  report("bus-off", seen, stopped);
}

TEST(RunnerFaults, FullTransmitQueueQuickStopsWithinTwoCyclesOfTheRefusedFrames) {
  RunnerRig rig;
  rig.boot();
  FaultPlan plan;
  FaultRule full;
  full.kind = FaultKind::TxQueueFull;
  full.port = "master";
  full.start = rig.clock.now();
  full.end = rig.clock.now() + 0.1;  // 5 cycles, then the queue drains
  plan.add(full);
  rig.bus.set_fault_plan(plan);
  // the cycle the first frame is refused in: the heartbeat of a cycle's read
  // or its RPDOs, whichever comes first (the master's heartbeat phase)
  const std::uint64_t failures = rig.master->stats().send_failures;
  int refused = -1;
  const int seen = rig.cycles_until([&] {
    if (refused < 0 && rig.master->stats().send_failures > failures) refused = static_cast<int>(rig.cycles);
    return rig.runner->supervisor().state() == SafetyState::QuickStop;
  }, 100);
  ASSERT_GT(seen, 0);
  ASSERT_GE(refused, 0);
  const int from_refused = seen - (refused - static_cast<int>(rig.cycles - seen));  // cycles after that one
  EXPECT_LE(seen, rig.config.safety.transmit_fail_cycles + 1);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::TransmitFailed);
  // no SYNC reaches the drives either: they stop on its loss
  const int stopped = rig.drives_stopped() ? 0 : cycles_to_drives_stopped(rig, 20);
  ASSERT_GE(stopped, 0);
  EXPECT_LE(from_refused + stopped, kSafeStopCycles);
  report("full transmit queue (5 cycles)", seen, stopped);
}

TEST(RunnerFaults, AHungRunnerIsStoppedByTheDrivesWithinTwoCycles) {
  // "stopped command PDOs": the loop stops sending (RPDOs, SYNC and its
  // heartbeat); the drives stop by themselves on the lost SYNC
  RunnerRig rig;
  rig.boot();
  rig.cycling = false;
  const int stopped = cycles_to_drives_stopped(rig, 50);
  ASSERT_GT(stopped, 0);
  EXPECT_LE(stopped, kSafeStopCycles);
  for (const auto& d : rig.drives) EXPECT_EQ(d->sync_losses(), 1);
  for (const auto& d : rig.drives) EXPECT_EQ(d->state(), cia402::State::Fault);
  report("hung runner (no RPDOs, SYNC or heartbeat)", 0, stopped);
}

TEST(RunnerFaults, TheEmergencyStopIsObservedAndQuickStopsWithinTwoCycles) {
  // the hard-wired stop cuts the power stages; the runner only sees the
  // drives' statusword lose its voltage bit
  RunnerRig rig;
  rig.boot();
  for (auto& d : rig.drives) d->set_power_stage_voltage(false);
  const int seen = cycles_to_state(rig, SafetyState::QuickStop);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, kSafeStopCycles);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::EmergencyStop);
  report("emergency stop", seen, 0);
  // released: still stopped until the operator recovers
  for (auto& d : rig.drives) d->set_power_stage_voltage(true);
  rig.step();
  rig.step();
  EXPECT_NE(rig.runner->supervisor().state(), SafetyState::Active);
  EXPECT_TRUE(rig.runner->supervisor().recover());
  EXPECT_GT(cycles_to_state(rig, SafetyState::Active, 50), 0);
}

TEST(RunnerFaults, CameraStallSendsTheRodsToTheSafePose) {
  RunnerRig rig;
  rig.boot();
  rig.camera.frames_on = false;
  const int stale_cycles = static_cast<int>(std::floor(rig.config.safety.camera_stale / rig.config.period + 1e-9)) + 1;
  const int seen = cycles_to_state(rig, SafetyState::SafePose);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, stale_cycles + kSafeStopCycles);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::CameraStale);
  report("camera stall (safe pose)", seen, -1);
  EXPECT_TRUE(rig.runner->last_decision().ball_unknown);
  // the rods arrive at the safe pose and stay enabled
  rig.cycles_until([] { return false; }, 150);
  const RodStates rods = rod_states(*rig.master);
  for (const RodState& r : rods) {
    EXPECT_NEAR(r.slide, rig.config.safety.safe_slide, 0.005);
    EXPECT_NEAR(r.angle, rig.config.safety.safe_angle, 0.05);
  }
  EXPECT_FALSE(rig.drives_stopped());
  // frames and ball back: play resumes by itself
  rig.camera.frames_on = true;
  EXPECT_GT(cycles_to_state(rig, SafetyState::Active, 5), 0);
}

TEST(RunnerFaults, BallLostSendsTheRodsToTheSafePose) {
  RunnerRig rig;
  rig.boot();
  rig.camera.ball_visible = false;
  const int stale_cycles = static_cast<int>(std::floor(rig.config.safety.camera_stale / rig.config.period + 1e-9)) + 1;
  const int seen = cycles_to_state(rig, SafetyState::SafePose);
  ASSERT_GT(seen, 0);
  EXPECT_LE(seen, stale_cycles + kSafeStopCycles);
  EXPECT_EQ(rig.runner->supervisor().last_cause(), SafetyCause::BallLost);
  report("ball lost (safe pose)", seen, -1);
}

TEST(RunnerFaults, DroppedAndDelayedFramesAreRiddenOutWithoutAStop) {
  RunnerRig rig;
  rig.boot();
  FaultPlan plan;
  FaultRule drop;
  drop.kind = FaultKind::Drop;
  drop.probability = 0.02;
  drop.start = rig.clock.now();
  FaultRule delay;
  delay.kind = FaultKind::Delay;
  delay.probability = 0.05;
  delay.delay = 0.003;
  delay.start = rig.clock.now();
  plan.add(drop).add(delay);
  rig.bus.set_fault_plan(plan);
  // 10 s of play with a frame in fifty lost and one in twenty 3 ms late
  for (int k = 0; k < 500; ++k) rig.step();
  EXPECT_EQ(rig.runner->supervisor().state(), SafetyState::Active);
  EXPECT_GT(rig.bus.stats().dropped, 100u);
  EXPECT_GT(rig.bus.stats().delayed, 200u);
  EXPECT_FALSE(rig.drives_stopped());
}

TEST(RunnerFaults, RecoveryAfterAFaultIsExplicitAndNeedsTheCauseGone) {
  RunnerRig rig;
  rig.boot();
  rig.drives[2]->raise_fault(0x4310);  // over-temperature
  ASSERT_GT(cycles_to_state(rig, SafetyState::QuickStop), 0);
  ASSERT_GT(cycles_to_state(rig, SafetyState::Disabled, 60), 0);
  EXPECT_FALSE(rig.runner->supervisor().recover());  // the drive is still in Fault
  // the operator clears the condition and resets the drive's fault
  rig.drives[2]->clear_fault_condition();
  rig.master->reset_fault(-1);
  rig.cycles_until([&] { return rig.master->axis(2).health() != AxisHealth::Fault; }, 20);
  rig.step();
  EXPECT_TRUE(rig.runner->supervisor().recover());
  // the drives come back to Operation enabled and play resumes
  EXPECT_GT(cycles_to_state(rig, SafetyState::Active, 50), 0);
  EXPECT_GT(rig.cycles_until([&] { return all_axes_ok(*rig.master); }, 50), 0);
}

}  // namespace
}  // namespace kicker
