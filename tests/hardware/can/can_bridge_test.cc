// CanBridge: frames cross between an in-process bus and a UDP link in both
// directions, and a bus state on the bus side is announced to the UDP peer.
#include "kicker/hardware/can/can_bridge.h"

#include <gtest/gtest.h>

#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/can/udp_transport.h"

namespace kicker {
namespace {

TEST(CanBridge, ForwardsFramesBothWaysBetweenABusAndAUdpLink) {
  SteadyClock clock;
  InProcessBus bus(clock);
  auto drive = bus.attach("drive");
  auto gateway = bus.attach("gateway");
  UdpTransport master(UdpEndpoint{}, clock);
  UdpTransport link(UdpEndpoint{"127.0.0.1", 0, "127.0.0.1", master.local_port()}, clock);
  master.set_peer_port(link.local_port());
  CanBridge bridge(*gateway, link);

  ASSERT_EQ(master.send(CanFrame::make(0x621, {0x40, 0x00, 0x10, 0x00}), clock.now()), SendStatus::Sent);
  CanEvent at_drive;
  for (int i = 0; i < 200 && at_drive.kind == CanEvent::Kind::None; ++i) {
    bridge.pump();
    at_drive = drive->receive(0.005);
  }
  ASSERT_EQ(at_drive.kind, CanEvent::Kind::Frame) << "the frame did not reach the bus";
  EXPECT_EQ(at_drive.frame.id, 0x621u);

  drive->send(CanFrame::make(0x5A1, {0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00}), clock.now());
  bridge.pump();
  CanEvent at_master = master.receive(1.0);
  ASSERT_EQ(at_master.kind, CanEvent::Kind::Frame);
  EXPECT_EQ(at_master.frame.id, 0x5A1u);
  EXPECT_EQ(at_master.frame.data[4], 0x92);
  EXPECT_GE(bridge.forwarded(), 2u);
}

TEST(CanBridge, BusStateOnTheBusSideIsAnnouncedToTheUdpPeer) {
  ManualClock bus_clock(1.0);
  SteadyClock clock;
  FaultRule off;
  off.kind = FaultKind::ForceState;
  off.state = BusState::BusOff;
  off.port = "gateway";
  off.start = 2.0;
  InProcessBus bus(bus_clock, FaultPlan{}.add(off));
  auto gateway = bus.attach("gateway");
  UdpTransport master(UdpEndpoint{}, clock);
  UdpTransport link(UdpEndpoint{"127.0.0.1", 0, "127.0.0.1", master.local_port()}, clock);
  CanBridge bridge(*gateway, link);
  bus_clock.set(2.0);
  bridge.pump();
  CanEvent e = master.receive(1.0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::BusOff);
}

}  // namespace
}  // namespace kicker
