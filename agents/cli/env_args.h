// The MdpEnv options the game-playing subcommands share (play, train, eval,
// smallgame): --config, --opponent, --dribble and, where offered, --seconds.
#pragma once

#include <string>

#include "cli_args.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker::cli {

// loads --config and applies --opponent, --dribble (a UsageError naming
// the command for an unknown form) and a non-empty --seconds if the
// command has that option
MdpEnvConfig mdp_env_from_args(const CliArgs& args, const std::string& command, bool has_seconds);

}  // namespace kicker::cli
