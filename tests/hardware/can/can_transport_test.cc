// CanTransport's vocabulary: send statuses and events.
#include "kicker/hardware/can/can_transport.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(SendStatus, EveryStatusHasAName) {
  EXPECT_STREQ(send_status_name(SendStatus::Sent), "sent");
  EXPECT_STREQ(send_status_name(SendStatus::Timeout), "timeout");
  EXPECT_STREQ(send_status_name(SendStatus::BusOff), "bus-off");
  EXPECT_STREQ(send_status_name(SendStatus::Invalid), "invalid frame");
  EXPECT_STREQ(send_status_name(SendStatus::Error), "error");
}

TEST(CanEvent, DefaultIsNothing) {
  CanEvent e;
  EXPECT_EQ(e.kind, CanEvent::Kind::None);
}

}  // namespace
}  // namespace kicker
