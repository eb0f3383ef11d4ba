// DriveMaster against eight FakeCia402Drives on the in-process bus, on a
// ManualClock in 1 ms ticks with a 20 ms cycle: boot (NMT, SDO configuration
// of limits incl. 0x6073, PDO mapping), enable, cyclic position following
// within the limits, torque limit → max current, heartbeat loss (by the
// master, in cycles), EMCY → fault, fault reset, bus-off, failed boots, and
// what the drives do without the master (0x1016 and 0x6007 read back).
#include "kicker/hardware/drives/drive_master.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "drives_test_util.h"
#include "kicker/hardware/drives/axis_scaling.h"
#include "kicker/hardware/drives/pdo.h"

namespace kicker {
namespace {

using canopen::NmtState;
using cia402::State;
using Phase = DriveMaster::Phase;
using test::Rig;
namespace od = canopen::od;

constexpr RodRole kDef = RodRole::Defender;

// ---- boot -------------------------------------------------------------------

TEST(DriveMasterBoot, BringsAllEightDrivesToOperationalWithinTheBootTimeout) {
  Rig r;
  r.master->start();
  EXPECT_EQ(r.master->phase(), Phase::Resetting);
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Operational; }, 50)) << r.master->failure();
  EXPECT_LE(r.cycles, 10);  // ~50 SDO round trips per drive at one per millisecond
  for (int i = 0; i < kAxes; ++i) {
    EXPECT_EQ(r.drives[static_cast<std::size_t>(i)]->nmt_state(), NmtState::Operational);
    EXPECT_EQ(r.master->axis(i).feedback().nmt, NmtState::Operational);
  }
  r.run_cycles(1);
  EXPECT_TRUE(r.all(AxisHealth::Disabled));  // not enabled yet
}

TEST(DriveMasterBoot, WritesHeartbeatsLimitsIncludingMaxCurrentAndTheMode) {
  Rig r;
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Operational; }, 50));
  for (int i = 0; i < kAxes; ++i) {
    const AxisConfig& a = r.config.axes[static_cast<std::size_t>(i)];
    const auto& od = r.drives[static_cast<std::size_t>(i)]->objects();
    SCOPED_TRACE(a.name);
    EXPECT_EQ(od.raw(od::kProducerHeartbeat), 20u);
    EXPECT_EQ(od.raw(od::kConsumerHeartbeat), (1u << 16) | 150u);
    EXPECT_EQ(od.raw(od::kAbortConnectionOption), 3u);  // quick stop
    EXPECT_EQ(od.raw(od::kMotorRatedCurrent), static_cast<std::uint32_t>(a.rated_current * 1000));
    EXPECT_EQ(od.raw(od::kMaxCurrent), current_limit_permille(a, a.max_force));
    EXPECT_GT(od.raw(od::kMaxCurrent), 0u);
    EXPECT_EQ(od.raw(od::kMaxProfileVelocity), speed_to_counts(a, a.max_speed));
    EXPECT_EQ(od.raw(od::kMaxAcceleration), accel_to_counts(a, a.max_accel));
    EXPECT_EQ(od.value(od::kModesOfOperation), 8);  // cyclic synchronous position
    EXPECT_EQ(od.raw(od::kInterpolationPeriodValue), 20u);
    EXPECT_EQ(od.value(od::kInterpolationPeriodIndex), -3);
    if (a.kind == AxisKind::Slide) {
      EXPECT_EQ(od.value(od::kSoftwareLimitMin), to_counts(a, -a.max_position));
      EXPECT_EQ(od.value(od::kSoftwareLimitMax), to_counts(a, a.max_position));
    } else {
      EXPECT_EQ(od.value(od::kSoftwareLimitMin), od.value(od::kSoftwareLimitMax));  // none on the hinge
    }
  }
}

