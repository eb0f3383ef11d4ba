// CanConfig: which CAN transport the robot uses, from the "can" section of
// configs/hardware.json; open_can_transport() opens it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "kicker/env/world/json_config.h"
#include "kicker/hardware/can/can_transport.h"
#include "kicker/hardware/can/udp_transport.h"

namespace kicker {

struct CanConfig {
  enum class Transport { SocketCan, Udp };
  Transport transport = Transport::SocketCan;
  std::string interface = "can0";  // SocketCAN network interface
  int bitrate = 1000000;           // bit/s the interface is set up with (ip link); informs bus-load checks
  UdpEndpoint udp;                 // Transport::Udp

  // reads the "can" section; throws ConfigError naming file and key
  static CanConfig load(const std::filesystem::path& file);
  static CanConfig from(const JsonConfig::Node& can);
};

// the configured transport; throws CanUnavailable (SocketCAN missing) or
// std::runtime_error (UDP address in use) with the reason
std::unique_ptr<CanTransport> open_can_transport(const CanConfig& config, const Clock& clock);

}  // namespace kicker
