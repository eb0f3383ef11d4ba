// FakeCia402Drive on its own, driven frame by frame from a test port: boot-up,
// SDO server and its aborts, NMT, PDO rules, the 402 state machine through an
// RPDO, heartbeat consumer timeout and its abort-connection action, faults
// and EMCY on demand; the motor, its own or external (the virtual table's
// simulated rod: encoder set from outside, the request read back).
#include "kicker/hardware/drives/fake_cia402_drive.h"

#include <gtest/gtest.h>

#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/pdo.h"
#include "kicker/hardware/drives/sdo.h"

namespace kicker {
namespace {

using namespace canopen;
using cia402::State;

constexpr std::uint8_t kNode = 0x21;

struct Bench {
  ManualClock clock{5.0};
  InProcessBus bus{clock};
  std::unique_ptr<CanTransport> master = bus.attach("master");
  std::unique_ptr<CanTransport> port = bus.attach("drive");
  FakeCia402Drive drive{params(), *port};

  static FakeCia402Drive::Params params() {
    FakeCia402Drive::Params p;
    p.node_id = kNode;
    p.accel_per_amp = 1e6;
    p.peak_current_permille = 3000;
    p.sync_loss_periods = 0;  // the SYNC watchdog has tests of its own
    return p;
  }
  void send(const CanFrame& f) { master->send(f, clock.now()); }
  std::vector<CanFrame> drain() {
    std::vector<CanFrame> out;
    for (CanEvent e = master->receive(0); e.kind != CanEvent::Kind::None; e = master->receive(0))
      if (e.kind == CanEvent::Kind::Frame) out.push_back(e.frame);
    return out;
  }
  // one SDO request and the drive's single answer
  SdoMessage sdo(const CanFrame& request) {
    send(request);
    drive.poll();
    std::vector<CanFrame> got = drain();
    for (const CanFrame& f : got)
      if (auto m = decode_sdo_response(f, kNode)) return *m;
    ADD_FAILURE() << "no SDO response";
    return {};
  }
  void write(std::uint16_t index, std::uint8_t sub, std::uint32_t v, std::uint8_t size) {
    SdoMessage m = sdo(sdo_download_request(kNode, index, sub, v, size));
    ASSERT_EQ(m.kind, SdoKind::DownloadResponse) << std::hex << index << ":" << int(sub) << " abort " << m.abort_code;
  }
  void boot() {
    drive.poll();
    drain();
  }
};

TEST(FakeCia402Drive, SendsItsBootUpMessageOnTheFirstPoll) {
  Bench b;
  b.drive.poll();
  std::vector<CanFrame> got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "721 [1] 00");
  EXPECT_EQ(b.drive.nmt_state(), NmtState::PreOperational);
  EXPECT_EQ(b.drive.state(), State::SwitchOnDisabled);
}

TEST(FakeCia402Drive, SdoReadOfTheDeviceTypeSaysCia402Servo) {
  Bench b;
  b.boot();
  b.send(sdo_upload_request(kNode, 0x1000, 0));
  b.drive.poll();
  std::vector<CanFrame> got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "5A1 [8] 43 00 10 00 92 01 02 00");
}

TEST(FakeCia402Drive, SdoAbortsWithTheSpecifiedCodes) {
  Bench b;
  b.boot();
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x6041, 0, 1, 2)).abort_code, kSdoAbortReadOnly);
  EXPECT_EQ(b.sdo(sdo_upload_request(kNode, 0x2345, 0)).abort_code, kSdoAbortNoObject);
  EXPECT_EQ(b.sdo(sdo_upload_request(kNode, 0x607D, 7)).abort_code, kSdoAbortNoSubindex);
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x6073, 0, 500, 4)).abort_code, kSdoAbortLength);
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x6073, 0, 3001, 2)).abort_code, kSdoAbortRange);  // above its peak
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x6060, 0, 3, 1)).abort_code, kSdoAbortRange);     // no velocity mode
  EXPECT_EQ(b.sdo(CanFrame::make(0x621, {0x21, 0x00, 0x10, 0x00, 0x10, 0, 0, 0})).abort_code, kSdoAbortCommand);
}

TEST(FakeCia402Drive, SdoWriteIsReadBack) {
  Bench b;
  b.boot();
  b.write(0x6073, 0, 884, 2);
  SdoMessage m = b.sdo(sdo_upload_request(kNode, 0x6073, 0));
  EXPECT_EQ(m.kind, SdoKind::UploadResponse);
  EXPECT_EQ(m.value, 884u);
  EXPECT_EQ(m.size, 2);
}