TEST(DriveMasterBoot, ConfiguresTheFixedPdoMappingSynchronousToSync) {
  Rig r;
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Operational; }, 50));
  const auto& od = r.drive(kDef, AxisKind::Slide).objects();
  const std::uint8_t n = r.config.axis(kDef, AxisKind::Slide).node_id;
  for (const canopen::PdoLayout& p : canopen::pdo_layouts()) {
    SCOPED_TRACE(p.mapping_index());
    EXPECT_EQ(od.raw({p.communication_index(), 1, 4}), p.cob_base + n);  // valid
    EXPECT_EQ(od.raw({p.communication_index(), 2, 1}), 1u);              // every SYNC
    ASSERT_EQ(od.raw({p.mapping_index(), 0, 1}), static_cast<std::uint32_t>(p.count));
    for (int k = 0; k < p.count; ++k)
      EXPECT_EQ(od.raw({p.mapping_index(), static_cast<std::uint8_t>(k + 1), 4}),
                canopen::mapping_entry(p.objects[static_cast<std::size_t>(k)]));
  }
}

TEST(DriveMasterBoot, LostSdoAnswerIsRetriedAndTheBootSucceeds) {
  FaultRule drop;
  drop.kind = FaultKind::Drop;
  drop.id = 0x5A1;  // the defender slide's SDO responses
  drop.count = 2;
  Rig r(test::shipped_drives(), FaultPlan{}.add(drop));
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Operational; }, 50)) << r.master->failure();
  EXPECT_EQ(r.master->stats().sdo_retries, 2u);
}

TEST(DriveMasterBoot, SdoAbortFailsTheBootNamingNodeObjectAndReason) {
  DrivesConfig cfg = test::shipped_drives();
  Rig r(cfg);
  // a defender turn drive whose power stage takes at most 1.2 × rated current
  const AxisConfig& a = cfg.axis(kDef, AxisKind::Turn);
  FakeCia402Drive::Params p = FakeCia402Drive::params_for(a, 0.003);
  p.peak_current_permille = 200;
  auto& slot = r.drives[static_cast<std::size_t>(axis_index(kDef, AxisKind::Turn))];
  slot = std::make_unique<FakeCia402Drive>(p, *r.ports[static_cast<std::size_t>(axis_index(kDef, AxisKind::Turn))]);
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Failed; }, 50));
  const std::string& why = r.master->failure();
  EXPECT_NE(why.find("defender.turn"), std::string::npos) << why;
  EXPECT_NE(why.find("0x22"), std::string::npos) << why;
  EXPECT_NE(why.find("0x6073"), std::string::npos) << why;
  EXPECT_NE(why.find("0x06090030"), std::string::npos) << why;
  r.run_cycles(1);
  EXPECT_TRUE(r.all(AxisHealth::ConfigFailed));
}

TEST(DriveMasterBoot, SilentDriveTimesTheBootOutNamingIt) {
  Rig r;
  r.drives.pop_back();  // the attacker turn drive is unplugged (its port stays, silent)
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Failed; }, 200));
  const std::string& why = r.master->failure();
  EXPECT_NE(why.find("attacker.turn"), std::string::npos) << why;
  EXPECT_NE(why.find("timed out"), std::string::npos) << why;
  EXPECT_EQ(why.find("defender"), std::string::npos) << why;  // only the missing one
  EXPECT_GE(static_cast<double>(r.cycles) * r.config.sync_period, r.config.boot_timeout - 1e-9);
}

// ---- enable and motion ------------------------------------------------------

TEST(DriveMasterMotion, EnableSequencesEveryDriveToOperationEnabledInThreeCycles) {
  Rig r;
  r.master->start();
  ASSERT_TRUE(r.run_until([&] { return r.master->phase() == Phase::Operational; }, 50));
  r.master->set_enabled(true);
  int cycles = 0;
  while (!r.all(AxisHealth::Ok) && cycles < 10) {
    r.run_cycles(1);
    ++cycles;
  }
  EXPECT_TRUE(r.all(AxisHealth::Ok));
  // shutdown, switch on, enable operation: one controlword per cycle, and the
  // statusword comes back one cycle later
  EXPECT_LE(cycles, 5);
  for (auto& d : r.drives) EXPECT_EQ(d->state(), State::OperationEnabled);
}

