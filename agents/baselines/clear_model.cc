#include "kicker/agents/baselines/clear_model.h"

#include "kicker/agents/baselines/dribble_choice.h"

namespace kicker {

MdpAction ClearModelSelector::choose(MdpState state, const ActionMask& mask) {
  std::optional<Module> m = module_of(state);
  const MdpAction do_nothing = to_action(BasicAction::DoNothing), kick = to_action(BasicAction::KickFastForward);
  if (m == Module::KickImmediately && mask.test(do_nothing)) return do_nothing;
  if (m == Module::DribbleKick && mask.test(kick)) return kick;
  if (m == Module::Dribble) {
    // the best target: Middle and Still (0), Middle and LowSpeed (1)
    auto best = cheapest_dribble(*model_, state, mask, [](const StateInfo& t) -> std::optional<int> {
      if (t.region != Region::Middle) return std::nullopt;
      return t.kind == StateKind::Still ? 0 : 1;
    });
    if (best) return *best;
  }
  return first_allowed(*model_, state, mask);
}

}  // namespace kicker
