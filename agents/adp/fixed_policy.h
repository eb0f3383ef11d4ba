// A table played as it is: its policy iterated to convergence once, and
// neither learning nor planning afterwards (kicker eval and kicker play
// without --learn, the points of kicker curve).
#pragma once

#include "kicker/agents/adp/adp_agent.h"

namespace kicker {

inline void fix_policy(AdpAgent& agent) {
  agent.iterate_offline();
  agent.set_learning(false);
  agent.set_plan_before_choose(false);
}

}  // namespace kicker
