#include "kicker/agents/training/play_stats.h"

#include <algorithm>
#include <stdexcept>

namespace kicker {

void PlayStats::add_step(const MdpStepResult& r) {
  ++decisions;
  for (const Transition& t : r.info.transitions) {
    ++transitions[static_cast<int>(t.module)];
    if (t.credited)
      ++credited;
    else
      ++visits[t.next.id];
  }
}

void PlayStats::add_episode(const MdpInfo& info, bool truncated_episode) {
  ++games;
  goals_for += info.goals_for;
  goals_against += info.goals_against;
  goals_overruled += info.goals_overruled;
  truncated += truncated_episode;
  sim_seconds += info.sim_seconds;
  dead_seconds += info.dead_seconds;
  kicks += info.kicks;
  possession_lost += info.possession_lost;
  possession_won += info.possession_won;
  longest_possession = std::max(longest_possession, info.longest_possession);
}

void PlayStats::merge(const PlayStats& o) {
  games += o.games;
  goals_for += o.goals_for;
  goals_against += o.goals_against;
  goals_overruled += o.goals_overruled;
  truncated += o.truncated;
  decisions += o.decisions;
  kicks += o.kicks;
  sim_seconds += o.sim_seconds;
  dead_seconds += o.dead_seconds;
  possession_lost += o.possession_lost;
  possession_won += o.possession_won;
  longest_possession = std::max(longest_possession, o.longest_possession);
  credited += o.credited;
  for (int m = 0; m < kNumModules; ++m) transitions[m] += o.transitions[m];
  for (int s = 0; s < kNumMdpStates; ++s) visits[s] += o.visits[s];
}

std::int64_t PlayStats::total_transitions() const {
  std::int64_t n = 0;
  for (std::int64_t t : transitions) n += t;
  return n;
}

double PlayStats::seconds_to_score_10() const {
  return goals_for > 0 ? live_seconds() * 10.0 / static_cast<double>(goals_for) : 0;
}
double PlayStats::kicks_to_score_10() const {
  return goals_for > 0 ? static_cast<double>(kicks) * 10.0 / static_cast<double>(goals_for) : 0;
}

nlohmann::json PlayStats::to_json() const {
  nlohmann::json j = {{"games", games},
                      {"goals_for", goals_for},
                      {"goals_against", goals_against},
                      {"goals_overruled", goals_overruled},
                      {"truncated", truncated},
                      {"decisions", decisions},
                      {"kicks", kicks},
                      {"sim_seconds", sim_seconds},
                      {"dead_seconds", dead_seconds},
                      {"sim_hours", hours()},
                      {"goals_for_per_hour", goals_for_per_hour()},
                      {"goals_against_per_hour", goals_against_per_hour()},
                      {"seconds_to_score_10", seconds_to_score_10()},
                      {"kicks_to_score_10", kicks_to_score_10()},
                      {"credited_transitions", credited},
                      {"possession_lost", possession_lost},
                      {"possession_won", possession_won},
                      {"longest_possession_seconds", longest_possession}};
  for (int m = 0; m < kNumModules; ++m) j["transitions"][module_name(static_cast<Module>(m))] = transitions[m];
  int covered = 0;
  for (std::int64_t v : visits) covered += v > 0;
  j["states_visited"] = covered;
  return j;
}

std::map<std::string, std::string> PlayStats::to_info(const std::string& prefix) const {
  auto exact = [](double x) {  // round-trips bit for bit
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return std::string(buf);
  };
  const std::string sec = exact(sim_seconds), dead = exact(dead_seconds);
  std::map<std::string, std::string> m = {
      {prefix + "games", std::to_string(games)},         {prefix + "goals_for", std::to_string(goals_for)},
      {prefix + "goals_against", std::to_string(goals_against)}, {prefix + "truncated", std::to_string(truncated)},
      {prefix + "decisions", std::to_string(decisions)}, {prefix + "kicks", std::to_string(kicks)},
      {prefix + "sim_seconds", sec},                     {prefix + "credited", std::to_string(credited)},
      {prefix + "goals_overruled", std::to_string(goals_overruled)}, {prefix + "dead_seconds", dead},
      {prefix + "possession_lost", std::to_string(possession_lost)},
      {prefix + "possession_won", std::to_string(possession_won)},
      {prefix + "longest_possession", exact(longest_possession)}};
  for (int i = 0; i < kNumModules; ++i)
    m[prefix + "transitions." + module_name(static_cast<Module>(i))] = std::to_string(transitions[i]);
  return m;
}

PlayStats PlayStats::from_info(const std::map<std::string, std::string>& info, const std::string& prefix) {
  auto get = [&](const std::string& key) -> const std::string& {
    auto it = info.find(prefix + key);
    if (it == info.end()) throw std::invalid_argument("the table's [info] has no '" + prefix + key + "'");
    return it->second;
  };
  PlayStats s;
  s.games = std::stoll(get("games"));
  s.goals_for = std::stoll(get("goals_for"));
  s.goals_against = std::stoll(get("goals_against"));
  s.truncated = std::stoll(get("truncated"));
  s.decisions = std::stoll(get("decisions"));
  s.kicks = std::stoll(get("kicks"));
  s.sim_seconds = std::stod(get("sim_seconds"));
  s.credited = std::stoll(get("credited"));
  // tables written before the referee confirmed goals have no count
  if (auto it = info.find(prefix + "goals_overruled"); it != info.end()) s.goals_overruled = std::stoll(it->second);
  // nor a dead balls' time before it was counted
  if (auto it = info.find(prefix + "dead_seconds"); it != info.end()) s.dead_seconds = std::stod(it->second);
  // nor the time-of-possession rule's counts before the referee enforced it
  if (auto it = info.find(prefix + "possession_lost"); it != info.end()) s.possession_lost = std::stoll(it->second);
  if (auto it = info.find(prefix + "possession_won"); it != info.end()) s.possession_won = std::stoll(it->second);
  if (auto it = info.find(prefix + "longest_possession"); it != info.end()) s.longest_possession = std::stod(it->second);
  for (int i = 0; i < kNumModules; ++i)
    s.transitions[i] = std::stoll(get(std::string("transitions.") + module_name(static_cast<Module>(i))));
  return s;
}

}  // namespace kicker
