#include "kicker/agents/baselines/clear_model.h"

#include "kicker/agents/baselines/dribble_choice.h"

namespace kicker {

void ClearModelSelector::observe(const Transition& t) {
  // the dribble to the middle failed (stalled by a figure's travel limit,
  // or a Loose): the memory kept, so that the next decision here shoots
  const StateInfo& next = state_info(t.next);
  const bool arrived = tried_middle_ && next.rod == tried_middle_->rod && next.region == Region::Middle;
  if (tried_middle_ && t.module == Module::Dribble && !t.credited && !arrived) return;
  tried_middle_.reset();
}

MdpAction ClearModelSelector::choose(MdpState state, const ActionMask& mask) {
  std::optional<Module> m = module_of(state);
  const StateInfo& at = state_info(state);
  const MdpAction do_nothing = to_action(BasicAction::DoNothing), kick = to_action(BasicAction::KickFastForward);
  const bool in_kick_region = at.region == Region::Middle;
  std::optional<RodRegion> tried = tried_middle_;
  tried_middle_.reset();
  if (m == Module::KickImmediately) {
    if (in_kick_region && mask.test(kick)) return kick;
    if (mask.test(do_nothing)) return do_nothing;
  }
  if (m == Module::DribbleKick && mask.test(kick)) return kick;
  if (m == Module::Dribble && at.rod && at.region) {
    const RodRegion here{*at.rod, *at.region};
    const bool failed_here = tried && tried->rod == here.rod && tried->region == here.region;
    // Still (0) before LowSpeed (1) in the target region
    auto in_region = [](Region r) {
      return [r](const StateInfo& t) -> std::optional<int> {
        if (t.region != r) return std::nullopt;
        return t.kind == StateKind::Still ? 0 : 1;
      };
    };
    if (!failed_here) {
      auto middle = cheapest_dribble(*model_, state, mask, in_region(Region::Middle));
      if (middle) {
        tried_middle_ = here;
        return *middle;
      }
    }
    auto shoot_here = cheapest_dribble(*model_, state, mask, in_region(*at.region));
    if (shoot_here) return *shoot_here;
  }
  return first_allowed(*model_, state, mask);
}

}  // namespace kicker
