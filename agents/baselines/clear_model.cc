#include "kicker/agents/baselines/clear_model.h"

namespace kicker {

MdpAction ClearModelSelector::choose(MdpState state, const ActionMask& mask) {
  std::optional<Module> m = module_of(state);
  const MdpAction do_nothing = to_action(BasicAction::DoNothing), kick = to_action(BasicAction::KickFastForward);
  if (m == Module::KickImmediately && mask.test(do_nothing)) return do_nothing;
  if (m == Module::DribbleKick && mask.test(kick)) return kick;
  if (m == Module::Dribble) {
    // the best target: Middle and Still (0), Middle and LowSpeed (1)
    std::optional<MdpAction> best;
    int best_rank = 2;
    for (MdpAction a : model_->actions(state)) {
      if (!mask.test(a)) continue;
      for (MdpState t : model_->dribble_targets(a)) {
        const StateInfo& i = state_info(t);
        if (i.region != Region::Middle) continue;
        const int rank = i.kind == StateKind::Still ? 0 : 1;
        if (rank < best_rank) {
          best_rank = rank;
          best = a;
        }
      }
    }
    if (best) return *best;
  }
  for (MdpAction a : model_->actions(state))
    if (mask.test(a)) return a;
  return MdpAction{0};
}

}  // namespace kicker
