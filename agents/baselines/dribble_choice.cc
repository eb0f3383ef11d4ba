#include "kicker/agents/baselines/dribble_choice.h"

namespace kicker {

std::optional<MdpAction> cheapest_dribble(const MdpModel& model, MdpState state, const ActionMask& mask,
                                          const std::function<std::optional<int>(const StateInfo&)>& cost) {
  std::optional<MdpAction> best;
  std::optional<int> best_cost;
  for (MdpAction a : model.actions(state)) {
    if (!mask.test(a)) continue;
    std::optional<int> c;
    for (MdpState t : model.dribble_targets(a)) {
      std::optional<int> ct = cost(state_info(t));
      if (ct && (!c || *ct < *c)) c = ct;
    }
    if (c && (!best_cost || *c < *best_cost)) {
      best_cost = c;
      best = a;
    }
  }
  return best;
}

MdpAction first_allowed(const MdpModel& model, MdpState state, const ActionMask& mask) {
  for (MdpAction a : model.actions(state))
    if (mask.test(a)) return a;
  return MdpAction{0};
}

}  // namespace kicker
