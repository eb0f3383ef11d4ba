// The actions of the StarKick MDP (thesis §5.1.2, Fig. 5.9; SPEC §4, §5):
// ids, stable names, the three forms of DribbleActions, which PassAction
// applies in which DribbleStart state, and the action mask a Selector is
// given.
//
// Ids. The 16 basic actions have the same ids in every model:
//   0..5   KickFastForward, KickFastLeft, KickFastRight,
//          KickSlowForward, KickSlowLeft, KickSlowRight      (KickActions)
//   6      DoNothing
//   7..14  PassLongBackLeft, PassLongBackRight, PassShortBackLeft,
//          PassShortBackRight, PassParallelLeft, PassParallelRight,
//          TouchLeft, TouchRight                              (PassActions)
//   15     SoftBlock (the Opponent module's only "action")
// The DribbleActions of one form follow from id 16 (MdpModel, mdp_model.h,
// builds them); their names are stable across forms and models:
//   Combined   (Start, Target)      Dribble(LowSpeedDefenderLeft0)
//              Start is the state the action is taken in, so the action
//              names only the Target: one of the rod's KickStartStates.
//   Single     (Action, Target)     Dribble(PassLongBackRight,LowSpeedDefenderLeft0)
//   TargetList (Action, TargetList) Dribble(PassLongBackRight,[LowSpeedDefenderMiddle,LowSpeedDefenderLeft0])
//              the list in region order Right1 → Left1; see
//              for_each_target_list() for which lists exist.
// PassActions are MDP actions only inside a Single/TargetList dribble; no
// module offers them on their own.
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "kicker/env/mdp/mdp_state.h"

namespace kicker {

// an action of an MdpModel: a dense id in [0, model.num_actions())
struct MdpAction {
  int id = 0;
  friend constexpr auto operator<=>(MdpAction, MdpAction) = default;
};

// the actions every model has, in id order
enum class BasicAction : std::uint8_t {
  KickFastForward, KickFastLeft, KickFastRight, KickSlowForward, KickSlowLeft, KickSlowRight,
  DoNothing,
  PassLongBackLeft, PassLongBackRight, PassShortBackLeft, PassShortBackRight,
  PassParallelLeft, PassParallelRight, TouchLeft, TouchRight,
  SoftBlock,
};
inline constexpr int kNumBasicActions = 16;
inline constexpr int kNumKickActions = 6;
inline constexpr int kNumPassActions = 8;
inline constexpr BasicAction kFirstKick = BasicAction::KickFastForward;
inline constexpr BasicAction kFirstPass = BasicAction::PassLongBackLeft;

constexpr MdpAction to_action(BasicAction b) { return MdpAction{static_cast<int>(b)}; }
constexpr std::optional<BasicAction> to_basic(MdpAction a) {
  if (a.id < 0 || a.id >= kNumBasicActions) return std::nullopt;
  return static_cast<BasicAction>(a.id);
}
constexpr bool is_kick(BasicAction b) { return static_cast<int>(b) < kNumKickActions; }
constexpr bool is_pass(BasicAction b) {
  int i = static_cast<int>(b) - static_cast<int>(kFirstPass);
  return i >= 0 && i < kNumPassActions;
}
// "KickFastForward", ...
const char* basic_action_name(BasicAction b);
std::optional<BasicAction> basic_action_from_name(std::string_view name);
// the six KickActions and the eight PassActions, in id order
std::span<const BasicAction> kick_actions();
std::span<const BasicAction> pass_actions();

// which PassActions a DribbleStart state allows (thesis §5.1.1, SPEC §4):
// the lock-band passes (PassLongBack, PassShortBack, PassParallel, both
// directions) move or slip off a figure pressing the ball, so they apply
// in the four lock-band kinds — a LockStill ball is pressed first; Touch
// pushes a still, unlocked ball with a figure's side, so Touch{Left,Right}
// apply only at KickableStill, "where only touch actions are available to
// pass it parallel". The thesis does not split the lock passes by band, so
// neither does this rule. (The thesis's potential transition counts ignore
// the rule and use all eight PassActions; see mdp_model.h.)
bool pass_applies(BasicAction pass, StateKind kind);

// ---- DribbleActions -----------------------------------------------------------

// the three forms of §5.1.2 (Combined-Dribble, Single-Dribble and the
// (Action, TargetList) extension of Fig. 5.8)
enum class DribbleForm : std::uint8_t { Combined, Single, TargetList };
inline constexpr int kNumDribbleForms = 3;
const char* dribble_form_name(DribbleForm f);  // "combined", "single", "targetlist"
std::optional<DribbleForm> dribble_form_from_name(std::string_view name);

enum class ActionKind : std::uint8_t { Kick, DoNothing, Pass, SoftBlock, Dribble };
const char* action_kind_name(ActionKind k);  // "kick", "do_nothing", "pass", "soft_block", "dribble"
ActionKind action_kind(BasicAction b);

// The TargetList rule (finite and physical): a pass rolls the ball along a
// line, so the regions where it is worth stopping it form one contiguous
// stretch of the rod. A target list is a run of 1 … region_count(rod)
// adjacent regions of one rod, all at the same speed (all Still… or all
// LowSpeed…). A 5-region rod has 15 runs per speed, 30 lists; the
// goalkeeper 6 per speed, 12 lists; 3 × 30 + 12 = 102 lists, × 8
// PassActions = 816 TargetList actions. A list of one is the Single form's
// (Action, Target). `f(targets)` is called for each list of `rod`: Still
// before LowSpeed, then by first region (Right → Left), then by length;
// `targets` is valid for the call only.
template <class F>
void for_each_target_list(RodRole rod, F&& f);

// "Dribble(<target>)", "Dribble(<pass>,<target>)", "Dribble(<pass>,[<t>,<t>])"
std::string dribble_action_name(DribbleForm form, std::optional<BasicAction> pass,
                                std::span<const MdpState> targets);

// ---- the mask a Selector is given ---------------------------------------------

// which actions of a model apply in one state: a view of the model's bits
// (valid while the model lives), one bit per action id
class ActionMask {
 public:
  ActionMask() = default;
  ActionMask(std::span<const std::uint64_t> words, int size) : words_(words), size_(size) {}

  int size() const { return size_; }  // the model's number of actions
  bool test(MdpAction a) const {
    return a.id >= 0 && a.id < size_ && ((words_[a.id / 64] >> (a.id % 64)) & 1u) != 0;
  }
  int count() const;  // actions that apply
  bool any() const { return count() > 0; }
  std::span<const std::uint64_t> words() const { return words_; }

 private:
  std::span<const std::uint64_t> words_;
  int size_ = 0;
};

// ---- template definitions -----------------------------------------------------

template <class F>
void for_each_target_list(RodRole rod, F&& f) {
  std::span<const MdpState> rod_kick = rod_states(StateSet::KickStart, rod);  // region-major, Still then LowSpeed
  const int n = region_count(rod);
  MdpState list[5];
  for (int speed = 0; speed < kNumKickKinds; ++speed)
    for (int first = 0; first < n; ++first)
      for (int len = 1; first + len <= n; ++len) {
        for (int k = 0; k < len; ++k) list[k] = rod_kick[static_cast<std::size_t>((first + k) * kNumKickKinds + speed)];
        f(std::span<const MdpState>(list, static_cast<std::size_t>(len)));
      }
}

}  // namespace kicker