TEST(DriveMasterMotion, DisableBringsEveryDriveBackToSwitchOnDisabled) {
  Rig r;
  r.boot_and_enable();
  r.master->set_enabled(false);
  r.run_cycles(6);
  for (auto& d : r.drives) EXPECT_EQ(d->state(), State::SwitchOnDisabled);
  EXPECT_TRUE(r.all(AxisHealth::Disabled));
}

TEST(DriveMasterMotion, SlideFollowsAStepWithinItsSpeedAndAccelerationLimits) {
  Rig r;
  r.boot_and_enable();
  AxisSetpoint& sp = r.setpoint(kDef, AxisKind::Slide);
  sp.position = 0.17;
  sp.speed_limit = 0.5;
  sp.accel_limit = 2.0;
  // what the master commands each cycle (the drive's 0x607A after the SYNC)
  const double dt = r.config.sync_period, counts = 240000;
  double prev = 0, prev_v = 0, max_v = 0, max_a = 0;
  for (int c = 0; c < 50; ++c) {
    r.run_cycles(1);
    ASSERT_TRUE(r.axis(kDef, AxisKind::Slide).feedback().fresh);
    const double target = static_cast<double>(r.drive(kDef, AxisKind::Slide).objects().value(od::kTargetPosition)) / counts;
    const double v = (target - prev) / dt;
    max_v = std::max(max_v, std::abs(v));
    max_a = std::max(max_a, std::abs(v - prev_v) / dt);
    prev = target;
    prev_v = v;
  }
  EXPECT_LE(max_v, 0.5 + 1.0 / counts / dt);  // one count of rounding
  EXPECT_GT(max_v, 0.49);                      // it did use the speed it was given
  EXPECT_LE(max_a, 2.0 * 1.125 + 2.0 / counts / dt / dt);
  // and the drive got there: feedback in SI, one count
  const AxisFeedback& fb = r.axis(kDef, AxisKind::Slide).feedback();
  EXPECT_NEAR(fb.position, 0.17, 1.0 / counts);
  EXPECT_NEAR(fb.velocity, 0.0, 1e-3);
  EXPECT_NEAR(r.drive(kDef, AxisKind::Slide).position(), 0.17 * counts, 1.0);
  EXPECT_EQ(r.axis(kDef, AxisKind::Slide).health(), AxisHealth::Ok);
}

TEST(DriveMasterMotion, SlideTargetIsClippedToTheTravel) {
  Rig r;
  r.boot_and_enable();
  r.setpoint(RodRole::Midfield, AxisKind::Slide).position = 0.5;  // travel ±0.058
  r.run_cycles(30);
  EXPECT_NEAR(r.axis(RodRole::Midfield, AxisKind::Slide).feedback().position, 0.058, 1e-5);
}

TEST(DriveMasterMotion, TurnFollowsASineWithinTwoCyclesOfLag) {
  Rig r;
  r.boot_and_enable();
  const double dt = r.config.sync_period;
  std::vector<double> commanded;
  double worst = 0;
  for (int c = 0; c < 100; ++c) {
    const double t = c * dt;
    r.setpoint(kDef, AxisKind::Turn).position = 0.8 * std::sin(2 * M_PI * 1.0 * t);  // 1 Hz, 5 rad/s peak
    commanded.push_back(r.setpoint(kDef, AxisKind::Turn).position);
    r.run_cycles(1);
    // feedback of cycle c reflects the command of cycle c − 2 (one cycle to
    // the drive, one back)
    if (c >= 10) worst = std::max(worst, std::abs(r.axis(kDef, AxisKind::Turn).feedback().position - commanded[c - 2]));
  }
  EXPECT_LT(worst, 1e-3);  // rad
}

