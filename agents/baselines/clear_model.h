// ClearModelSelector: StarKick's hand-configured play of the thesis's
// Clear and Centered models (§6.3.2, §6.3.4; Table 7.3's "Clear model").
// There the MDP records were given by hand so that policy iteration
// reproduced an intended kick pattern: KickImmediately always DoNothing
// (its kicks were given bad results), the ball dribbled to the middle of
// the rod, and kicked forward from there. As a Selector:
//   KickImmediately → DoNothing
//   Dribble         → the dribble whose target is the rod's Middle region
//                     (Still before LowSpeed; a TargetList containing it),
//                     first by action id
//   DribbleKick     → KickFastForward
// It does not learn.
#pragma once

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

class ClearModelSelector final : public Selector {
 public:
  explicit ClearModelSelector(const MdpModel& model) : model_(&model) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override;

 private:
  const MdpModel* model_;
};

}  // namespace kicker
