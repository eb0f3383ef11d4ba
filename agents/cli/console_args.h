// What the commands with --console share (kicker run, virtual-table, play,
// train): the option, starting the console's server (configs/console.json)
// and printing its address and control token.
#pragma once

#include <memory>
#include <string>

#include "cli_args.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/world/table_config.h"
#include "kicker/agents/console/console_info.h"
#include "kicker/agents/console/console_server.h"

namespace kicker::cli {

CliArgs::Option console_option();
// the server when --console was given (nullptr otherwise); prints the page's
// address with the token to stderr. Throws UsageError for a bad address.
std::unique_ptr<ConsoleServer> open_console(const CliArgs& args, const TableConfig& table, const MdpModel& model,
                                            const ConsoleFacts& facts);
// configs/console.json
const ConsoleConfig& console_config();

}  // namespace kicker::cli