TEST(DriveMasterMotion, FeedbackIsInSiUnitsThroughDirectionAndOffset) {
  DrivesConfig cfg = test::shipped_drives();
  AxisConfig& a = cfg.axes[static_cast<std::size_t>(axis_index(RodRole::Attacker, AxisKind::Slide))];
  a.direction = -1;
  a.offset_counts = 5000;
  Rig r(cfg);
  r.boot_and_enable();
  EXPECT_NEAR(r.axis(RodRole::Attacker, AxisKind::Slide).feedback().position, 0.0, 1e-9);  // counts 5000
  r.setpoint(RodRole::Attacker, AxisKind::Slide).position = 0.05;
  r.run_cycles(30);
  EXPECT_NEAR(r.drive(RodRole::Attacker, AxisKind::Slide).position(), 5000 - 0.05 * 240000, 1.0);
  EXPECT_NEAR(r.axis(RodRole::Attacker, AxisKind::Slide).feedback().position, 0.05, 1e-5);
}

TEST(DriveMasterMotion, TorqueLimitIsSentAsMaxCurrentEveryCycle) {
  Rig r;
  r.boot_and_enable();
  const AxisConfig& a = r.config.axis(kDef, AxisKind::Turn);
  r.setpoint(kDef, AxisKind::Turn).force_limit = 0.1;  // N m: a SoftBlock
  r.run_cycles(2);
  EXPECT_EQ(r.drive(kDef, AxisKind::Turn).objects().raw(od::kMaxCurrent), 25u);  // 0.1 A of 4 A
  r.setpoint(kDef, AxisKind::Turn).force_limit = AxisSetpoint::kMax;
  r.run_cycles(2);
  EXPECT_EQ(r.drive(kDef, AxisKind::Turn).objects().raw(od::kMaxCurrent), current_limit_permille(a, a.max_force));
}

TEST(DriveMasterMotion, LowForceLimitSlowsTheMotionAndShowsInTheActualForce) {
  // the drive can only accelerate the load with the current it is allowed
  auto lag_after_half_a_second = [](double force_limit, double* peak_force) {
    Rig r;
    r.boot_and_enable();
    r.setpoint(kDef, AxisKind::Slide).position = 0.15;
    r.setpoint(kDef, AxisKind::Slide).force_limit = force_limit;
    *peak_force = 0;
    for (int c = 0; c < 25; ++c) {
      r.run_cycles(1);
      *peak_force = std::max(*peak_force, std::abs(r.axis(kDef, AxisKind::Slide).feedback().force));
    }
    return 0.15 - r.axis(kDef, AxisKind::Slide).feedback().position;
  };
  double strong_force = 0, weak_force = 0;
  const double strong = lag_after_half_a_second(AxisSetpoint::kMax, &strong_force);
  const double weak = lag_after_half_a_second(1.0, &weak_force);  // 1 N on 1.4 kg: 0.7 m/s²
  EXPECT_LT(strong, 0.001);
  EXPECT_GT(weak, 0.05);
  EXPECT_LE(weak_force, 1.0 + 0.02);  // never more than allowed (one ‰ step)
  EXPECT_GT(weak_force, 0.8);
  EXPECT_GT(strong_force, 3.0);  // 3.8 m/s² × 1.4 kg ≈ 5.3 N
}

TEST(DriveMasterMotion, ProfilePositionModeHandsTheTargetToTheDrive) {
  DrivesConfig cfg = test::shipped_drives();
  cfg.mode = DrivesConfig::Mode::ProfilePosition;
  Rig r(cfg);
  r.boot_and_enable();
  EXPECT_EQ(r.drive(kDef, AxisKind::Slide).objects().value(od::kModesOfOperation), 1);
  AxisSetpoint& sp = r.setpoint(kDef, AxisKind::Slide);
  sp.position = -0.1;
  sp.speed_limit = 0.4;
  r.run_cycles(2);
  EXPECT_EQ(r.drive(kDef, AxisKind::Slide).objects().raw(od::kProfileVelocity), 96000u);  // 0.4 m/s
  EXPECT_EQ(r.drive(kDef, AxisKind::Slide).objects().value(od::kTargetPosition), -24000);
  double max_v = 0;
  for (int c = 0; c < 30; ++c) {
    r.run_cycles(1);
    max_v = std::max(max_v, std::abs(r.axis(kDef, AxisKind::Slide).feedback().velocity));
  }
  EXPECT_NEAR(r.axis(kDef, AxisKind::Slide).feedback().position, -0.1, 1e-5);
  EXPECT_LE(max_v, 0.4 + 1e-3);
  EXPECT_GT(max_v, 0.35);
  // a new target is taken on the next new-set-point edge
  sp.position = 0.05;
  r.run_cycles(30);
  EXPECT_NEAR(r.axis(kDef, AxisKind::Slide).feedback().position, 0.05, 1e-5);
}

