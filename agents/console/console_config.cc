#include "kicker/agents/console/console_config.h"

#include <charconv>
#include <stdexcept>

#include "kicker/env/world/json_config.h"

namespace kicker {

ConsoleConfig ConsoleConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node n = doc.root();
  ConsoleConfig c;
  c.address = n.string("address");
  if (c.address.empty()) n.fail("address", "must name an address (127.0.0.1: this machine only)");
  c.stream_rate = n.number("stream_rate", 1.0, 200.0);
  c.policy_every = n.integer("policy_every", 1, 100000);
  c.max_streams = n.integer("max_streams", 1, 64);
  c.threads = n.integer("threads", 2, 128);
  if (c.threads <= c.max_streams) n.fail("threads", "must exceed max_streams (a thread is left for controls)");
  c.answer_timeout = n.number("answer_timeout", 0.01, 600.0);
  c.max_body = n.integer("max_body", 64, 1 << 20);
  c.token_bytes = n.integer("token_bytes", 8, 64);
  if (n.has("server_scheduling")) {
    const std::string s = n.string("server_scheduling");
    if (s == "idle") c.server_scheduling = ConsoleConfig::Scheduling::Idle;
    else if (s == "nice") c.server_scheduling = ConsoleConfig::Scheduling::Nice;
    else if (s == "normal") c.server_scheduling = ConsoleConfig::Scheduling::Normal;
    else n.fail("server_scheduling", "must be \"idle\", \"nice\" or \"normal\", not \"" + s + "\"");
  }
  doc.finish();
  return c;
}

ConsoleAddress parse_console_address(const std::string& text, const std::string& default_host) {
  ConsoleAddress a;
  a.host = default_host;
  std::string port = text;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    a.host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (a.host.empty()) throw std::invalid_argument("--console '" + text + "': no address before ':'");
  }
  int value = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value < 0 || value > 65535)
    throw std::invalid_argument("--console '" + text + "': the port must be a number in 0..65535 ([ADDR:]PORT)");
  a.port = value;
  return a;
}

}  // namespace kicker
