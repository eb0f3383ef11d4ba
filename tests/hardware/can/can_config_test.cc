// CanConfig: the "can" section of configs/hardware.json, validated with
// errors that name the file and key; other sections of the file are not its
// business.
#include "kicker/hardware/can/can_config.h"

#include <gtest/gtest.h>

#include "can_test_util.h"
#include "kicker/hardware/can/socketcan_transport.h"

namespace kicker {
namespace {

using test::config_error_of;
using test::TempFile;

const char* kGood = R"({
  "can": {"transport": "udp", "interface": "can1", "bitrate": 500000,
          "udp": {"bind_address": "127.0.0.1", "local_port": 0, "peer_address": "127.0.0.1", "peer_port": 47101}},
  "camera": {"whatever": 1}
})";

TEST(CanConfig, TheShippedConfigLoads) {
  CanConfig c = CanConfig::load(test::source_config("hardware.json"));
  EXPECT_EQ(c.transport, CanConfig::Transport::SocketCan);
  EXPECT_EQ(c.interface, "can0");
  EXPECT_EQ(c.bitrate, 1000000);
  EXPECT_EQ(c.udp.bind_address, "127.0.0.1");  // loopback by default
}

TEST(CanConfig, ReadsEveryKeyAndIgnoresOtherSections) {
  TempFile f(kGood);
  CanConfig c = CanConfig::load(f.path());
  EXPECT_EQ(c.transport, CanConfig::Transport::Udp);
  EXPECT_EQ(c.interface, "can1");
  EXPECT_EQ(c.bitrate, 500000);
  EXPECT_EQ(c.udp.peer_port, 47101);
}

TEST(CanConfig, UnknownTransportNamesFileAndKey) {
  std::string text = kGood;
  text.replace(text.find("\"udp\","), 6, "\"serial\",");
  TempFile f(text);
  std::string msg = config_error_of([&] { CanConfig::load(f.path()); });
  EXPECT_NE(msg.find(f.path().string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("can.transport"), std::string::npos) << msg;
}

TEST(CanConfig, MisspeltKeyInsideTheSectionIsRejected) {
  std::string text = kGood;
  text.replace(text.find("\"bitrate\""), 9, "\"bit_rate\"");
  TempFile f(text);
  std::string msg = config_error_of([&] { CanConfig::load(f.path()); });
  EXPECT_NE(msg.find("can.bit"), std::string::npos) << msg;
}

TEST(CanConfig, MissingSectionNamesTheKey) {
  TempFile f(R"({"drives": {}})");
  std::string msg = config_error_of([&] { CanConfig::load(f.path()); });
  EXPECT_NE(msg.find("'can'"), std::string::npos) << msg;
}

TEST(CanConfig, OpenUdpTransportFromConfig) {
  TempFile f(kGood);
  SteadyClock clock;
  auto t = open_can_transport(CanConfig::load(f.path()), clock);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->bus_state(), BusState::Active);
}

TEST(CanConfig, OpenSocketCanWithoutKernelSupportThrowsCanUnavailable) {
  if (!SocketCanTransport::unavailable_reason()) GTEST_SKIP() << "SocketCAN exists here";
  SteadyClock clock;
  EXPECT_THROW(open_can_transport(CanConfig::load(test::source_config("hardware.json")), clock), CanUnavailable);
}

}  // namespace
}  // namespace kicker
