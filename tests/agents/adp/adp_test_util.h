// Helpers for the ADP tests: states and actions by name, the default config.
#pragma once

#include <stdexcept>
#include <string>

#include "kicker/agents/adp/adp_config.h"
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
inline std::string config_dir() { return std::string(KICKER_SOURCE_DIR) + "/configs"; }

}  // namespace kicker::test
