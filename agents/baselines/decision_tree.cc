#include "kicker/agents/baselines/decision_tree.h"

#include <cstdlib>

#include "kicker/agents/baselines/dribble_choice.h"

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
    auto best = cheapest_dribble(*model_, state, mask, [&](const StateInfo& t) -> std::optional<int> { return cost(at, t); });
    if (best) return *best;
  }
  // anything else: the first action the mask allows
  return first_allowed(*model_, state, mask);
}

}  // namespace kicker