TEST(FakeCia402Drive, PdoMappingChangesOnlyWhileThePdoIsInvalid) {
  Bench b;
  b.boot();
  // RPDO1 is valid by default: its mapping is locked
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x1600, 0, 0, 1)).abort_code, kSdoAbortState);
  b.write(0x1400, 1, 0x80000221, 4);
  b.write(0x1600, 0, 0, 1);
  b.write(0x1600, 1, mapping_entry(od::kControlword), 4);
  b.write(0x1600, 2, 0x60410010, 4);  // statusword is read-only: not receivable
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x1600, 0, 2, 1)).abort_code, kSdoAbortNotMappable);
  b.write(0x1600, 0, 1, 1);
  EXPECT_EQ(b.sdo(sdo_download_request(kNode, 0x1600, 1, 0, 4)).abort_code, kSdoAbortState);  // count is not 0
}

TEST(FakeCia402Drive, NmtStartMakesItOperationalAndTheHeartbeatSaysSo) {
  Bench b;
  b.boot();
  b.write(0x1017, 0, 10, 2);  // 10 ms
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.drive.poll();
  b.drain();
  EXPECT_EQ(b.drive.nmt_state(), NmtState::Operational);
  b.clock.advance(0.010);
  b.drive.poll();
  std::vector<CanFrame> got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "721 [1] 05");
  b.send(nmt_frame(NmtCommand::Stop, 0));  // broadcast
  b.drive.poll();
  EXPECT_EQ(b.drive.nmt_state(), NmtState::Stopped);
}

TEST(FakeCia402Drive, ResetCommunicationRestoresDefaultsAndBootsAgain) {
  Bench b;
  b.boot();
  b.write(0x1017, 0, 10, 2);
  b.write(0x6073, 0, 500, 2);
  b.send(nmt_frame(NmtCommand::ResetCommunication, kNode));
  b.drive.poll();
  std::vector<CanFrame> got = b.drain();
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(to_string(got[0]), "721 [1] 00");
  EXPECT_EQ(b.drive.objects().raw(od::kProducerHeartbeat), 0u);  // communication area reset
  EXPECT_EQ(b.drive.objects().raw(od::kMaxCurrent), 500u);      // the application area kept
}

TEST(FakeCia402Drive, ControlwordThroughTheDefaultRpdoWalksTheStateMachine) {
  Bench b;
  b.boot();
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.drive.poll();
  // default RPDO1: controlword only, asynchronous (applied on reception)
  const std::uint16_t sequence[] = {0x0006, 0x0007, 0x000F};
  const State states[] = {State::ReadyToSwitchOn, State::SwitchedOn, State::OperationEnabled};
  for (int i = 0; i < 3; ++i) {
    b.send(CanFrame::make(0x221, {static_cast<std::uint8_t>(sequence[i]), 0}));
    b.drive.poll();
    EXPECT_EQ(b.drive.state(), states[i]);
    EXPECT_EQ(cia402::decode_statusword(b.drive.statusword()), states[i]);
  }
}

TEST(FakeCia402Drive, RaisedFaultSendsEmcyAndNeedsAClearedConditionToReset) {
  Bench b;
  b.boot();
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.drive.poll();
  b.drain();
  b.drive.raise_fault(kEmcyOverTemperature);
  b.drive.poll();
  std::vector<CanFrame> got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "0A1 [8] 10 42 09 00 00 00 00 00");
  EXPECT_EQ(b.drive.state(), State::Fault);
  EXPECT_EQ(b.drive.objects().raw(od::kErrorCode), kEmcyOverTemperature);
  // reset while the condition persists: stays in Fault
  b.send(CanFrame::make(0x221, {0x00, 0}));
  b.send(CanFrame::make(0x221, {0x80, 0}));
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::Fault);
  // condition gone: the next rising edge resets, with an "error reset" EMCY
  b.drive.clear_fault_condition();
  b.send(CanFrame::make(0x221, {0x00, 0}));
  b.send(CanFrame::make(0x221, {0x80, 0}));
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::SwitchOnDisabled);
  got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "0A1 [8] 00 00 00 00 00 00 00 00");
}

TEST(FakeCia402Drive, MasterHeartbeatTimeoutSendsEmcyAndFaultsByAbortConnectionOption) {
  Bench b;
  b.boot();
  b.write(0x1016, 1, (1u << 16) | 100, 4);  // watch node 1, 100 ms
  b.write(0x6007, 0, 1, 2);                 // fault
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.send(heartbeat_frame(1, NmtState::Operational));
  b.drive.poll();
  b.drain();
  b.clock.advance(0.1);
  b.drive.poll();
  EXPECT_EQ(b.drive.heartbeat_timeouts(), 0);  // exactly at the limit is still in time
  b.clock.advance(0.002);
  b.drive.poll();
  EXPECT_EQ(b.drive.heartbeat_timeouts(), 1);
  EXPECT_EQ(b.drive.state(), State::Fault);
  std::vector<CanFrame> got = b.drain();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(to_string(got[0]), "0A1 [8] 30 81 11 00 00 00 00 00");
  b.clock.advance(1.0);
  b.drive.poll();
  EXPECT_EQ(b.drive.heartbeat_timeouts(), 1);  // one event per loss, not one per poll
}

