// The UDP framing of CAN traffic: byte-exact datagrams as documented in
// udp_framing.h, round trips, and rejection of anything malformed.
#include "kicker/hardware/can/udp_framing.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(UdpFraming, DataFrameIsEncodedAsDocumented) {
  CanFrame f = CanFrame::make(0x601, {0x2B, 0x17, 0x10, 0x00, 0x64});
  UdpDatagram d = encode_udp_frame(f, 0x01020304);
  const UdpDatagram expected = {'K', 'C', 'A', 'N', 1, 0, 0x00, 5,    0x00, 0x00, 0x06, 0x01,
                                0x01, 0x02, 0x03, 0x04, 0x2B, 0x17, 0x10, 0x00, 0x64, 0, 0, 0};
  EXPECT_EQ(d, expected);
}

TEST(UdpFraming, ExtendedRemoteFrameSetsBothFlags) {
  CanFrame f;
  f.id = 0x18DAF110;
  f.extended = true;
  f.rtr = true;
  UdpDatagram d = encode_udp_frame(f, 0);
  EXPECT_EQ(d[6], 0x03);
  EXPECT_EQ(d[8], 0x18);
  EXPECT_EQ(d[9], 0xDA);
  EXPECT_EQ(d[10], 0xF1);
  EXPECT_EQ(d[11], 0x10);
}

TEST(UdpFraming, BusStateMessageIsEncodedAsDocumented) {
  UdpDatagram d = encode_udp_bus_state(BusState::BusOff, 9);
  const UdpDatagram expected = {'K', 'C', 'A', 'N', 1, 1, 3, 0, 0, 0, 0, 0, 0, 0, 0, 9, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(d, expected);
}

TEST(UdpFraming, FramesRoundTrip) {
  for (std::uint8_t len = 0; len <= 8; ++len) {
    CanFrame f;
    f.id = 0x123u + len;
    f.length = len;
    for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
    auto m = decode_udp(encode_udp_frame(f, 1000u + len));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->type, UdpMessage::Type::Frame);
    EXPECT_EQ(m->sequence, 1000u + len);
    EXPECT_TRUE(same_content(m->frame, f)) << to_string(m->frame);
  }
}

TEST(UdpFraming, BusStatesRoundTrip) {
  for (BusState s : {BusState::Active, BusState::Warning, BusState::Passive, BusState::BusOff}) {
    auto m = decode_udp(encode_udp_bus_state(s, 5));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->type, UdpMessage::Type::BusState);
    EXPECT_EQ(m->state, s);
  }
}

TEST(UdpFraming, MalformedDatagramsAreRejected) {
  const UdpDatagram good = encode_udp_frame(CanFrame::make(0x181, {1, 2}), 0);
  ASSERT_TRUE(decode_udp(good));
  auto broken = [&](std::size_t at, std::uint8_t value) {
    UdpDatagram d = good;
    d[at] = value;
    return decode_udp(d);
  };
  EXPECT_FALSE(decode_udp(std::span<const std::uint8_t>(good.data(), 23)));  // short
  EXPECT_FALSE(broken(0, 'X'));    // magic
  EXPECT_FALSE(broken(4, 2));      // version
  EXPECT_FALSE(broken(5, 7));      // type
  EXPECT_FALSE(broken(6, 0x04));   // unknown flag
  EXPECT_FALSE(broken(7, 9));      // length above 8
  EXPECT_FALSE(broken(10, 0x08));  // 0x881: too wide for a standard id
  EXPECT_FALSE(broken(20, 1));     // data beyond the length
  UdpDatagram state = encode_udp_bus_state(BusState::Active, 0);
  state[6] = 4;
  EXPECT_FALSE(decode_udp(state));  // no such bus state
}

}  // namespace
}  // namespace kicker
