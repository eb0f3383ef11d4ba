// The drive master talking UDP to a drive emulator "in another process": the
// emulator side is an InProcessBus of eight FakeCia402Drives bridged to a
// UdpTransport on loopback. Real time (SteadyClock); about half a second.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "drives_test_util.h"
#include "kicker/hardware/can/can_bridge.h"
#include "kicker/hardware/can/udp_transport.h"

namespace kicker {
namespace {

TEST(DriveMasterOverUdp, BootsEnablesAndMovesEightDrivesOverLoopback) {
  const DrivesConfig& cfg = test::shipped_drives();
  SteadyClock clock;
  // the emulator
  InProcessBus bus(clock);
  std::vector<std::unique_ptr<CanTransport>> ports;
  std::vector<std::unique_ptr<FakeCia402Drive>> drives;
  for (const AxisConfig& a : cfg.axes) {
    ports.push_back(bus.attach(a.name));
    drives.push_back(std::make_unique<FakeCia402Drive>(FakeCia402Drive::params_for(a, test::load_inertia(a)), *ports.back()));
  }
  auto gateway = bus.attach("gateway");
  // the two ends of the UDP link
  UdpTransport master_link(UdpEndpoint{}, clock);
  UdpTransport emulator_link(UdpEndpoint{"127.0.0.1", 0, "127.0.0.1", master_link.local_port()}, clock);
  master_link.set_peer_port(emulator_link.local_port());
  CanBridge bridge(*gateway, emulator_link);
  DriveMaster master(cfg, master_link);

  std::array<AxisSetpoint, kAxes> setpoints{};
  setpoints[static_cast<std::size_t>(axis_index(RodRole::Attacker, AxisKind::Slide))].position = 0.06;
  master.start();
  double next_cycle = clock.now();
  const double end = clock.now() + 1.5;
  bool enabled_seen = false;
  while (clock.now() < end) {
    // emulator side, then master side, about every 0.2 ms
    bridge.pump();
    for (auto& d : drives) d->poll();
    bridge.pump();
    if (clock.now() >= next_cycle) {
      master.cycle(setpoints);
      next_cycle += cfg.sync_period;
      if (master.phase() == DriveMaster::Phase::Operational) master.set_enabled(true);
    } else {
      master.poll();
    }
    const Axis& att = master.axis(RodRole::Attacker, AxisKind::Slide);
    if (att.health() == AxisHealth::Ok) enabled_seen = true;
    if (enabled_seen && std::abs(att.feedback().position - 0.06) < 1e-5) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_EQ(master.phase(), DriveMaster::Phase::Operational) << master.failure();
  EXPECT_TRUE(enabled_seen);
  for (int i = 0; i < kAxes; ++i) EXPECT_EQ(master.axis(i).health(), AxisHealth::Ok) << master.axis(i).config().name;
  EXPECT_NEAR(master.axis(RodRole::Attacker, AxisKind::Slide).feedback().position, 0.06, 1e-5);
  EXPECT_EQ(master_link.lost(), 0u);
  EXPECT_EQ(master_link.rejected(), 0u);
}

}  // namespace
}  // namespace kicker
