#include "kicker/agents/console/policy_view.h"

#include <string>

namespace kicker {

std::array<float, kNumModules> well_learned_fractions(const AdpAgent& agent) {
  std::array<float, kNumModules> f{};
  const TransitionTable& t = agent.table();
  for (int m = 0; m < kNumModules; ++m) {
    const Module mod = static_cast<Module>(m);
    const int rows = t.module_rows(mod);
    f[static_cast<std::size_t>(m)] =
        rows > 0 ? static_cast<float>(t.well_learned_rows(mod, agent.config().threshold(mod))) / static_cast<float>(rows) : 0.f;
  }
  return f;
}

void fill_policy(PolicySnapshot& p, const AdpAgent& agent, std::uint64_t cycle) {
  p.cycle = cycle;
  p.has_table = true;
  for (int s = 0; s < kNumMdpStates; ++s) {
    p.utility[static_cast<std::size_t>(s)] = static_cast<float>(agent.utility(MdpState{s}));
    const std::optional<MdpAction> a = agent.policy(MdpState{s});
    p.action[static_cast<std::size_t>(s)] = static_cast<std::int16_t>(a ? a->id : -1);
  }
  for (int m = 0; m < kNumModules; ++m)
    p.module_transitions[static_cast<std::size_t>(m)] = agent.table().module_total(static_cast<Module>(m));
  p.well_learned = well_learned_fractions(agent);
}

nlohmann::json state_actions(const AdpAgent& agent, MdpState s) {
  const TransitionTable& t = agent.table();
  const MdpModel& model = agent.model();
  nlohmann::json j = {{"state", std::string(state_name(s))}, {"utility", agent.utility(s)}};
  const std::optional<MdpAction> best = agent.policy(s);
  j["policy"] = best ? nlohmann::json(std::string(model.action_name(*best))) : nlohmann::json(nullptr);
  nlohmann::json actions = nlohmann::json::array();
  for (int row = t.first_row(s); row < t.first_row(s) + t.row_count(s); ++row) {
    const MdpAction a = t.row_action(row);
    const std::int64_t total = t.row_total(row);
    nlohmann::json next = nlohmann::json::array();
    const std::span<const MdpState> ends = model.row_end_states(row);
    const std::span<const std::int64_t> counts = t.row_counts(row);
    for (std::size_t i = 0; i < ends.size() && i < counts.size(); ++i)
      if (counts[i] > 0)
        next.push_back({{"state", std::string(state_name(ends[i]))},
                        {"count", counts[i]},
                        {"p", static_cast<double>(counts[i]) / static_cast<double>(total)}});
    actions.push_back({{"action", std::string(model.action_name(a))},
                       {"q", agent.q(s, a)},
                       {"count", total},
                       {"allowed", agent.allowed(row)},
                       {"well_learned", total >= agent.config().threshold(t.row_module(row))},
                       {"next", std::move(next)}});
  }
  j["actions"] = std::move(actions);
  return j;
}

}  // namespace kicker
