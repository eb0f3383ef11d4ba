// SocketCanTransport: the mapping of kernel error frames to bus states (no
// CAN hardware needed), the clear report where the kernel has no CAN, and —
// only where PF_CAN exists — opening a socket.
#include "kicker/hardware/can/socketcan_transport.h"

#include <linux/can.h>
#include <linux/can/error.h>

#include <gtest/gtest.h>

namespace kicker {
namespace {

constexpr std::uint8_t kNoData[8] = {};

TEST(SocketCanErrorFrames, BusOffErrorFrameMeansBusOff) {
  EXPECT_EQ(bus_state_after_error_frame(BusState::Active, CAN_ERR_FLAG | CAN_ERR_BUSOFF, kNoData), BusState::BusOff);
}

TEST(SocketCanErrorFrames, RestartMeansErrorActiveAgain) {
  EXPECT_EQ(bus_state_after_error_frame(BusState::BusOff, CAN_ERR_FLAG | CAN_ERR_RESTARTED, kNoData),
            BusState::Active);
}

TEST(SocketCanErrorFrames, ControllerBitsGiveWarningPassiveAndActive) {
  const std::uint8_t warn[8] = {0, CAN_ERR_CRTL_TX_WARNING, 0, 0, 0, 0, 0, 0};
  const std::uint8_t rx_warn[8] = {0, CAN_ERR_CRTL_RX_WARNING, 0, 0, 0, 0, 0, 0};
  const std::uint8_t passive[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 0};
  const std::uint8_t tx_passive[8] = {0, CAN_ERR_CRTL_TX_PASSIVE | CAN_ERR_CRTL_TX_WARNING, 0, 0, 0, 0, 0, 0};
  const std::uint8_t active[8] = {0, CAN_ERR_CRTL_ACTIVE, 0, 0, 0, 0, 0, 0};
  const std::uint32_t id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  EXPECT_EQ(bus_state_after_error_frame(BusState::Active, id, warn), BusState::Warning);
  EXPECT_EQ(bus_state_after_error_frame(BusState::Active, id, rx_warn), BusState::Warning);
  EXPECT_EQ(bus_state_after_error_frame(BusState::Warning, id, passive), BusState::Passive);
  EXPECT_EQ(bus_state_after_error_frame(BusState::Active, id, tx_passive), BusState::Passive);
  EXPECT_EQ(bus_state_after_error_frame(BusState::Passive, id, active), BusState::Active);
}

TEST(SocketCanErrorFrames, OtherErrorClassesAndDataFramesLeaveTheStateAlone) {
  EXPECT_EQ(bus_state_after_error_frame(BusState::Warning, CAN_ERR_FLAG | CAN_ERR_PROT, kNoData), BusState::Warning);
  EXPECT_EQ(bus_state_after_error_frame(BusState::Passive, 0x123, kNoData), BusState::Passive);
}

TEST(SocketCanTransport, WithoutKernelSupportTheConstructorThrowsTheSameClearReason) {
  auto why = SocketCanTransport::unavailable_reason();
  if (!why) GTEST_SKIP() << "this machine has SocketCAN; the unavailable path is not reachable";
  EXPECT_NE(why->find("SocketCAN unavailable"), std::string::npos) << *why;
  SteadyClock clock;
  try {
    SocketCanTransport t("can0", {}, clock);
    FAIL() << "expected CanUnavailable";
  } catch (const CanUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find(*why), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("can0"), std::string::npos) << e.what();
  }
}

TEST(SocketCanTransport, OpensARawSocketOnVcan0WhereAvailable) {
  if (auto why = SocketCanTransport::unavailable_reason()) GTEST_SKIP() << *why;
  SteadyClock clock;
  try {
    SocketCanTransport t("vcan0", {CanFilter{0x700, 0x780, false}}, clock);
    EXPECT_EQ(t.bus_state(), BusState::Active);
    EXPECT_EQ(t.send(CanFrame::make(0x701, {5}), clock.now() + 0.01), SendStatus::Sent);
  } catch (const CanUnavailable& e) {
    GTEST_SKIP() << e.what() << " (create it with: ip link add dev vcan0 type vcan && ip link set up vcan0)";
  }
}

}  // namespace
}  // namespace kicker