// ---- health -----------------------------------------------------------------

TEST(DriveMasterHealth, LostHeartbeatIsReportedAfterTheConfiguredCycles) {
  Rig r;
  r.boot_and_enable();
  r.drive(RodRole::Midfield, AxisKind::Turn).set_heartbeat_silent(true);
  int cycles = 0;
  while (r.axis(RodRole::Midfield, AxisKind::Turn).health() != AxisHealth::HeartbeatLost && cycles < 20) {
    r.run_cycles(1);
    ++cycles;
  }
  ASSERT_EQ(r.axis(RodRole::Midfield, AxisKind::Turn).health(), AxisHealth::HeartbeatLost);
  // the heartbeat of the cycle the producer stopped in may still have arrived:
  // reported on the 3rd or 4th cycle (master_timeout_cycles = 3)
  EXPECT_GE(cycles, r.config.heartbeat_timeout_cycles);
  EXPECT_LE(cycles, r.config.heartbeat_timeout_cycles + 1);
  EXPECT_GT(r.axis(RodRole::Midfield, AxisKind::Turn).heartbeat_age_cycles(), r.config.heartbeat_timeout_cycles);
  for (int i = 0; i < kAxes; ++i)
    if (i != axis_index(RodRole::Midfield, AxisKind::Turn)) {
      EXPECT_EQ(r.master->axis(i).health(), AxisHealth::Ok);
    }
  // and it comes back with the heartbeat
  r.drive(RodRole::Midfield, AxisKind::Turn).set_heartbeat_silent(false);
  r.run_cycles(2);
  EXPECT_EQ(r.axis(RodRole::Midfield, AxisKind::Turn).health(), AxisHealth::Ok);
}

TEST(DriveMasterHealth, EmcyIsReportedAsFaultWithItsCode) {
  Rig r;
  r.boot_and_enable();
  r.drive(RodRole::Goalkeeper, AxisKind::Slide).raise_fault(canopen::kEmcyOverCurrent);
  r.run_cycles(1);
  const AxisFeedback& fb = r.axis(RodRole::Goalkeeper, AxisKind::Slide).feedback();
  EXPECT_EQ(fb.health, AxisHealth::Fault);
  EXPECT_EQ(fb.error_code, canopen::kEmcyOverCurrent);
  EXPECT_EQ(fb.error_register, 0x03);
  r.run_cycles(1);
  EXPECT_EQ(r.axis(RodRole::Goalkeeper, AxisKind::Slide).feedback().state, State::Fault);
  EXPECT_EQ(r.axis(RodRole::Goalkeeper, AxisKind::Turn).health(), AxisHealth::Ok);
  EXPECT_EQ(r.master->stats().emcy_received, 1u);
}

