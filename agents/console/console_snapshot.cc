#include "kicker/agents/console/console_snapshot.h"

#include <cstring>
#include <string>

#include "kicker/env/games/action_games.h"
#include "kicker/env/opponents/registry.h"
#include "kicker/hardware/runner/safety_supervisor.h"

namespace kicker {

namespace {
nlohmann::json state_json(int id) {
  if (id < 0 || id >= kNumMdpStates) return nullptr;
  return std::string(state_name(MdpState{id}));
}
nlohmann::json action_json(int id, const MdpModel& model) {
  if (id < 0 || id >= model.num_actions()) return nullptr;
  return std::string(model.action_name(MdpAction{id}));
}
nlohmann::json rods_json(const RodStates& rods) {
  nlohmann::json j = nlohmann::json::array();
  for (const RodState& r : rods) j.push_back({r.slide, r.angle});
  return j;
}
nlohmann::json event_json(const ConsoleEvent& e, const MdpModel& model) {
  nlohmann::json j = {{"t", e.time}};
  switch (e.kind) {
    case ConsoleEvent::Kind::Goal:
      j["type"] = "goal";
      j["for"] = e.a == 1 ? "robot" : "opponent";
      break;
    case ConsoleEvent::Kind::Safety:
      j["type"] = "safety";
      j["from"] = safety_state_name(static_cast<SafetyState>(e.a));
      j["to"] = safety_state_name(static_cast<SafetyState>(e.b));
      j["cause"] = safety_cause_name(static_cast<SafetyCause>(e.c));
      break;
    case ConsoleEvent::Kind::Decision:
      j["type"] = "decision";
      j["state"] = state_json(e.a);
      j["action"] = action_json(e.b, model);
      break;
    case ConsoleEvent::Kind::Control:
      j["type"] = "control";
      break;
  }
  return j;
}
}  // namespace

nlohmann::json to_json(const ConsoleSnapshot& s, const MdpModel& model) {
  nlohmann::json j = {{"cycle", s.cycle},
                      {"t", s.time},
                      {"playing", s.playing},
                      {"paused", s.paused},
                      {"ball", s.ball_seen ? nlohmann::json{s.ball_x, s.ball_y} : nlohmann::json(nullptr)},
                      {"rods", rods_json(s.rods)},
                      {"mode", std::string(s.mode, strnlen(s.mode, sizeof s.mode))},
                      {"decision",
                       {{"state", state_json(s.decision_state)},
                        {"action", action_json(s.decision_action, model)},
                        {"module", s.decision_module >= 0 && s.decision_module < kNumModules
                                       ? nlohmann::json(module_name(static_cast<Module>(s.decision_module)))
                                       : nlohmann::json(nullptr)},
                        {"t", s.decision_time}}},
                      {"counts",
                       {{"decisions", s.decisions},
                        {"transitions", s.transitions},
                        {"kicks", s.kicks},
                        {"safety_events", s.safety_events}}},
                      {"goals", {s.goals_for, s.goals_against}},
                      {"safety",
                       {{"state", safety_state_name(static_cast<SafetyState>(s.safety_state))},
                        {"cause", safety_cause_name(static_cast<SafetyCause>(s.safety_cause))}}}};
  if (s.has_truth) {
    j["true_ball"] = {s.true_ball_x, s.true_ball_y};
    j["opponent_rods"] = rods_json(s.opponent_rods);
  }
  if (s.referee_for >= 0) j["referee"] = {s.referee_for, s.referee_against};
  if (s.dribble >= 0 && s.dribble < kNumDribbleForms) j["dribble"] = dribble_form_name(static_cast<DribbleForm>(s.dribble));
  if (s.game.kind >= 0 && s.game.kind < kGameKinds && s.game.rod >= 0 && s.game.rod < kRodsPerTeam) {
    const ConsoleGame& g = s.game;
    nlohmann::json outcomes = nlohmann::json::object();
    for (int i = 0; i < g.outcomes && i < ConsoleGame::kMaxOutcomes; ++i) {
      const auto& n = g.name[static_cast<std::size_t>(i)];
      outcomes[std::string(n.data(), strnlen(n.data(), n.size()))] = g.count[static_cast<std::size_t>(i)];
    }
    j["game"] = {{"game", game_name(static_cast<GameKind>(g.kind))},
                 {"rod", rod_role_name(static_cast<RodRole>(g.rod))},
                 {"active", g.active},
                 {"asked", g.asked},
                 {"done", g.done},
                 {"trials", g.trials},
                 {"successes", g.successes},
                 {"not_started", g.not_started},
                 {"outcomes", std::move(outcomes)}};
  }
  const auto& names = opponent_names();
  if (s.opponent >= 0 && s.opponent < static_cast<int>(names.size())) j["opponent"] = names[static_cast<std::size_t>(s.opponent)];
  nlohmann::json events = nlohmann::json::array();
  const std::int64_t first = s.event_total > kConsoleEvents ? s.event_total - kConsoleEvents : 0;
  for (std::int64_t i = first; i < s.event_total; ++i)
    events.push_back(event_json(s.events[static_cast<std::size_t>(i % kConsoleEvents)], model));
  j["events"] = std::move(events);
  j["event_total"] = s.event_total;
  return j;
}

nlohmann::json to_json(const PolicySnapshot& p, const MdpModel& model) {
  nlohmann::json j = {{"cycle", p.cycle}, {"has_table", p.has_table}};
  if (!p.has_table) return j;
  nlohmann::json utility = nlohmann::json::array(), action = nlohmann::json::array();
  for (int s = 0; s < kNumMdpStates; ++s) {
    utility.push_back(p.utility[static_cast<std::size_t>(s)]);
    action.push_back(action_json(p.action[static_cast<std::size_t>(s)], model));
  }
  j["utility"] = std::move(utility);
  j["action"] = std::move(action);
  nlohmann::json modules = nlohmann::json::object();
  for (int m = 0; m < kNumModules; ++m)
    modules[module_name(static_cast<Module>(m))] = {{"transitions", p.module_transitions[static_cast<std::size_t>(m)]},
                                                     {"well_learned", p.well_learned[static_cast<std::size_t>(m)]}};
  j["modules"] = std::move(modules);
  return j;
}

nlohmann::json to_json(const StateInspection& s, const MdpModel& model) {
  nlohmann::json j = {{"state", state_json(s.state)}};
  if (!s.has_table) {
    j["actions"] = nlohmann::json::array();
    j["note"] = "no learned table here (a baseline plays)";
    return j;
  }
  j["utility"] = s.utility;
  j["policy"] = action_json(s.policy, model);
  j["truncated"] = s.truncated;
  nlohmann::json actions = nlohmann::json::array();
  for (int i = 0; i < s.rows; ++i) {
    const StateInspection::Row& r = s.row[static_cast<std::size_t>(i)];
    nlohmann::json next = nlohmann::json::array();
    for (int k = 0; k < r.ends; ++k) {
      const std::int64_t n = r.count[static_cast<std::size_t>(k)];
      next.push_back({{"state", state_json(r.next[static_cast<std::size_t>(k)])},
                      {"count", n},
                      {"p", r.total > 0 ? static_cast<double>(n) / static_cast<double>(r.total) : 0.0}});
    }
    actions.push_back({{"action", action_json(r.action, model)},
                       {"q", r.q},
                       {"count", r.total},
                       {"allowed", r.allowed},
                       {"well_learned", r.well_learned},
                       {"next", std::move(next)}});
  }
  j["actions"] = std::move(actions);
  return j;
}

}  // namespace kicker