TEST(FakeCia402Drive, QuickStopIsTheAbortConnectionActionWhenConfigured) {
  Bench b;
  b.boot();
  b.write(0x1016, 1, (1u << 16) | 50, 4);
  b.write(0x6007, 0, 3, 2);
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.send(heartbeat_frame(1, NmtState::Operational));
  for (std::uint8_t cw : {std::uint8_t{0x06}, std::uint8_t{0x07}, std::uint8_t{0x0F}}) b.send(CanFrame::make(0x221, {cw, 0}));
  b.drive.poll();
  ASSERT_EQ(b.drive.state(), State::OperationEnabled);
  b.clock.advance(0.06);
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::QuickStopActive);
}

TEST(FakeCia402Drive, StoppedNodeIgnoresSdo) {
  Bench b;
  b.boot();
  b.send(nmt_frame(NmtCommand::Stop, kNode));
  b.send(sdo_upload_request(kNode, 0x1000, 0));
  b.drive.poll();
  EXPECT_TRUE(b.drain().empty());
}

// NMT start and the state machine to Operation enabled through the default RPDO1
void enable(Bench& b) {
  b.boot();
  b.send(nmt_frame(NmtCommand::Start, kNode));
  for (std::uint8_t cw : {std::uint8_t{0x06}, std::uint8_t{0x07}, std::uint8_t{0x0F}}) b.send(CanFrame::make(0x221, {cw, 0}));
  b.drive.poll();
  ASSERT_EQ(b.drive.state(), State::OperationEnabled);
  b.drain();
}

TEST(FakeCia402Drive, SyncWatchdogFaultsACspDriveWhoseSyncStops) {
  Bench b;
  b.drive.set_sync_watchdog(2.5);
  b.write(0x60C2, 1, 20, 1);   // interpolation period 20 · 10^−3 s
  b.write(0x6060, 0, 8, 1);    // cyclic synchronous position
  enable(b);
  // a SYNC every 20 ms, one of them lost: still following
  for (int k = 1; k <= 10; ++k) {
    for (int i = 0; i < 20; ++i) {
      b.clock.advance(0.001);
      b.drive.poll();
    }
    if (k != 5) b.send(sync_frame());
    b.drive.poll();
  }
  EXPECT_EQ(b.drive.state(), State::OperationEnabled);
  EXPECT_EQ(b.drive.sync_losses(), 0);
  b.drain();
  // no SYNC any more: after 2.5 periods (50 ms) the fault reaction, with an EMCY
  int ms = 0;
  while (b.drive.state() == State::OperationEnabled && ms < 200) {
    b.clock.advance(0.001);
    b.drive.poll();
    ++ms;
  }
  EXPECT_GE(ms, 50);
  EXPECT_LE(ms, 52);
  EXPECT_EQ(b.drive.sync_losses(), 1);
  bool emcy = false;
  for (const CanFrame& f : b.drain())
    if (f.id == 0x80 + kNode && f.data[0] == 0x00 && f.data[1] == 0x87) emcy = true;
  EXPECT_TRUE(emcy);
}

TEST(FakeCia402Drive, OwnMotorMovesTowardsTheCspSetpointAfterSync) {
  Bench b;
  enable(b);
  b.write(0x607A, 0, 4000, 4);
  b.drive.poll();
  EXPECT_EQ(b.drive.target(), 0.0);  // csp: taken at the SYNC only
  b.send(sync_frame());
  b.drive.poll();
  EXPECT_EQ(b.drive.target(), 4000.0);
  // 1 A (1000 ‰ of 1 A rated) gives 1e6 counts/s²: 4000 counts in 2·√(4000/1e6) = 126 ms
  for (int i = 0; i < 150; ++i) {
    b.clock.advance(0.001);
    b.drive.poll();
  }
  EXPECT_NEAR(b.drive.position(), 4000.0, 1.0);
}

