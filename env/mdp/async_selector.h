// AsyncSelector: a Selector that may take longer than one control cycle to
// decide (the planning tree, agents/planning). The hardware runner asks it
// every cycle while the Player waits at a decision point; until it answers
// the Player holds the rods, as it does while waiting for any decision.
#pragma once

#include <optional>

#include "kicker/env/mdp/selector.h"

namespace kicker {

class AsyncSelector {
 public:
  virtual ~AsyncSelector() = default;
  // the first call at a decision point starts deciding (from the context
  // perceive() gave last); nullopt: not ready yet, ask again next cycle
  virtual std::optional<MdpAction> poll(MdpState state, const ActionMask& mask) = 0;
};

}  // namespace kicker
