// UdpTransport: CAN frames and bus states between two endpoints over the
// loopback interface (the one test folder that waits on real time).
#include "kicker/hardware/can/udp_transport.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace kicker {
namespace {

struct Pair {
  SteadyClock clock;
  UdpTransport master{UdpEndpoint{}, clock};
  UdpTransport emulator{UdpEndpoint{"127.0.0.1", 0, "127.0.0.1", master.local_port()}, clock};
  Pair() { master.set_peer_port(emulator.local_port()); }
};

TEST(UdpTransport, BindsAnEphemeralLoopbackPort) {
  Pair p;
  EXPECT_NE(p.master.local_port(), 0);
  EXPECT_NE(p.emulator.local_port(), p.master.local_port());
}

TEST(UdpTransport, FramesRoundTripOverLoopbackInOrder) {
  Pair p;
  for (std::uint8_t i = 0; i < 20; ++i)
    ASSERT_EQ(p.master.send(CanFrame::make(0x200u + i, {i, 0xAA}), p.clock.now() + 0.1), SendStatus::Sent);
  for (std::uint8_t i = 0; i < 20; ++i) {
    CanEvent e = p.emulator.receive(1.0);
    ASSERT_EQ(e.kind, CanEvent::Kind::Frame) << "frame " << int(i);
    EXPECT_EQ(e.frame.id, 0x200u + i);
    EXPECT_EQ(e.frame.length, 2);
    EXPECT_EQ(e.frame.data[0], i);
    EXPECT_GT(e.frame.timestamp, 0.0);
  }
  EXPECT_EQ(p.emulator.lost(), 0u);
  // and back
  ASSERT_EQ(p.emulator.send(CanFrame::make(0x181, {1, 2, 3}), p.clock.now()), SendStatus::Sent);
  CanEvent e = p.master.receive(1.0);
  ASSERT_EQ(e.kind, CanEvent::Kind::Frame);
  EXPECT_EQ(e.frame.id, 0x181u);
}

TEST(UdpTransport, ReceiveTimesOutWhenNothingComes) {
  Pair p;
  const double t0 = p.clock.now();
  EXPECT_EQ(p.master.receive(0.03).kind, CanEvent::Kind::None);
  EXPECT_GE(p.clock.now() - t0, 0.025);
}

TEST(UdpTransport, AnnouncedBusOffIsReportedAndStopsSending) {
  Pair p;
  ASSERT_EQ(p.emulator.send_bus_state(BusState::BusOff, p.clock.now()), SendStatus::Sent);
  CanEvent e = p.master.receive(1.0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::BusOff);
  EXPECT_EQ(p.master.bus_state(), BusState::BusOff);
  EXPECT_EQ(p.master.send(CanFrame::make(0x80, {}), p.clock.now()), SendStatus::BusOff);
  p.emulator.send_bus_state(BusState::Active, p.clock.now());
  e = p.master.receive(1.0);
  ASSERT_EQ(e.kind, CanEvent::Kind::BusState);
  EXPECT_EQ(e.state, BusState::Active);
}

TEST(UdpTransport, UndecodableDatagramsAreSkippedAndCounted) {
  Pair p;
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(p.master.local_port());
  const char junk[] = "not a CAN frame";
  ::sendto(fd, junk, sizeof junk, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  ::close(fd);
  p.emulator.send(CanFrame::make(0x701, {5}), p.clock.now());
  CanEvent e = p.master.receive(1.0);
  ASSERT_EQ(e.kind, CanEvent::Kind::Frame);
  EXPECT_EQ(e.frame.id, 0x701u);
  EXPECT_EQ(p.master.rejected(), 1u);
}

TEST(UdpTransport, BadAddressIsReportedByName) {
  SteadyClock clock;
  try {
    UdpTransport t(UdpEndpoint{"not-an-ip", 0, "127.0.0.1", 1}, clock);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not-an-ip"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
