#include "kicker/agents/baselines/decision_tree.h"

#include <cstdlib>
#include <limits>

namespace kicker {
namespace {

// how far a dribble's target is from where the ball is: regions apart,
// then towards the middle, then Still before LowSpeed
int cost(const StateInfo& at, const StateInfo& target) {
  const int here = static_cast<int>(*at.region), there = static_cast<int>(*target.region);
  const int middle = static_cast<int>(Region::Middle);
  const int apart = std::abs(here - there);
  const int off_centre = std::abs(there - middle) > std::abs(here - middle) ? 1 : 0;
  const int slow = target.kind == StateKind::LowSpeed ? 1 : 0;
  return apart * 4 + off_centre * 2 + slow;
}

}  // namespace

MdpAction DecisionTreeSelector::choose(MdpState state, const ActionMask& mask) {
  const MdpAction kick = to_action(BasicAction::KickFastForward);
  std::optional<Module> m = module_of(state);
  if (m && (*m == Module::KickImmediately || *m == Module::DribbleKick) && mask.test(kick)) return kick;
  if (m && *m == Module::Dribble) {
    const StateInfo& at = state_info(state);
    int best_cost = std::numeric_limits<int>::max();
    std::optional<MdpAction> best;
    for (MdpAction a : model_->actions(state)) {
      if (!mask.test(a)) continue;
      std::span<const MdpState> targets = model_->dribble_targets(a);
      if (targets.empty()) continue;
      // a target list: its nearest target
      int c = std::numeric_limits<int>::max();
      for (MdpState t : targets) c = std::min(c, cost(at, state_info(t)));
      if (c < best_cost) {
        best_cost = c;
        best = a;
      }
    }
    if (best) return *best;
  }
  // anything else: the first action the mask allows
  for (MdpAction a : model_->actions(state))
    if (mask.test(a)) return a;
  return MdpAction{0};
}

}  // namespace kicker
