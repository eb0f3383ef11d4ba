#include "kicker/agents/planning/planner_setup.h"

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/agents/planning/model_error.h"

namespace kicker {

std::vector<double> table_utilities(const std::filesystem::path& table_file) {
  TableData data = load_table(table_file);
  const MdpModel model(data.form);
  AdpAgent agent(model, data.config, data.rewards, 1);
  data.apply_to(agent);
  agent.iterate_offline();
  std::vector<double> u(static_cast<std::size_t>(kNumMdpStates));
  for (int s = 0; s < kNumMdpStates; ++s) u[static_cast<std::size_t>(s)] = agent.utility(MdpState{s});
  return u;
}

PlannerSetup planner_setup(const PlannerConfig& config, const MdpEnvConfig& env, const std::filesystem::path& scratch) {
  PlannerSetup s;
  s.config = config;
  s.model.sim = mismatched_model(env.sim, config.model_error, scratch);
  s.model.world = env.world;
  s.model.actions = env.actions;
  s.model.player = env.player;
  s.model.opponents_dir = env.opponents_dir;
  if (config.leaf == LeafHeuristic::Table) s.utilities = table_utilities(config.table);
  return s;
}

std::unique_ptr<PlanningTree> make_planning_tree(const PlannerSetup& setup, const MdpModel& mdp) {
  return std::make_unique<PlanningTree>(setup.model, mdp, setup.config, setup.utilities);
}

}  // namespace kicker
