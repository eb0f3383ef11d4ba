// ClearModelSelector: StarKick's hand-configured play of the thesis's
// Clear model (§6.3.2, §6.3.4; Table 7.3's "Clear model"): "whenever a rod
// gets the ball, it tries to pass the ball to the middle, and shoot the
// ball with the action KickFastForward ... When the ball is still or moving
// with low speed in these [kick] regions, the rod performs the
// KickFastForward". The kick regions are the rods' Middle regions, in
// front of the goal. As a Selector:
//   KickImmediately → KickFastForward when the slowly rolling ball is in
//                     the rod's Middle region, else DoNothing (the ball is
//                     stopped and passed to the middle)
//   Dribble         → the dribble whose target is the rod's Middle region
//                     (Still before LowSpeed; a TargetList containing it),
//                     first by action id. When the last such dribble from
//                     this rod and region failed (the Player gave it up,
//                     or it stalled: e.g. a figure that cannot get beside
//                     the ball at its travel limit), the
//                     rod shoots from where the ball is: the dribble to the
//                     ball's own region (Still before LowSpeed)
//   DribbleKick     → KickFastForward
// It does not learn; it remembers only its last dribble to the middle.
#pragma once

#include <optional>

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/selector.h"

namespace kicker {

class ClearModelSelector final : public Selector {
 public:
  explicit ClearModelSelector(const MdpModel& model) : model_(&model) {}
  MdpAction choose(MdpState state, const ActionMask& mask) override;
  void observe(const Transition& t) override;

 private:
  const MdpModel* model_;
  // the rod and region of the last dribble to the middle, while no
  // transition but its failure has been seen since it was chosen
  std::optional<RodRegion> tried_middle_;
};

}  // namespace kicker
