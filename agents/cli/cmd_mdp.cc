// kicker mdp describe: the MDP of thesis chapter 5 as this code builds it —
// every state set with its members (id and name), every action, the four
// modules' start, action and end sets, the Loose mapping of a dribble, and
// the transition counts of each module, as text or one JSON object.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/mdp/mdp_model.h"

namespace kicker::cli {
namespace {

constexpr Module kModules[] = {Module::Opponent, Module::KickImmediately, Module::DribbleKick, Module::Dribble};
constexpr RodRole kRods[] = {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield, RodRole::Attacker};

const char* kStateNote =
    "the thesis (§5.1) says 146 states, but its own set sizes 90 + 36 + 18 + 3 + 2 sum to 149; "
    "SPEC §5's convention is used: every set at the size the thesis gives it";
const char* kConvention =
    "potential: the thesis's convention (Fig. 5.10, Table 7.2), start states × actions per start × end states, "
    "every rod counted as a 5-region rod and all 8 PassActions in every DribbleStart state; "
    "applicable: the exact (s, a, s') triples of this model (the goalkeeper's 3 regions, the PassAction rule)";
const char* kPassRule =
    "PassLongBack, PassShortBack, PassParallel (Left/Right) apply in the lock-band states (NegativeLock, "
    "PositiveLock, NegativeLockStill, PositiveLockStill); TouchLeft/TouchRight only in KickableStill";
const char* kTargetListRule =
    "a target list is a run of 1..n adjacent regions of one rod at one speed (all Still or all LowSpeed): "
    "30 lists per 5-region rod, 12 for the goalkeeper, 102 in all, × 8 PassActions";

template <class Range, class Name>
std::vector<std::string> names_of(const Range& r, Name name) {
  std::vector<std::string> v;
  for (const auto& x : r) v.emplace_back(name(x));
  return v;
}

// "a, b, c" wrapped at `width` columns after `used` columns of the first
// line; continuation lines indented by `indent`
std::string wrapped(const std::vector<std::string>& items, std::size_t used, std::size_t indent,
                    std::size_t width = 100) {
  std::string out, line;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string item = items[i] + (i + 1 < items.size() ? "," : "");
    if (!line.empty() && used + line.size() + 1 + item.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
      used = indent;
    }
    line += (line.empty() ? "" : " ") + item;
  }
  return out + line;
}

std::string set_label(std::optional<StateSet> set, std::size_t size) {
  return (set ? std::string(state_set_name(*set)) + " " : std::string()) + "(" + std::to_string(size) + ")";
}

nlohmann::json describe_json(const MdpModel& m) {
  using nlohmann::json;
  auto state_names = [](std::span<const MdpState> states) {
    return names_of(states, [](MdpState s) { return std::string(state_name(s)); });
  };
  json j;
  j["dribble_form"] = dribble_form_name(m.form());
  j["num_states"] = m.num_states();
  j["thesis_num_states"] = kThesisNumMdpStates;
  j["state_count_note"] = kStateNote;

  json sets = json::array();
  for (int k = 0; k < kNumStateSets; ++k) {
    auto set = static_cast<StateSet>(k);
    json members = json::array();
    for (MdpState s : states_of(set)) members.push_back({{"id", s.id}, {"name", state_name(s)}});
    sets.push_back({{"name", state_set_name(set)}, {"size", states_of(set).size()}, {"states", members}});
  }
  j["sets"] = sets;

  json actions = json::array();
  for (MdpAction a : m.all_actions()) {
    const ActionInfo& ai = m.action_info(a);
    json e = {{"id", a.id}, {"name", m.action_name(a)}, {"kind", action_kind_name(ai.kind)}};
    if (ai.kind == ActionKind::Dribble) {
      if (ai.basic) e["pass"] = basic_action_name(*ai.basic);
      e["rod"] = rod_role_name(*ai.rod);
      e["targets"] = state_names(m.dribble_targets(a));
    }
    actions.push_back(e);
  }
  j["num_actions"] = m.num_actions();
  j["actions"] = actions;
  j["pass_rule"] = kPassRule;
  if (m.form() == DribbleForm::TargetList) j["target_list_rule"] = kTargetListRule;

  json loose = json::array();
  for (RodRole rod : kRods)
    loose.push_back({{"rod", rod_role_name(rod)},
                     {"NegativeLoose", state_name(loose_state(rod, DribbleOutcome::NegativeLoose))},
                     {"PositiveLoose", state_name(loose_state(rod, DribbleOutcome::PositiveLoose))}});
  j["dribble_loose_states"] = loose;

  json modules = json::array();
  for (Module mod : kModules) {
    const TransitionCount& t = m.transition_count(mod);
    std::optional<StateSet> end_set = m.module_end_set(mod);
    modules.push_back(
        {{"name", module_name(mod)},
         {"start", {{"set", state_set_name(module_start_set(mod))},
                    {"size", m.module_start_states(mod).size()},
                    {"states", state_names(m.module_start_states(mod))}}},
         {"actions", {{"size", m.module_actions(mod).size()},
                      {"names", names_of(m.module_actions(mod), [&](MdpAction a) { return std::string(m.action_name(a)); })}}},
         {"end", {{"set", end_set ? json(state_set_name(*end_set)) : json(nullptr)},
                  {"size", m.module_end_states(mod).size()},
                  {"states", state_names(m.module_end_states(mod))}}},
         {"transitions", {{"potential", t.potential},
                          {"applicable", t.applicable},
                          {"formula", t.formula},
                          {"counted", t.counted}}}});
  }
  j["modules"] = modules;

  std::optional<std::int64_t> thesis = thesis_total_transitions(m.form());
  j["transitions"] = {{"potential_total", m.total_potential()},
                      {"applicable_total", m.total_applicable()},
                      {"thesis_total", thesis ? json(*thesis) : json(nullptr)},
                      {"thesis_kick_end_states", kThesisNumKickEndStates},
                      {"convention", kConvention}};
  return j;
}

void describe_text(const MdpModel& m, std::ostream& out) {
  out << "StarKick MDP (thesis chapter 5), dribble form: " << dribble_form_name(m.form()) << "\n\n";
  out << "states: " << m.num_states() << "\n  " << kStateNote << "\n\n";
  for (int k = 0; k < kNumStateSets; ++k) {
    auto set = static_cast<StateSet>(k);
    out << state_set_name(set) << " (" << states_of(set).size() << ")";
    if (set == StateSet::KickEnd)
      out << " = KickImmediatelyStartStates ∪ DribbleStartStates ∪ OpponentStartStates ∪ GoalStates";
    out << "\n";
    for (MdpState s : states_of(set)) out << "  " << std::setw(4) << s.id << "  " << state_name(s) << "\n";
    out << "\n";
  }

  out << "actions: " << m.num_actions() << " (" << kNumBasicActions << " basic, " << m.dribble_actions().size()
      << " dribble actions of the " << dribble_form_name(m.form()) << " form)\n";
  for (MdpAction a : m.all_actions())
    out << "  " << std::setw(4) << a.id << "  " << std::left << std::setw(10)
        << action_kind_name(m.action_info(a).kind) << std::right << "  " << m.action_name(a) << "\n";
  out << "  pass rule: " << kPassRule << "\n";
  if (m.form() == DribbleForm::TargetList) out << "  target lists: " << kTargetListRule << "\n";
  out << "\n";

  out << "dribble Loose outcomes (rod: NegativeLoose, PositiveLoose)\n";
  for (RodRole rod : kRods)
    out << "  " << std::left << std::setw(12) << rod_role_name(rod) << std::right
        << state_name(loose_state(rod, DribbleOutcome::NegativeLoose)) << ", "
        << state_name(loose_state(rod, DribbleOutcome::PositiveLoose)) << "\n";
  out << "\n";

  auto state_names = [](std::span<const MdpState> states) {
    return names_of(states, [](MdpState s) { return std::string(state_name(s)); });
  };
  // a module's state set: a named set is listed above; others member by member
  auto module_states = [&](const char* label, std::optional<StateSet> set, std::span<const MdpState> states) {
    std::string head = std::string("    ") + label + set_label(set, states.size());
    if (set) return head + ", listed above\n";
    head += ": ";
    return head + wrapped(state_names(states), head.size(), 13) + "\n";
  };
  out << "modules\n";
  for (Module mod : kModules) {
    out << "  " << module_name(mod) << "\n";
    out << module_states("start    ", module_start_set(mod), m.module_start_states(mod));
    std::string head = "    actions  (" + std::to_string(m.module_actions(mod).size()) + "): ";
    out << head
        << wrapped(names_of(m.module_actions(mod), [&](MdpAction a) { return std::string(m.action_name(a)); }),
                   head.size(), 13)
        << "\n";
    out << module_states("end      ", m.module_end_set(mod), m.module_end_states(mod));
  }
  out << "\n";

  out << "transitions\n  " << kConvention << "\n";
  out << "  " << std::left << std::setw(17) << "module" << std::right << std::setw(10) << "potential"
      << std::setw(12) << "applicable" << "  counted as\n";
  for (Module mod : kModules) {
    const TransitionCount& t = m.transition_count(mod);
    out << "  " << std::left << std::setw(17) << module_name(mod) << std::right << std::setw(10) << t.potential
        << std::setw(12) << t.applicable << "  " << t.formula << ": " << t.counted << "\n";
  }
  out << "  " << std::left << std::setw(17) << "total" << std::right << std::setw(10) << m.total_potential()
      << std::setw(12) << m.total_applicable();
  if (std::optional<std::int64_t> thesis = thesis_total_transitions(m.form()))
    out << "  thesis Fig. 5.10: " << *thesis << " (its own sets give " << m.total_potential() << "; it counted "
        << kThesisNumKickEndStates << " KickEndStates, not " << kNumKickEndStates << ")";
  out << "\n";
}

}  // namespace

