// The options of `--selector planner` that kicker eval, play, run and
// virtual-table share: the planner's config file and the overrides a user
// most often wants (depth, deadline, model error, a leaf table).
#pragma once

#include <string>
#include <vector>

#include "cli_args.h"
#include "kicker/agents/planning/planner_config.h"

namespace kicker::cli {

std::vector<CliArgs::Option> planner_options();
// loads --planner and applies the overrides given; UsageError names the command
PlannerConfig planner_config_from_args(const CliArgs& args, const std::string& command);
// a scratch directory of this process (the mismatched planning model's MJCF)
std::string planner_scratch_dir();

}  // namespace kicker::cli
