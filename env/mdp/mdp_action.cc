#include "kicker/env/mdp/mdp_action.h"

#include <array>
#include <bit>

namespace kicker {
namespace {

constexpr std::array<BasicAction, kNumKickActions> kKicks = {
    BasicAction::KickFastForward, BasicAction::KickFastLeft, BasicAction::KickFastRight,
    BasicAction::KickSlowForward, BasicAction::KickSlowLeft, BasicAction::KickSlowRight};
constexpr std::array<BasicAction, kNumPassActions> kPasses = {
    BasicAction::PassLongBackLeft,  BasicAction::PassLongBackRight, BasicAction::PassShortBackLeft,
    BasicAction::PassShortBackRight, BasicAction::PassParallelLeft, BasicAction::PassParallelRight,
    BasicAction::TouchLeft,          BasicAction::TouchRight};

}  // namespace

const char* basic_action_name(BasicAction b) {
  switch (b) {
    case BasicAction::KickFastForward: return "KickFastForward";
    case BasicAction::KickFastLeft: return "KickFastLeft";
    case BasicAction::KickFastRight: return "KickFastRight";
    case BasicAction::KickSlowForward: return "KickSlowForward";
    case BasicAction::KickSlowLeft: return "KickSlowLeft";
    case BasicAction::KickSlowRight: return "KickSlowRight";
    case BasicAction::DoNothing: return "DoNothing";
    case BasicAction::PassLongBackLeft: return "PassLongBackLeft";
    case BasicAction::PassLongBackRight: return "PassLongBackRight";
    case BasicAction::PassShortBackLeft: return "PassShortBackLeft";
    case BasicAction::PassShortBackRight: return "PassShortBackRight";
    case BasicAction::PassParallelLeft: return "PassParallelLeft";
    case BasicAction::PassParallelRight: return "PassParallelRight";
    case BasicAction::TouchLeft: return "TouchLeft";
    case BasicAction::TouchRight: return "TouchRight";
    case BasicAction::SoftBlock: return "SoftBlock";
  }
  return "?";
}

std::optional<BasicAction> basic_action_from_name(std::string_view name) {
  for (int i = 0; i < kNumBasicActions; ++i)
    if (name == basic_action_name(static_cast<BasicAction>(i))) return static_cast<BasicAction>(i);
  return std::nullopt;
}

std::span<const BasicAction> kick_actions() { return kKicks; }
std::span<const BasicAction> pass_actions() { return kPasses; }

bool pass_applies(BasicAction pass, StateKind kind) {
  if (!is_pass(pass)) return false;
  bool touch = pass == BasicAction::TouchLeft || pass == BasicAction::TouchRight;
  switch (kind) {
    case StateKind::NegativeLock:
    case StateKind::PositiveLock:
    case StateKind::NegativeLockStill:
    case StateKind::PositiveLockStill: return !touch;
    case StateKind::KickableStill: return touch;
    default: return false;
  }
}

const char* dribble_form_name(DribbleForm f) {
  switch (f) {
    case DribbleForm::Combined: return "combined";
    case DribbleForm::Single: return "single";
    case DribbleForm::TargetList: return "targetlist";
  }
  return "?";
}

std::optional<DribbleForm> dribble_form_from_name(std::string_view name) {
  for (int i = 0; i < kNumDribbleForms; ++i)
    if (name == dribble_form_name(static_cast<DribbleForm>(i))) return static_cast<DribbleForm>(i);
  return std::nullopt;
}

const char* action_kind_name(ActionKind k) {
  switch (k) {
    case ActionKind::Kick: return "kick";
    case ActionKind::DoNothing: return "do_nothing";
    case ActionKind::Pass: return "pass";
    case ActionKind::SoftBlock: return "soft_block";
    case ActionKind::Dribble: return "dribble";
  }
  return "?";
}

ActionKind action_kind(BasicAction b) {
  if (is_kick(b)) return ActionKind::Kick;
  if (is_pass(b)) return ActionKind::Pass;
  if (b == BasicAction::DoNothing) return ActionKind::DoNothing;
  return ActionKind::SoftBlock;
}

std::string dribble_action_name(DribbleForm form, std::optional<BasicAction> pass,
                                std::span<const MdpState> targets) {
  std::string n = "Dribble(";
  if (form != DribbleForm::Combined && pass) n += std::string(basic_action_name(*pass)) + ",";
  if (form == DribbleForm::TargetList) n += "[";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i) n += ",";
    n += state_name(targets[i]);
  }
  if (form == DribbleForm::TargetList) n += "]";
  return n + ")";
}

int ActionMask::count() const {
  int n = 0;
  for (std::uint64_t w : words_) n += std::popcount(w);
  return n;
}

}  // namespace kicker
