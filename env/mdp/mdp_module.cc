#include "kicker/env/mdp/mdp_module.h"

#include <array>

namespace kicker {
namespace {

constexpr std::array<BasicAction, 1> kOpponentActions = {BasicAction::SoftBlock};
constexpr std::array<BasicAction, 2> kKickImmediatelyActions = {BasicAction::KickFastForward, BasicAction::DoNothing};

}  // namespace

const char* module_name(Module m) {
  switch (m) {
    case Module::Opponent: return "Opponent";
    case Module::KickImmediately: return "KickImmediately";
    case Module::DribbleKick: return "DribbleKick";
    case Module::Dribble: return "Dribble";
  }
  return "?";
}

std::optional<Module> module_from_name(std::string_view name) {
  for (int i = 0; i < kNumModules; ++i)
    if (name == module_name(static_cast<Module>(i))) return static_cast<Module>(i);
  return std::nullopt;
}

StateSet module_start_set(Module m) {
  switch (m) {
    case Module::Opponent: return StateSet::OpponentStart;
    case Module::KickImmediately: return StateSet::KickImmediatelyStart;
    case Module::DribbleKick: return StateSet::KickStart;
    case Module::Dribble: return StateSet::DribbleStart;
  }
  return StateSet::DribbleStart;
}

std::optional<Module> module_of(MdpState s) {
  StateSet set = state_set(s);
  for (int i = 0; i < kNumModules; ++i)
    if (module_start_set(static_cast<Module>(i)) == set) return static_cast<Module>(i);
  return std::nullopt;
}

std::span<const BasicAction> module_basic_actions(Module m) {
  switch (m) {
    case Module::Opponent: return kOpponentActions;
    case Module::KickImmediately: return kKickImmediatelyActions;
    case Module::DribbleKick: return kick_actions();
    case Module::Dribble: return {};
  }
  return {};
}

const char* dribble_outcome_name(DribbleOutcome o) {
  switch (o) {
    case DribbleOutcome::Success: return "Success";
    case DribbleOutcome::NegativeLoose: return "NegativeLoose";
    case DribbleOutcome::PositiveLoose: return "PositiveLoose";
    case DribbleOutcome::Stopped: return "Stopped";
  }
  return "?";
}

MdpState loose_state(RodRole rod, DribbleOutcome o) {
  bool negative = o == DribbleOutcome::NegativeLoose;
  switch (rod) {
    // behind the goalkeeper: its own goal; ahead: the opponent's attacker
    case RodRole::Goalkeeper: return negative ? kOwnGoal : opponent_state(RodRole::Attacker);
    // behind the defender: the robot's goalkeeper, gaining a rolling ball
    case RodRole::Defender:
      return negative ? *region_state(StateKind::Rolling, RodRole::Goalkeeper, Region::Middle)
                      : opponent_state(RodRole::Attacker);
    case RodRole::Midfield: return negative ? opponent_state(RodRole::Attacker) : opponent_state(RodRole::Midfield);
    case RodRole::Attacker: return negative ? opponent_state(RodRole::Midfield) : opponent_state(RodRole::Defender);
  }
  return kOwnGoal;
}

std::optional<std::int64_t> thesis_total_transitions(DribbleForm form) {
  switch (form) {
    case DribbleForm::Combined: return 31005;   // Fig. 5.10 (a)
    case DribbleForm::Single: return 229905;    // Fig. 5.10 (b)
    case DribbleForm::TargetList: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace kicker
