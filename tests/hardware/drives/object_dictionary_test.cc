// ObjectDictionary: typed entries, sign extension, and the SDO server's
// abort codes for missing objects, read-only entries, lengths and ranges.
#include "kicker/hardware/drives/object_dictionary.h"

#include <gtest/gtest.h>

#include "kicker/hardware/drives/sdo.h"

namespace kicker::canopen {
namespace {

TEST(ObjectDictionary, ReadsBackWhatWasWritten) {
  ObjectDictionary od;
  od.add(od::kMaxCurrent, 1000, true, true, false, 0, 2000);
  EXPECT_EQ(od.write(0x6073, 0, 884, 2), 0u);
  std::uint32_t v = 0;
  std::uint8_t size = 0;
  EXPECT_EQ(od.read(0x6073, 0, v, size), 0u);
  EXPECT_EQ(v, 884u);
  EXPECT_EQ(size, 2);
}

TEST(ObjectDictionary, SignedEntriesAreSignExtended) {
  ObjectDictionary od;
  od.add(od::kCurrentActual, 0, false, true, true);
  od.set(od::kCurrentActual, 0xFFCE);
  EXPECT_EQ(od.value(od::kCurrentActual), -50);
  od.add(od::kPositionActual, 0, false, true, true);
  od.set(od::kPositionActual, 0xFFFFFC18);
  EXPECT_EQ(od.value(od::kPositionActual), -1000);
}

TEST(ObjectDictionary, AbortCodes) {
  ObjectDictionary od;
  od.add(od::kStatusword, 0, false);
  od.add(od::kMaxCurrent, 1000, true, true, false, 0, 2000);
  od.add(od::kSoftwareLimitMin, 0, true, false, true);
  EXPECT_EQ(od.write(0x2000, 0, 1, 4), kSdoAbortNoObject);
  EXPECT_EQ(od.write(0x607D, 3, 1, 4), kSdoAbortNoSubindex);
  EXPECT_EQ(od.write(0x6041, 0, 1, 2), kSdoAbortReadOnly);
  EXPECT_EQ(od.write(0x6073, 0, 1, 4), kSdoAbortLength);
  EXPECT_EQ(od.write(0x6073, 0, 2001, 2), kSdoAbortRange);
  EXPECT_EQ(od.write(0x6073, 0, 2000, 0), 0u);  // size not indicated is accepted
  std::uint32_t v;
  std::uint8_t s;
  EXPECT_EQ(od.read(0x6099, 0, v, s), kSdoAbortNoObject);
}

TEST(ObjectDictionary, ResetRestoresInitialValuesInTheRange) {
  ObjectDictionary od;
  od.add(od::kProducerHeartbeat, 0, true);
  od.add(od::kMaxCurrent, 1000, true);
  od.write(0x1017, 0, 20, 2);
  od.write(0x6073, 0, 500, 2);
  od.reset(0x1000, 0x1FFF);
  EXPECT_EQ(od.raw(od::kProducerHeartbeat), 0u);
  EXPECT_EQ(od.raw(od::kMaxCurrent), 500u);
}

}  // namespace
}  // namespace kicker::canopen
