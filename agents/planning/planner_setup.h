// What a command needs to play the planning tree: the planner's config, its
// planning model (the command's simulator, mismatched by model_error), and
// the utilities of the leaf table. kicker eval builds one per run and a
// PlanningTree per game from it; kicker run and kicker virtual-table one.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "kicker/agents/planning/planning_tree.h"
#include "kicker/env/gym/mdp_env.h"

namespace kicker {

struct PlannerSetup {
  PlannerConfig config;
  PlanningModel model;
  std::vector<double> utilities;  // leaf "table": one per MDP state
};

// the planning model is `env`'s simulator, world model, actions and
// transient rules; a mismatched model's MJCF is written into `scratch`
PlannerSetup planner_setup(const PlannerConfig& config, const MdpEnvConfig& env, const std::filesystem::path& scratch);
// the utilities of a table file's converged policy, one per MDP state
std::vector<double> table_utilities(const std::filesystem::path& table_file);
std::unique_ptr<PlanningTree> make_planning_tree(const PlannerSetup& setup, const MdpModel& mdp);

}  // namespace kicker
