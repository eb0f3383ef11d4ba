// AxisFollower: a FakeCia402Drive's request (state, mode, target, limits)
// as one period's motion of the simulated axis, in SI: csp interpolation
// speed and braking extension, pp profile limits, hold when disabled, a
// quick stop's latched stopping point, the force from the max current.
#include "kicker/hardware/virtual_table/axis_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/sdo.h"

namespace kicker {
namespace {

using namespace canopen;
constexpr std::uint8_t kNode = 0x21;
constexpr double kT = 0.02;

AxisConfig slide_axis() {
  AxisConfig a;
  a.name = "defender.slide";
  a.node_id = kNode;
  a.counts_per_unit = 10000;  // counts/m
  a.direction = -1;
  a.offset_counts = 500;
  a.force_per_amp = 20;
  a.rated_current = 2;
  return a;
}

// a drive in external-motor mode, commanded frame by frame
struct Bench {
  ManualClock clock{1.0};
  InProcessBus bus{clock};
  std::unique_ptr<CanTransport> master = bus.attach("master");
  std::unique_ptr<CanTransport> port = bus.attach("drive");
  FakeCia402Drive drive{params(), *port};

  static FakeCia402Drive::Params params() {
    FakeCia402Drive::Params p;
    p.node_id = kNode;
    p.start_position = 500;
    return p;
  }
  void send(const CanFrame& f) {
    master->send(f, clock.now());
    drive.poll();
  }
  void write(std::uint16_t index, std::uint8_t sub, std::uint32_t v, std::uint8_t size) {
    send(sdo_download_request(kNode, index, sub, v, size));
  }
  void enable() {
    send(nmt_frame(NmtCommand::Start, kNode));
    for (std::uint8_t cw : {std::uint8_t{0x06}, std::uint8_t{0x07}, std::uint8_t{0x0F}}) send(CanFrame::make(0x221, {cw, 0}));
    ASSERT_EQ(drive.state(), cia402::State::OperationEnabled);
  }
  void setpoint(std::int32_t counts) {
    write(0x607A, 0, static_cast<std::uint32_t>(counts), 4);
    send(sync_frame());
  }
  Bench() {
    drive.set_external_motion(true);
    drive.poll();
    write(0x6075, 0, 2000, 4);     // 2 A rated
    write(0x6073, 0, 750, 2);      // 1.5 A: 30 N
    write(0x607F, 0, 20000, 4);    // 2 m/s
    write(0x60C5, 0, 50000, 4);    // 5 m/s²
  }
};

TEST(AxisFollower, CountsAndSiConvertByOffsetDirectionAndScale) {
  const AxisConfig a = slide_axis();
  EXPECT_DOUBLE_EQ(si_from_counts(a, 500), 0.0);
  EXPECT_DOUBLE_EQ(si_from_counts(a, -500), 0.1);
  EXPECT_DOUBLE_EQ(counts_from_si(a, 0.1), -500.0);
}

TEST(AxisFollower, CspInterpolatesFromThePreviousSetpointAndBrakesBeyondIt) {
  Bench b;
  b.enable();
  const AxisConfig a = slide_axis();
  AxisFollower f;
  b.setpoint(500);  // at 0 m
  AxisMotion m = f.next(b.drive, a, {0.0, 0.0}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.target, 0.0);
  EXPECT_DOUBLE_EQ(m.speed, 0.0);
  EXPECT_DOUBLE_EQ(m.force, 30.0);
  EXPECT_DOUBLE_EQ(m.accel, 5.0);
  b.setpoint(500 - 100);  // 0.01 m in 20 ms: 0.5 m/s
  m = f.next(b.drive, a, {0.0, 0.0}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.speed, 0.5 + 0.0);             // on time: no lag to make up
  EXPECT_DOUBLE_EQ(m.target, 0.01 + 0.25 / 10.0);    // + v²/2a
  b.setpoint(500 - 200);  // 0.5 m/s on, the rod 2 mm behind the last setpoint
  m = f.next(b.drive, a, {0.008, 0.5}, kT, 100.0);
  EXPECT_NEAR(m.speed, 0.5 + 0.002 / kT, 1e-9);
  b.setpoint(500 - 250);  // slowing to 0.25 m/s: no catching up
  m = f.next(b.drive, a, {0.019, 0.5}, kT, 100.0);
  EXPECT_NEAR(m.speed, 0.25, 1e-9);
  EXPECT_NEAR(m.target, 0.025 + 0.0625 / 10.0, 1e-9);
}

TEST(AxisFollower, TheTablesAccelerationClipsTheDrives) {
  Bench b;
  b.enable();
  AxisFollower f;
  b.setpoint(500);
  EXPECT_DOUBLE_EQ(f.next(b.drive, slide_axis(), {0.0, 0.0}, kT, 3.0).accel, 3.0);
}

TEST(AxisFollower, ProfilePositionGoesToTheTargetWithTheProfileLimits) {
  Bench b;
  b.write(0x6060, 0, 1, 1);
  b.write(0x6081, 0, 5000, 4);   // 0.5 m/s
  b.write(0x6083, 0, 20000, 4);  // 2 m/s²
  b.write(0x607A, 0, static_cast<std::uint32_t>(-1500), 4);
  b.enable();
  b.send(CanFrame::make(0x221, {0x1F, 0}));  // new set-point
  AxisFollower f;
  const AxisMotion m = f.next(b.drive, slide_axis(), {0.0, 0.0}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.target, 0.2);
  EXPECT_DOUBLE_EQ(m.speed, 0.5);
  EXPECT_DOUBLE_EQ(m.accel, 2.0);
}

TEST(AxisFollower, ADisabledDriveHoldsTheRodWhereItIs) {
  Bench b;
  b.send(nmt_frame(NmtCommand::Start, kNode));
  AxisFollower f;
  const AxisMotion m = f.next(b.drive, slide_axis(), {0.031, 0.0}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.target, 0.031);
  EXPECT_DOUBLE_EQ(m.speed, 0.0);
}

TEST(AxisFollower, QuickStopBrakesWithItsDecelerationToAPointLatchedAtTheStart) {
  Bench b;
  b.write(0x6085, 0, 20000, 4);  // 2 m/s²
  b.enable();
  b.send(CanFrame::make(0x221, {0x0B, 0}));
  ASSERT_EQ(b.drive.state(), cia402::State::QuickStopActive);
  AxisFollower f;
  AxisMotion m = f.next(b.drive, slide_axis(), {0.05, 1.0}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.accel, 2.0);
  EXPECT_DOUBLE_EQ(m.target, 0.05 + 1.0 / 4.0);  // v²/2a
  EXPECT_DOUBLE_EQ(m.speed, 1.0);
  m = f.next(b.drive, slide_axis(), {0.07, 0.96}, kT, 100.0);
  EXPECT_DOUBLE_EQ(m.target, 0.3);  // latched
}

}  // namespace
}  // namespace kicker
