// Helpers for the ADP tests: states and actions by name, the default config.
#pragma once

#include <random>
#include <stdexcept>
#include <string>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/agents/adp/transition_table.h"
#include "kicker/env/mdp/mdp_model.h"

namespace kicker::test {

inline MdpState S(std::string_view name) {
  auto s = state_from_name(name);
  if (!s) throw std::invalid_argument("no state " + std::string(name));
  return *s;
}
inline MdpAction A(const MdpModel& m, std::string_view name) {
  auto a = m.action_from_name(name);
  if (!a) throw std::invalid_argument("no action " + std::string(name));
  return *a;
}
// n transitions, each of a random row to a random possible next state;
// calls add(state, action, next) for each
template <class Add>
void random_transitions(const MdpModel& m, const TransitionTable& layout, int n, std::uint64_t seed, Add add) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < n; ++i) {
    int row = static_cast<int>(rng() % static_cast<std::uint64_t>(m.num_rows()));
    auto ends = m.row_end_states(row);
    add(layout.row_state(row), layout.row_action(row), ends[rng() % ends.size()]);
  }
}

inline std::string config_dir() { return std::string(KICKER_SOURCE_DIR) + "/configs"; }

}  // namespace kicker::test
