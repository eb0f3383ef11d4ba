// ClearModelSelector: the hand-configured kick pattern of the Clear model
// (thesis §6.3.2): pass the ball to the middle and shoot it with
// KickFastForward; a ball still or slow in a kick region is kicked.
#include "kicker/agents/baselines/clear_model.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

MdpState S(std::string_view n) { return *state_from_name(n); }

TEST(ClearModel, KicksASlowBallInTheMiddleAndLetsItComeElsewhere) {
  MdpModel model(DribbleForm::Combined);
  ClearModelSelector clear(model);
  for (RodRole rod : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker}) {
    MdpState middle = *region_state(StateKind::Rolling, rod, Region::Middle);
    EXPECT_EQ(clear.choose(middle, model.mask(middle)), to_action(BasicAction::KickFastForward)) << state_name(middle);
    MdpState side = *region_state(StateKind::Rolling, rod, Region::Left0);
    EXPECT_EQ(clear.choose(side, model.mask(side)), to_action(BasicAction::DoNothing)) << state_name(side);
  }
  EXPECT_EQ(clear.choose(S("StillAttackerMiddle"), model.mask(S("StillAttackerMiddle"))),
            to_action(BasicAction::KickFastForward));
  EXPECT_EQ(clear.choose(S("LowSpeedAttackerMiddle"), model.mask(S("LowSpeedAttackerMiddle"))),
            to_action(BasicAction::KickFastForward));
  EXPECT_EQ(model.action_name(clear.choose(S("AttackerLeft1NegativeLock"), model.mask(S("AttackerLeft1NegativeLock")))),
            "Dribble(StillAttackerMiddle)");
}

TEST(ClearModel, DribblesToTheMiddleInEveryForm) {
  for (DribbleForm f : {DribbleForm::Combined, DribbleForm::Single, DribbleForm::TargetList}) {
    MdpModel model(f);
    for (MdpState s : model.module_start_states(Module::Dribble)) {
      ClearModelSelector clear(model);
      MdpAction a = clear.choose(s, model.mask(s));
      ASSERT_TRUE(model.mask(s).test(a));
      bool middle = false;
      for (MdpState t : model.dribble_targets(a)) middle |= state_info(t).region == Region::Middle;
      EXPECT_TRUE(middle) << state_name(s) << " " << model.action_name(a);
    }
  }
}

TEST(ClearModel, ShootsFromWhereTheBallIsWhenThePassToTheMiddleCameToNothing) {
  MdpModel model(DribbleForm::Combined);
  ClearModelSelector clear(model);
  const MdpState at = S("AttackerLeft0KickableStill");
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerMiddle)");
  // the Player gave the dribble up (no transition): the ball is still there
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerLeft0)");
  // after that, the middle again
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerMiddle)");
  // the dribble stalled with the ball still there: a failure too
  Transition t;
  t.module = Module::Dribble;
  t.state = at;
  t.next = at;
  clear.observe(t);
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerLeft0)");
  // play went on (another module's transition) before the ball came back:
  // the next dribble from the same region tries the middle again
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerMiddle)");
  Transition opponent;
  opponent.module = Module::Opponent;
  opponent.state = S("OpponentDefender");
  opponent.next = at;
  clear.observe(t);
  clear.observe(opponent);
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerMiddle)");
  // a dribble that reached the middle: likewise
  Transition arrived = t;
  arrived.next = S("StillAttackerMiddle");
  clear.observe(arrived);
  // the same region in another kind of state counts as the same place
  const MdpState locked = S("AttackerLeft0PositiveLockStill");
  EXPECT_EQ(model.action_name(clear.choose(at, model.mask(at))), "Dribble(StillAttackerMiddle)");
  EXPECT_EQ(model.action_name(clear.choose(locked, model.mask(locked))), "Dribble(StillAttackerLeft0)");
}

}  // namespace
}  // namespace kicker