TEST(DriveMasterHealth, FaultResetRecoversOnceTheConditionIsGone) {
  Rig r;
  r.boot_and_enable();
  FakeCia402Drive& d = r.drive(RodRole::Attacker, AxisKind::Turn);
  const int ai = axis_index(RodRole::Attacker, AxisKind::Turn);
  d.raise_fault(canopen::kEmcyOverTemperature);
  r.run_cycles(2);
  ASSERT_EQ(r.master->axis(ai).health(), AxisHealth::Fault);
  // still hot: the reset is refused and the fault stays
  r.master->reset_fault(ai);
  r.run_cycles(6);
  EXPECT_EQ(r.master->axis(ai).health(), AxisHealth::Fault);
  EXPECT_EQ(d.state(), State::Fault);
  // cooled down: reset, and the enable sequence runs again
  d.clear_fault_condition();
  r.master->reset_fault(ai);
  ASSERT_TRUE(r.run_until([&] { return r.master->axis(ai).health() == AxisHealth::Ok; }, 10));
  EXPECT_EQ(d.state(), State::OperationEnabled);
  EXPECT_EQ(r.master->axis(ai).feedback().error_code, 0);
}

TEST(DriveMasterHealth, DrivesQuickStopWhenTheMasterFallsSilentAndSayWhy) {
  Rig r;
  r.boot_and_enable();
  // (the SYNC watchdog off: it would fault the drives after 50 ms, first)
  for (auto& d : r.drives) d->set_sync_watchdog(0);
  // the master stops (no cycles, no heartbeat) for 0.3 s: longer than the
  // drives' 0.15 s consumer timeout
  for (int k = 0; k < 300; ++k) {
    r.clock.advance(Rig::kTick);
    for (auto& d : r.drives) d->poll();
  }
  for (auto& d : r.drives) {
    EXPECT_EQ(d->heartbeat_timeouts(), 1);
    EXPECT_EQ(d->state(), State::QuickStopActive);  // the abort-connection option, 0x6007 = 3
  }
  r.run_cycles(2);
  for (int i = 0; i < kAxes; ++i) {
    EXPECT_EQ(r.master->axis(i).health(), AxisHealth::Fault);
    EXPECT_EQ(r.master->axis(i).feedback().error_code, canopen::kEmcyHeartbeat);
  }
  // the master is back: a reset clears it (the heartbeat is the condition)
  r.master->reset_fault();
  EXPECT_TRUE(r.run_until([&] { return r.all(AxisHealth::Ok); }, 10));
}

TEST(DriveMasterHealth, BusOffIsReportedOnEveryAxisAndTheDrivesStopOnTheLostSync) {
  FaultRule off;
  off.kind = FaultKind::ForceState;
  off.state = BusState::BusOff;
  off.port = "master";
  off.start = 101.0;
  off.end = 101.06;  // with the 50 ms heartbeat period, within the drives' 150 ms consumer timeout
  Rig r(test::shipped_drives(), FaultPlan{}.add(off));
  r.boot_and_enable();
  ASSERT_LT(r.clock.now(), 101.0);
  while (r.clock.now() < 101.02) r.tick();
  r.run_cycles(1);
  EXPECT_TRUE(r.all(AxisHealth::BusOff));
  EXPECT_EQ(r.master->bus_state(), BusState::BusOff);
  EXPECT_GT(r.master->stats().send_failures, 0u);
  while (r.clock.now() < 101.06) r.tick();
  // 60 ms without a SYNC: every drive took its SYNC watchdog's fault reaction
  ASSERT_TRUE(r.run_until([&] { return r.all(AxisHealth::Fault); }, 5));
  EXPECT_EQ(r.master->bus_state(), BusState::Active);
  for (const auto& d : r.drives) EXPECT_EQ(d->sync_losses(), 1);
  // a fault reset brings them back
  r.master->reset_fault(-1);
  const bool recovered = r.run_until([&] { return r.all(AxisHealth::Ok); }, 10);
  for (int i = 0; i < kAxes; ++i)
    EXPECT_EQ(r.master->axis(i).health(), AxisHealth::Ok)
        << r.master->axis(i).config().name << ": " << axis_health_name(r.master->axis(i).health()) << " "
        << cia402::state_name(r.master->axis(i).feedback().state) << " timeouts "
        << r.drives[static_cast<std::size_t>(i)]->heartbeat_timeouts();
  ASSERT_TRUE(recovered);
  EXPECT_EQ(r.master->bus_state(), BusState::Active);
}

