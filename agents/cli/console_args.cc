#include "console_args.h"

#include <cstdio>
#include <stdexcept>

#include "kicker/env/world/paths.h"

namespace kicker::cli {

CliArgs::Option console_option() {
  return {"console", "[ADDR:]PORT",
          "serve the operator console on PORT (0: any free port), on 127.0.0.1 unless ADDR is given (docs/console.md)", ""};
}

const ConsoleConfig& console_config() {
  static const ConsoleConfig c = ConsoleConfig::load(data_path("configs/console.json"));
  return c;
}

std::unique_ptr<ConsoleServer> open_console(const CliArgs& args, const TableConfig& table, const MdpModel& model,
                                            const ConsoleFacts& facts) {
  const std::string given = args.optional_str("console");
  if (given.empty()) return nullptr;
  const ConsoleConfig& config = console_config();
  ConsoleAddress address;
  try {
    address = parse_console_address(given, config.address);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("kicker ") + facts.command + ": " + e.what());
  }
  auto server = std::make_unique<ConsoleServer>(config, address, model, console_info(table, model, facts));
  std::fprintf(stderr, "console: %s\nconsole: listening on %s:%d, control token %s\n", server->url().c_str(),
               server->host().c_str(), server->port(), server->token().c_str());
  return server;
}

}  // namespace kicker::cli
