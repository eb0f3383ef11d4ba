// ClearModelSelector: the hand-configured kick pattern of the Clear and
// Centered models (thesis §6.3.4).
#include "kicker/agents/baselines/clear_model.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

MdpState S(std::string_view n) { return *state_from_name(n); }

TEST(ClearModel, LetsARollingBallComeAndKicksFromTheMiddle) {
  MdpModel model(DribbleForm::Combined);
  ClearModelSelector clear(model);
  EXPECT_EQ(clear.choose(S("RollingAttackerLeft1"), model.mask(S("RollingAttackerLeft1"))),
            to_action(BasicAction::DoNothing));
  EXPECT_EQ(clear.choose(S("StillAttackerMiddle"), model.mask(S("StillAttackerMiddle"))),
            to_action(BasicAction::KickFastForward));
  EXPECT_EQ(model.action_name(clear.choose(S("AttackerLeft1NegativeLock"), model.mask(S("AttackerLeft1NegativeLock")))),
            "Dribble(StillAttackerMiddle)");
}

TEST(ClearModel, DribblesToTheMiddleInEveryForm) {
  for (DribbleForm f : {DribbleForm::Combined, DribbleForm::Single, DribbleForm::TargetList}) {
    MdpModel model(f);
    ClearModelSelector clear(model);
    for (MdpState s : model.module_start_states(Module::Dribble)) {
      MdpAction a = clear.choose(s, model.mask(s));
      ASSERT_TRUE(model.mask(s).test(a));
      bool middle = false;
      for (MdpState t : model.dribble_targets(a)) middle |= state_info(t).region == Region::Middle;
      EXPECT_TRUE(middle) << state_name(s) << " " << model.action_name(a);
    }
  }
}

}  // namespace
}  // namespace kicker