TEST(FakeCia402Drive, ExternalMotorIsNotMovedAndItsEncoderIsReported) {
  Bench b;
  b.drive.set_external_motion(true);
  enable(b);
  b.write(0x607A, 0, 4000, 4);
  b.send(sync_frame());
  b.drive.poll();
  EXPECT_EQ(b.drive.target(), 4000.0);
  for (int i = 0; i < 100; ++i) {
    b.clock.advance(0.001);
    b.drive.poll();
  }
  EXPECT_EQ(b.drive.position(), 0.0);  // nobody moved the external motor
  b.drive.set_actual(1234.4, -56.0);
  EXPECT_EQ(b.drive.position(), 1234.4);
  EXPECT_EQ(b.drive.velocity(), -56.0);
  b.send(sync_frame());
  b.drive.poll();
  EXPECT_EQ(static_cast<std::int32_t>(b.drive.objects().raw(od::kPositionActual)), 1234);
  EXPECT_EQ(static_cast<std::int32_t>(b.drive.objects().raw(od::kVelocityActual)), -56);
}

TEST(FakeCia402Drive, ExternalMotorCurrentFollowsTheChangeOfSpeed) {
  Bench b;
  b.drive.set_external_motion(true);
  enable(b);
  b.write(0x6075, 0, 2000, 4);  // rated 2 A
  b.drive.set_actual(0, 0);
  b.clock.advance(0.02);
  b.drive.set_actual(100, 20000);  // 1e6 counts/s² over 20 ms: 1 A at 1e6 counts/s² per A
  b.send(sync_frame());
  b.drive.poll();
  EXPECT_EQ(static_cast<std::int16_t>(b.drive.objects().raw(od::kCurrentActual)), 500);  // ‰ of 2 A
}

TEST(FakeCia402Drive, LimitsAskedOfTheMotorFollowTheDictionaryAndTheMode) {
  Bench b;
  b.boot();
  b.write(0x607F, 0, 50000, 4);
  b.write(0x60C5, 0, 900000, 4);
  b.write(0x6081, 0, 20000, 4);
  b.write(0x6083, 0, 300000, 4);
  b.write(0x6075, 0, 3000, 4);  // 3 A rated
  b.write(0x6073, 0, 1500, 2);  // 150 %: 4.5 A
  b.write(0x60C6, 0, 700000, 4);
  EXPECT_FALSE(b.drive.profile_position());
  EXPECT_EQ(b.drive.speed_limit(), 50000.0);
  EXPECT_EQ(b.drive.accel_limit(), 900000.0);
  EXPECT_DOUBLE_EQ(b.drive.max_current(), 4.5);
  EXPECT_DOUBLE_EQ(b.drive.current_accel_limit(), 4.5e6);  // 1e6 counts/s² per A
  EXPECT_EQ(b.drive.quick_stop_deceleration(), 700000.0);  // 0x6085 unset: 0x60C6
  b.write(0x6085, 0, 400000, 4);
  EXPECT_EQ(b.drive.quick_stop_deceleration(), 400000.0);
  b.write(0x6060, 0, 1, 1);  // profile position
  EXPECT_TRUE(b.drive.profile_position());
  EXPECT_EQ(b.drive.speed_limit(), 20000.0);
  EXPECT_EQ(b.drive.accel_limit(), 300000.0);
}

TEST(FakeCia402Drive, ProfilePositionTargetIsTakenAtTheNewSetPointEdgeAndClippedToTheSoftwareLimits) {
  Bench b;
  b.drive.set_external_motion(true);
  b.boot();
  b.write(0x6060, 0, 1, 1);
  b.write(0x607D, 1, static_cast<std::uint32_t>(-1000), 4);
  b.write(0x607D, 2, 3000, 4);
  b.write(0x607A, 0, 8000, 4);
  enable(b);
  EXPECT_EQ(b.drive.target(), 0.0);
  b.send(CanFrame::make(0x221, {0x1F, 0}));  // new set-point
  b.drive.poll();
  EXPECT_EQ(b.drive.target(), 3000.0);
}

TEST(FakeCia402Drive, PowerStageIsOnWhenEnabledOrQuickStoppingOnly) {
  Bench b;
  b.drive.set_external_motion(true);
  b.boot();
  b.send(nmt_frame(NmtCommand::Start, kNode));
  b.drive.poll();
  EXPECT_FALSE(b.drive.power_stage_on());  // switch on disabled
  for (std::uint8_t cw : {std::uint8_t{0x06}, std::uint8_t{0x07}}) b.send(CanFrame::make(0x221, {cw, 0}));
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::SwitchedOn);
  EXPECT_FALSE(b.drive.power_stage_on());
  b.send(CanFrame::make(0x221, {0x0F, 0}));
  b.drive.poll();
  EXPECT_TRUE(b.drive.power_stage_on());
  b.send(CanFrame::make(0x221, {0x0B, 0}));  // quick stop
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::QuickStopActive);
  EXPECT_TRUE(b.drive.power_stage_on());
  b.drive.raise_fault(kEmcyOverTemperature);
  b.drive.poll();
  EXPECT_EQ(b.drive.state(), State::Fault);
  EXPECT_FALSE(b.drive.power_stage_on());
}

}  // namespace
}  // namespace kicker
