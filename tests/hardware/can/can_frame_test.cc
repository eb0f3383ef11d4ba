// CanFrame: construction, validity rules of classic CAN and the candump-style
// text form; BusState names.
#include "kicker/hardware/can/can_frame.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(CanFrame, MakeCopiesBytesAndSetsLength) {
  CanFrame f = CanFrame::make(0x601, {0x2B, 0x17, 0x10});
  EXPECT_EQ(f.id, 0x601u);
  EXPECT_EQ(f.length, 3);
  EXPECT_EQ(f.data[0], 0x2B);
  EXPECT_EQ(f.data[2], 0x10);
  EXPECT_EQ(f.data[3], 0);
  EXPECT_FALSE(f.extended);
  EXPECT_FALSE(f.rtr);
}

TEST(CanFrame, MakeKeepsAtMostEightBytes) {
  CanFrame f = CanFrame::make(1, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  EXPECT_EQ(f.length, 8);
  EXPECT_EQ(f.data[7], 8);
}

TEST(CanFrame, StandardIdsAboveElevenBitsAreInvalid) {
  CanFrame f = CanFrame::make(0x7FF, {});
  EXPECT_TRUE(f.valid());
  f.id = 0x800;
  EXPECT_FALSE(f.valid());
  f.extended = true;
  EXPECT_TRUE(f.valid());
  f.id = 0x20000000;
  EXPECT_FALSE(f.valid());
}

TEST(CanFrame, LengthAboveEightOrDataOnRemoteFrameIsInvalid) {
  CanFrame f;
  f.length = 9;
  EXPECT_FALSE(f.valid());
  f.length = 0;
  f.rtr = true;
  EXPECT_TRUE(f.valid());
  f.data[0] = 1;
  EXPECT_FALSE(f.valid());
}

TEST(CanFrame, SameContentIgnoresTimestampAndBytesBeyondLength) {
  CanFrame a = CanFrame::make(0x181, {1, 2});
  CanFrame b = a;
  b.timestamp = 3.5;
  b.data[5] = 99;  // beyond the length
  EXPECT_TRUE(same_content(a, b));
  b.data[1] = 3;
  EXPECT_FALSE(same_content(a, b));
}

TEST(CanFrame, TextFormIsCandumpStyle) {
  EXPECT_EQ(to_string(CanFrame::make(0x601, {0x2B, 0x17, 0x10, 0x00, 0x64, 0x00, 0x00, 0x00})),
            "601 [8] 2B 17 10 00 64 00 00 00");
  CanFrame r;
  r.id = 0x1ABCDE;
  r.extended = true;
  r.rtr = true;
  EXPECT_EQ(to_string(r), "001ABCDE [0] R");
  EXPECT_EQ(to_string(CanFrame::make(0x80, {})), "080 [0]");
}

TEST(CanFrame, WorstCaseBitsIncludeStuffingAndInterframeSpace) {
  EXPECT_EQ(frame_bits_worst_case(CanFrame::make(0x080, {})), 55);           // SYNC
  EXPECT_EQ(frame_bits_worst_case(CanFrame::make(0x711, {5})), 65);          // heartbeat
  EXPECT_EQ(frame_bits_worst_case(CanFrame::make(0x221, {1, 2, 3, 4, 5, 6, 7, 8})), 135);
  CanFrame ext = CanFrame::make(0x1234567, {1, 2, 3, 4, 5, 6, 7, 8});
  ext.extended = true;
  EXPECT_EQ(frame_bits_worst_case(ext), 160);
}

TEST(BusState, NamesAreTheErrorStates) {
  EXPECT_STREQ(bus_state_name(BusState::Active), "active");
  EXPECT_STREQ(bus_state_name(BusState::Warning), "warning");
  EXPECT_STREQ(bus_state_name(BusState::Passive), "passive");
  EXPECT_STREQ(bus_state_name(BusState::BusOff), "bus-off");
}

}  // namespace
}  // namespace kicker
