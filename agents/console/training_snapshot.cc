#include "kicker/agents/console/training_snapshot.h"

#include <cstring>
#include <string>

namespace kicker {

nlohmann::json to_json(const TrainingSnapshot& t) {
  nlohmann::json j = {{"active", t.active}};
  if (!t.active) return j;
  const double rate = t.wall_seconds > 0 ? t.sim_seconds / t.wall_seconds : 0;  // simulated s per s
  j["phase"] = std::string(t.phase, strnlen(t.phase, sizeof t.phase));
  j["transitions"] = t.transitions;
  j["sim_hours"] = t.sim_seconds / 3600;
  j["target_hours"] = t.target_seconds / 3600;
  j["wall_seconds"] = t.wall_seconds;
  j["goals"] = {t.goals_for, t.goals_against};
  j["games"] = t.games;
  j["rate"] = rate;
  // the time left at the rate so far, by simulated time or by transitions
  nlohmann::json eta = nullptr;
  if (t.target_seconds > 0 && rate > 0) eta = (t.target_seconds - t.sim_seconds) / rate;
  else if (t.target_transitions > 0 && t.transitions > 0 && t.wall_seconds > 0)
    eta = static_cast<double>(t.target_transitions - t.transitions) * t.wall_seconds / static_cast<double>(t.transitions);
  j["eta_seconds"] = eta;
  j["target_transitions"] = t.target_transitions;
  nlohmann::json m = nlohmann::json::object();
  for (int i = 0; i < kNumModules; ++i) m[module_name(static_cast<Module>(i))] = t.well_learned[static_cast<std::size_t>(i)];
  j["well_learned"] = std::move(m);
  return j;
}

}  // namespace kicker