int cmd_mdp(int argc, char** argv) {
  CliArgs args("mdp describe",
               "Describe the MDP of thesis chapter 5 as built here: every state set with its members (id and\n"
               "name), every action, the four modules (Opponent, KickImmediately, DribbleKick, Dribble) with\n"
               "their start, action and end sets, and the potential transition counts of each module.\n"
               "`describe` is the only subcommand.",
               {{"dribble", "combined|single|targetlist", "form of the DribbleActions (thesis §5.1.2)", "combined"},
                {"json", "", "print one JSON object instead of text", ""}});
  if (argc < 1) throw UsageError("kicker mdp: missing subcommand; usage: kicker mdp describe [options] (see --help)");
  std::string sub = argv[0];
  if (sub == "--help" || sub == "-h") {
    std::cout << args.help();
    return 0;
  }
  if (sub != "describe")
    throw UsageError("kicker mdp: unknown subcommand '" + sub + "'; usage: kicker mdp describe [options]");
  if (!args.parse(argc - 1, argv + 1)) {
    std::cout << args.help();
    return 0;
  }
  std::string form_name = args.str("dribble");
  std::optional<DribbleForm> form = dribble_form_from_name(form_name);
  if (!form)
    throw UsageError("kicker mdp describe: --dribble must be combined, single or targetlist, got '" + form_name + "'");

  MdpModel model(*form);
  if (args.flag("json"))
    std::cout << describe_json(model).dump(2) << "\n";
  else
    describe_text(model, std::cout);
  return 0;
}

}  // namespace kicker::cli
