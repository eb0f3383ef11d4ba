#include "kicker/hardware/can/can_config.h"

#include "kicker/hardware/can/config_section.h"
#include "kicker/hardware/can/socketcan_transport.h"

namespace kicker {

CanConfig CanConfig::from(const JsonConfig::Node& can) {
  CanConfig c;
  std::string t = can.string("transport");
  if (t == "socketcan") {
    c.transport = Transport::SocketCan;
  } else if (t == "udp") {
    c.transport = Transport::Udp;
  } else {
    can.fail("transport", "expected \"socketcan\" or \"udp\", got \"" + t + "\"");
  }
  c.interface = can.string("interface");
  if (c.interface.empty()) can.fail("interface", "empty interface name");
  c.bitrate = can.integer("bitrate", 10000, 1000000);
  JsonConfig::Node udp = can.at("udp");
  c.udp.bind_address = udp.string("bind_address");
  c.udp.local_port = static_cast<std::uint16_t>(udp.integer("local_port", 0, 65535));
  c.udp.peer_address = udp.string("peer_address");
  c.udp.peer_port = static_cast<std::uint16_t>(udp.integer("peer_port", 1, 65535));
  return c;
}

CanConfig CanConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = load_config_section(file, "can");
  CanConfig c = from(doc.root().at("can"));
  doc.finish();
  return c;
}

std::unique_ptr<CanTransport> open_can_transport(const CanConfig& config, const Clock& clock) {
  if (config.transport == CanConfig::Transport::Udp) return std::make_unique<UdpTransport>(config.udp, clock);
  return std::make_unique<SocketCanTransport>(config.interface, std::vector<CanFilter>{}, clock);
}

}  // namespace kicker
