// DecisionTreeSelector: KiRo's reactive action selection (thesis §2.2,
// Fig. 2.7) as a Selector, the baseline of Table 7.3: "as soon as the ball
// is kick-able, KiRo will select Kick". At the MDP's decision points:
//   KickImmediately, DribbleKick  → KickFastForward
//   Opponent                      → SoftBlock (the module's only action)
//   Dribble                       → the shortest way to a kick-able ball:
//     the dribble whose target is the ball's own region, Still before
//     LowSpeed, else the nearest region (ties: towards the middle); among
//     dribbles with that target the first by action id.
// It does not learn.
#pragma once

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

class DecisionTreeSelector final : public Selector {
 public:
  explicit DecisionTreeSelector(const MdpModel& model) : model_(&model) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override;

 private:
  const MdpModel* model_;
};

}  // namespace kicker
