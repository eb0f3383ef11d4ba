// Helpers shared by the tests in tests/mdp: readable printing of states and
// actions in gtest messages, and the table of the shipped config.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>

#include "kicker/env/mdp/mdp_action.h"
#include "kicker/env/mdp/mdp_state.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

// gtest prints a state as "DefenderLeft1NegativeLock (35)"
inline void PrintTo(MdpState s, std::ostream* os) {
  if (valid(s))
    *os << state_name(s) << " (" << s.id << ")";
  else
    *os << "invalid state " << s.id;
}
inline void PrintTo(MdpAction a, std::ostream* os) { *os << "action " << a.id; }

namespace test {

inline const TableConfig& shipped_table() {
  static const TableConfig t =
      TableConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "table.json");
  return t;
}

inline constexpr RodRole kRods[] = {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker};

}  // namespace test
}  // namespace kicker
