// The fixed PDO mapping, byte-exact: little-endian fields packed in mapping
// order on the predefined COB-IDs; and its description for SDO configuration.
#include "kicker/hardware/drives/pdo.h"

#include <gtest/gtest.h>

namespace kicker::canopen {
namespace {

TEST(Pdo, Rpdo1IsControlwordTargetPositionMaxCurrent) {
  EXPECT_EQ(to_string(encode(0x21, Rpdo1{0x000F, -1000, 500})), "221 [8] 0F 00 18 FC FF FF F4 01");
}

TEST(Pdo, Rpdo2IsProfileVelocityAndAcceleration) {
  EXPECT_EQ(to_string(encode(0x21, Rpdo2{240000, 912000})), "321 [8] 80 A9 03 00 80 EA 0D 00");
}

TEST(Pdo, Tpdo1IsStatuswordPositionActualCurrentActual) {
  EXPECT_EQ(to_string(encode(0x21, Tpdo1{0x1637, 123456, -50})), "1A1 [8] 37 16 40 E2 01 00 CE FF");
}

TEST(Pdo, Tpdo2IsVelocityActualAndErrorCode) {
  EXPECT_EQ(to_string(encode(0x21, Tpdo2{-240000, 0x2310})), "2A1 [6] 80 56 FC FF 10 23");
}

TEST(Pdo, DecodingRoundTripsAndChecksIdAndLength) {
  auto r1 = decode_rpdo1(encode(0x11, Rpdo1{0x001F, 7, 65535}), 0x11);
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->controlword, 0x001F);
  EXPECT_EQ(r1->target_position, 7);
  EXPECT_EQ(r1->max_current, 65535);
  auto t1 = decode_tpdo1(encode(0x11, Tpdo1{0x0237, -2147483647 - 1, -32768}), 0x11);
  ASSERT_TRUE(t1);
  EXPECT_EQ(t1->position_actual, -2147483647 - 1);
  EXPECT_EQ(t1->current_actual, -32768);
  auto t2 = decode_tpdo2(encode(0x11, Tpdo2{99, 0x8130}), 0x11);
  ASSERT_TRUE(t2);
  EXPECT_EQ(t2->velocity_actual, 99);
  EXPECT_EQ(t2->error_code, 0x8130);
  auto r2 = decode_rpdo2(encode(0x11, Rpdo2{1, 2}), 0x11);
  ASSERT_TRUE(r2);
  EXPECT_EQ(r2->profile_acceleration, 2u);
  EXPECT_FALSE(decode_tpdo1(encode(0x12, Tpdo1{}), 0x11));  // another node
  CanFrame short_frame = encode(0x11, Tpdo1{});
  short_frame.length = 6;
  EXPECT_FALSE(decode_tpdo1(short_frame, 0x11));
}

TEST(Pdo, MappingEntriesAreIndexSubindexBits) {
  EXPECT_EQ(mapping_entry(od::kControlword), 0x60400010u);
  EXPECT_EQ(mapping_entry(od::kTargetPosition), 0x607A0020u);
  EXPECT_EQ(mapping_entry(od::kMaxCurrent), 0x60730010u);
  EXPECT_EQ(mapping_entry(od::kStatusword), 0x60410010u);
  EXPECT_EQ(mapping_entry(od::kPositionActual), 0x60640020u);
}

TEST(Pdo, LayoutsNameTheirCommunicationAndMappingObjects) {
  auto layouts = pdo_layouts();
  ASSERT_EQ(layouts.size(), 4u);
  EXPECT_EQ(layouts[0].communication_index(), 0x1400);
  EXPECT_EQ(layouts[0].mapping_index(), 0x1600);
  EXPECT_EQ(layouts[1].communication_index(), 0x1401);
  EXPECT_EQ(layouts[2].communication_index(), 0x1800);
  EXPECT_EQ(layouts[2].mapping_index(), 0x1A00);
  EXPECT_EQ(layouts[3].mapping_index(), 0x1A01);
  // every layout fits its 8 bytes and matches the encoder's frame length
  const std::uint8_t lengths[] = {8, 8, 8, 6};
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    int bytes = 0;
    for (int k = 0; k < layouts[i].count; ++k) bytes += layouts[i].objects[static_cast<std::size_t>(k)].size;
    EXPECT_EQ(bytes, lengths[i]) << "layout " << i;
  }
}

}  // namespace
}  // namespace kicker::canopen