TEST(DriveMasterHealth, RebootedDriveDuringOperationFailsTheMaster) {
  Rig r;
  r.boot_and_enable();
  for (auto& d : r.drives) d->set_sync_watchdog(0);  // the heartbeat alone
  r.drive(kDef, AxisKind::Slide).power_cycle();
  r.run_cycles(2);
  EXPECT_EQ(r.master->phase(), Phase::Failed);
  EXPECT_NE(r.master->failure().find("defender.slide"), std::string::npos) << r.master->failure();
  EXPECT_EQ(r.axis(kDef, AxisKind::Slide).health(), AxisHealth::ConfigFailed);
  // the failed master falls silent: every other drive aborts the connection
  r.run_cycles(10);
  for (int i = 0; i < kAxes; ++i) {
    if (i == axis_index(kDef, AxisKind::Slide)) continue;  // rebooted: not watching yet
    EXPECT_EQ(r.drives[static_cast<std::size_t>(i)]->heartbeat_timeouts(), 1) << r.config.axes[static_cast<std::size_t>(i)].name;
    EXPECT_EQ(r.drives[static_cast<std::size_t>(i)]->state(), State::QuickStopActive);
  }
}

TEST(DriveMasterBoot, ReadsBackTheHeartbeatConsumerAndAbortConnectionOptionOfEveryDrive) {
  Rig r;
  std::unique_ptr<CanTransport> listener = r.bus->attach("listener");
  std::map<std::pair<int, std::uint16_t>, int> reads;  // (node, index) → upload requests seen
  auto listen = [&] {
    for (CanEvent e = listener->receive(0); e.kind != CanEvent::Kind::None; e = listener->receive(0)) {
      const CanFrame& f = e.frame;
      if ((f.id & 0x780) != canopen::kSdoRxBase || f.length != 8 || f.data[0] != 0x40) continue;
      ++reads[{static_cast<int>(f.id & 0x7F), static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8))}];
    }
    return r.master->phase() == Phase::Operational;
  };
  r.master->start();
  ASSERT_TRUE(r.run_until(listen, 50)) << r.master->failure();
  for (const AxisConfig& a : r.config.axes) {
    SCOPED_TRACE(a.name);
    EXPECT_EQ((reads[{a.node_id, 0x1016}]), 1);
    EXPECT_EQ((reads[{a.node_id, 0x6007}]), 1);
  }
  EXPECT_EQ(reads.size(), 2u * kAxes);  // nothing else is read
}

// a drive that confirms the writes of 0x6007 (or 0x1016) but keeps its old
// value would run on without the master: the boot fails, naming it, and no
// drive is enabled
void expect_refused(const canopen::ObjectId& ignored, const std::string& object_text) {
  Rig r;
  FakeCia402Drive& bad = r.drive(kDef, AxisKind::Turn);
  bad.ignore_writes_to(ignored);
  r.master->start();
  r.master->set_enabled(true);
  r.run_cycles(60);
  ASSERT_EQ(r.master->phase(), Phase::Failed);
  EXPECT_NE(r.master->failure().find("defender.turn"), std::string::npos) << r.master->failure();
  EXPECT_NE(r.master->failure().find(object_text), std::string::npos) << r.master->failure();
  EXPECT_NE(r.master->failure().find("no drive is enabled"), std::string::npos) << r.master->failure();
  for (const auto& d : r.drives) EXPECT_NE(d->state(), State::OperationEnabled);
  EXPECT_TRUE(r.all(AxisHealth::ConfigFailed));
}

TEST(DriveMasterBoot, RefusesToEnableWhenADriveDidNotTakeItsAbortConnectionOption) {
  expect_refused(od::kAbortConnectionOption, "read of 0x6007:00");
}

TEST(DriveMasterBoot, RefusesToEnableWhenADriveDidNotTakeItsConsumerHeartbeat) {
  expect_refused(od::kConsumerHeartbeat, "read of 0x1016:01");
}

}  // namespace
}  // namespace kicker
