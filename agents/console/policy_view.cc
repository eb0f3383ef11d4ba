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
  p.dribble = static_cast<int>(agent.model().form());
  for (int s = 0; s < kNumMdpStates; ++s) {
    p.utility[static_cast<std::size_t>(s)] = static_cast<float>(agent.utility(MdpState{s}));
    const std::optional<MdpAction> a = agent.policy(MdpState{s});
    p.action[static_cast<std::size_t>(s)] = static_cast<std::int16_t>(a ? a->id : -1);
  }
  for (int m = 0; m < kNumModules; ++m)
    p.module_transitions[static_cast<std::size_t>(m)] = agent.table().module_total(static_cast<Module>(m));
  p.well_learned = well_learned_fractions(agent);
}

void fill_inspection(StateInspection& out, const AdpAgent* agent, MdpState s) {
  out.state = s.id;
  out.has_table = agent != nullptr;
  out.rows = 0;
  out.truncated = false;
  if (!agent) return;
  out.dribble = static_cast<int>(agent->model().form());
  const TransitionTable& t = agent->table();
  const MdpModel& model = agent->model();
  out.utility = agent->utility(s);
  const std::optional<MdpAction> best = agent->policy(s);
  out.policy = best ? best->id : -1;
  for (int row = t.first_row(s); row < t.first_row(s) + t.row_count(s); ++row) {
    if (out.rows == StateInspection::kMaxRows) {
      out.truncated = true;
      break;
    }
    StateInspection::Row& r = out.row[static_cast<std::size_t>(out.rows++)];
    const MdpAction a = t.row_action(row);
    r.action = a.id;
    r.q = agent->q(s, a);
    r.total = t.row_total(row);
    r.allowed = agent->allowed(row);
    r.well_learned = r.total >= agent->config().threshold(t.row_module(row));
    r.ends = 0;
    const std::span<const MdpState> ends = model.row_end_states(row);
    const std::span<const std::int64_t> counts = t.row_counts(row);
    for (std::size_t i = 0; i < ends.size() && i < counts.size(); ++i) {
      if (counts[i] <= 0) continue;
      if (r.ends == StateInspection::kMaxEnds) {
        out.truncated = true;
        break;
      }
      r.next[static_cast<std::size_t>(r.ends)] = static_cast<std::int16_t>(ends[i].id);
      r.count[static_cast<std::size_t>(r.ends)] = counts[i];
      ++r.ends;
    }
  }
}

}  // namespace kicker
