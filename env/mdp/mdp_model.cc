#include "kicker/env/mdp/mdp_model.h"

#include <algorithm>
#include <set>

#include "kicker/env/mdp/possession.h"

namespace kicker {
namespace {

constexpr std::array<RodRole, kRodsPerTeam> kRods = {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield,
                                                    RodRole::Attacker};

// the rod the thesis's counts assume for every rod: one with the most regions
RodRole nominal_rod() {
  RodRole best = kRods[0];
  for (RodRole r : kRods)
    if (region_count(r) > region_count(best)) best = r;
  return best;
}

std::string times(std::initializer_list<std::int64_t> factors) {
  std::string s;
  for (std::int64_t f : factors) s += (s.empty() ? "" : " × ") + std::to_string(f);
  return s;
}

}  // namespace

MdpModel::MdpModel(DribbleForm form) : form_(form) {
  // the basic actions, ids 0..15
  for (int i = 0; i < kNumBasicActions; ++i) {
    auto b = static_cast<BasicAction>(i);
    add_action({action_kind(b), b, std::nullopt, 0, 0}, basic_action_name(b));
  }

  // the DribbleActions of the form
  first_dribble_ = num_actions();
  switch (form_) {
    case DribbleForm::Combined:
      // (Start, Target): one action per Target; Start is the state it is taken in
      for (MdpState t : states_of(StateSet::KickStart)) {
        MdpState one[1] = {t};
        add_action({ActionKind::Dribble, std::nullopt, state_info(t).rod, 0, 0},
                   dribble_action_name(form_, std::nullopt, one), one);
      }
      break;
    case DribbleForm::Single:
      // (Action, Target), by target and then PassAction
      for (MdpState t : states_of(StateSet::KickStart))
        for (BasicAction p : pass_actions()) {
          MdpState one[1] = {t};
          add_action({ActionKind::Dribble, p, state_info(t).rod, 0, 0}, dribble_action_name(form_, p, one), one);
        }
      break;
    case DribbleForm::TargetList:
      // (Action, TargetList), by rod, list and then PassAction
      for (RodRole rod : kRods)
        for_each_target_list(rod, [&](std::span<const MdpState> list) {
          for (BasicAction p : pass_actions())
            add_action({ActionKind::Dribble, p, rod, 0, 0}, dribble_action_name(form_, p, list), list);
        });
      break;
  }
  for (int i = 0; i < num_actions(); ++i) by_name_.emplace_back(action_names_[i], i);
  std::sort(by_name_.begin(), by_name_.end());

  // rows: the applicable actions of every state, with their end states
  mask_words_ = (num_actions() + 63) / 64;
  masks_.assign(static_cast<std::size_t>(kNumMdpStates * mask_words_), 0);
  state_rows_.push_back(0);
  row_ends_.push_back(0);
  std::span<const MdpState> kick_end = states_of(StateSet::KickEnd);
  for (MdpState s : all_states()) {
    std::optional<Module> m = module_of(s);
    auto add_row = [&](MdpAction a, std::span<const MdpState> ends) {
      row_action_.push_back(a);
      end_state_.insert(end_state_.end(), ends.begin(), ends.end());
      row_ends_.push_back(static_cast<int>(end_state_.size()));
      masks_[static_cast<std::size_t>(s.id * mask_words_ + a.id / 64)] |= std::uint64_t{1} << (a.id % 64);
    };
    if (m && *m != Module::Dribble) {
      for (BasicAction b : module_basic_actions(*m)) add_row(to_action(b), kick_end);
    } else if (m) {
      const StateInfo& si = state_info(s);
      for (MdpAction a : dribble_actions()) {
        const ActionInfo& ai = action_info(a);
        if (ai.rod != si.rod) continue;
        if (ai.basic && !pass_applies(*ai.basic, si.kind)) continue;
        add_row(a, dribble_end_states(s, a));
      }
    }
    state_rows_.push_back(num_rows());
  }

  // modules: the unions of their rows' actions and end states
  for (int k = 0; k < kNumModules; ++k) {
    auto m = static_cast<Module>(k);
    std::set<int> acts, ends;
    for (MdpState s : module_start_states(m))
      for (MdpAction a : actions(s)) {
        acts.insert(a.id);
        for (MdpState e : end_states(s, a)) ends.insert(e.id);
      }
    for (int a : acts) module_actions_[k].push_back(MdpAction{a});
    for (int e : ends) module_ends_[k].push_back(MdpState{e});
    for (int set = 0; set < kNumStateSets; ++set) {
      std::span<const MdpState> named = states_of(static_cast<StateSet>(set));
      if (std::equal(named.begin(), named.end(), module_ends_[k].begin(), module_ends_[k].end()))
        module_end_set_[k] = static_cast<StateSet>(set);
    }
  }
  count_transitions();
}

void MdpModel::add_action(ActionInfo info, std::string name, std::span<const MdpState> targets) {
  info.first_target = static_cast<int>(targets_.size());
  info.num_targets = static_cast<int>(targets.size());
  targets_.insert(targets_.end(), targets.begin(), targets.end());
  all_actions_.push_back(MdpAction{num_actions()});
  actions_.push_back(info);
  action_names_.push_back(std::move(name));
}

std::vector<MdpState> MdpModel::dribble_end_states(MdpState start, MdpAction a) const {
  RodRole rod = *state_info(start).rod;
  std::vector<MdpState> ends(dribble_targets(a).begin(), dribble_targets(a).end());
  ends.push_back(loose_state(rod, DribbleOutcome::NegativeLoose));
  ends.push_back(loose_state(rod, DribbleOutcome::PositiveLoose));
  // Stopped: Single and TargetList after a pass that missed its target; a
  // stalled Combined dribble (the ball kept where no pass moves it on)
  std::span<const MdpState> stopped = rod_states(StateSet::DribbleStart, rod);
  ends.insert(ends.end(), stopped.begin(), stopped.end());
  // held too long (possession.h): the referee gives the opponent the ball
  // (the attacker's and the midfield's are their positive looses already)
  const RodRole zone = rod == RodRole::Goalkeeper ? RodRole::Defender : rod;
  ends.push_back(opponent_state(possession_given_to({Team::Robot, zone}).rod));
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

void MdpModel::count_transitions() {
  const RodRole nominal = nominal_rod();
  const auto kick_end = static_cast<std::int64_t>(states_of(StateSet::KickEnd).size());
  const auto targets = static_cast<std::int64_t>(rod_states(StateSet::KickStart, nominal).size());
  const auto stopped = static_cast<std::int64_t>(rod_states(StateSet::DribbleStart, nominal).size());
  const std::int64_t looses = 2;
  for (int k = 0; k < kNumModules; ++k) {
    auto m = static_cast<Module>(k);
    TransitionCount& c = counts_[k];
    c.module = m;
    const auto starts = static_cast<std::int64_t>(module_start_states(m).size());
    c.start_states = static_cast<int>(starts);
    if (m != Module::Dribble) {
      const auto acts = static_cast<std::int64_t>(module_basic_actions(m).size());
      c.actions_per_start = static_cast<int>(acts);
      c.ends_per_action = static_cast<int>(kick_end);
      c.potential = starts * acts * kick_end;
      c.formula = times({starts, acts, kick_end});
      c.counted = std::string(state_set_name(module_start_set(m))) + " × actions (" +
                  (m == Module::Opponent        ? "SoftBlock"
                   : m == Module::DribbleKick ? "the six KickActions"
                                              : "KickFastForward, DoNothing") +
                  ") × KickEndStates";
    } else if (form_ == DribbleForm::Combined) {
      const std::int64_t ends = 1 + looses + stopped;
      c.actions_per_start = static_cast<int>(targets);
      c.ends_per_action = static_cast<int>(ends);
      c.potential = starts * targets * ends;
      c.formula = times({starts, targets, ends});
      c.counted = "DribbleStartStates × Targets (a 5-region rod's KickStartStates) × (Success → Target, "
                  "NegativeLoose, PositiveLoose, a stall Stopped in one of the rod's " +
                  std::to_string(stopped) + " DribbleStartStates; the thesis's " + times({starts, targets, 1 + looses}) +
                  " counts the first three)";
    } else if (form_ == DribbleForm::Single) {
      const std::int64_t acts = kNumPassActions * targets, ends = 1 + looses + stopped;
      c.actions_per_start = static_cast<int>(acts);
      c.ends_per_action = static_cast<int>(ends);
      c.potential = starts * acts * ends;
      c.formula = times({starts, acts, ends});
      c.counted = "DribbleStartStates × (8 PassActions × a 5-region rod's " + std::to_string(targets) +
                  " KickStartStates) × (Success, NegativeLoose, PositiveLoose, the rod's " +
                  std::to_string(stopped) + " DribbleStartStates)";
    } else {
      std::int64_t lists = 0, ends_sum = 0;
      for_each_target_list(nominal, [&](std::span<const MdpState> list) {
        ++lists;
        ends_sum += static_cast<std::int64_t>(list.size()) + looses + stopped;
      });
      c.actions_per_start = static_cast<int>(kNumPassActions * lists);
      c.ends_per_action = 0;
      c.potential = starts * kNumPassActions * ends_sum;
      c.formula = times({starts, kNumPassActions, ends_sum});
      c.counted = "DribbleStartStates × 8 PassActions × Σ over a 5-region rod's " + std::to_string(lists) +
                  " target lists (|list| targets + NegativeLoose + PositiveLoose + the rod's " +
                  std::to_string(stopped) + " DribbleStartStates)";
    }
    for (MdpState s : module_start_states(m))
      for (int r = state_rows_[s.id]; r < state_rows_[s.id + 1]; ++r)
        c.applicable += static_cast<std::int64_t>(row_end_states(r).size());
  }
}

std::optional<MdpAction> MdpModel::action_from_name(std::string_view name) const {
  auto it = std::lower_bound(by_name_.begin(), by_name_.end(), name,
                             [](const std::pair<std::string_view, int>& e, std::string_view n) { return e.first < n; });
  if (it == by_name_.end() || it->first != name) return std::nullopt;
  return MdpAction{it->second};
}

std::span<const MdpState> MdpModel::dribble_targets(MdpAction a) const {
  const ActionInfo& ai = actions_[a.id];
  return std::span<const MdpState>(targets_).subspan(static_cast<std::size_t>(ai.first_target),
                                                      static_cast<std::size_t>(ai.num_targets));
}

std::span<const MdpAction> MdpModel::dribble_actions() const {
  return std::span<const MdpAction>(all_actions_).subspan(static_cast<std::size_t>(first_dribble_));
}

std::span<const MdpAction> MdpModel::actions(MdpState s) const {
  int first = state_rows_[s.id];
  return std::span<const MdpAction>(row_action_)
      .subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(state_rows_[s.id + 1] - first));
}

ActionMask MdpModel::mask(MdpState s) const {
  return ActionMask(std::span<const std::uint64_t>(masks_).subspan(static_cast<std::size_t>(s.id * mask_words_),
                                                                   static_cast<std::size_t>(mask_words_)),
                    num_actions());
}

std::optional<int> MdpModel::row(MdpState s, MdpAction a) const {
  if (!kicker::valid(s)) return std::nullopt;
  std::span<const MdpAction> acts = actions(s);
  auto it = std::lower_bound(acts.begin(), acts.end(), a);
  if (it == acts.end() || *it != a) return std::nullopt;
  return state_rows_[s.id] + static_cast<int>(it - acts.begin());
}

std::span<const MdpState> MdpModel::row_end_states(int r) const {
  return std::span<const MdpState>(end_state_)
      .subspan(static_cast<std::size_t>(row_ends_[r]), static_cast<std::size_t>(row_ends_[r + 1] - row_ends_[r]));
}

std::span<const MdpState> MdpModel::end_states(MdpState s, MdpAction a) const {
  std::optional<int> r = row(s, a);
  if (!r) return {};
  return row_end_states(*r);
}

bool MdpModel::possible(MdpState s, MdpAction a, MdpState next) const {
  std::span<const MdpState> ends = end_states(s, a);
  return std::binary_search(ends.begin(), ends.end(), next);
}

std::optional<MdpState> MdpModel::dribble_end(MdpState start, MdpAction a, DribbleOutcome o,
                                              std::optional<MdpState> reached) const {
  if (!row(start, a) || action_info(a).kind != ActionKind::Dribble) return std::nullopt;
  RodRole rod = *state_info(start).rod;
  std::span<const MdpState> targets = dribble_targets(a);
  switch (o) {
    case DribbleOutcome::Success:
      if (!reached) {
        if (targets.size() != 1) return std::nullopt;
        return targets[0];
      }
      if (std::find(targets.begin(), targets.end(), *reached) == targets.end()) return std::nullopt;
      return reached;
    case DribbleOutcome::NegativeLoose:
    case DribbleOutcome::PositiveLoose: return loose_state(rod, o);
    case DribbleOutcome::Stopped:
      if (!reached || !kicker::valid(*reached)) return std::nullopt;
      if (state_set(*reached) != StateSet::DribbleStart || state_info(*reached).rod != rod) return std::nullopt;
      return reached;
  }
  return std::nullopt;
}

std::int64_t MdpModel::total_potential() const {
  std::int64_t n = 0;
  for (const TransitionCount& c : counts_) n += c.potential;
  return n;
}

std::int64_t MdpModel::total_applicable() const {
  std::int64_t n = 0;
  for (const TransitionCount& c : counts_) n += c.applicable;
  return n;
}

}  // namespace kicker
