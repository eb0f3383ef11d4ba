#include "kicker/agents/adp/adp_config.h"

#include <string>

namespace kicker {

const char* weighting_name(Weighting w) { return w == Weighting::Blocked ? "blocked" : "dynamic"; }

std::optional<Weighting> weighting_from_name(std::string_view name) {
  if (name == "blocked") return Weighting::Blocked;
  if (name == "dynamic") return Weighting::Dynamic;
  return std::nullopt;
}

const char* untried_name(Untried u) { return u == Untried::Optimistic ? "optimistic" : "statistics"; }

std::optional<Untried> untried_from_name(std::string_view name) {
  if (name == "optimistic") return Untried::Optimistic;
  if (name == "statistics") return Untried::Statistics;
  return std::nullopt;
}

int AdpConfig::recent_capacity(Module m) const {
  switch (m) {
    case Module::Opponent: return dynamic.opponent_recent;
    case Module::KickImmediately:
    case Module::DribbleKick: return static_cast<int>(dynamic.kick_recent_mass.size());
    case Module::Dribble: return 0;
  }
  return 0;
}

AdpConfig AdpConfig::read(const JsonConfig::Node& n) {
  AdpConfig c;
  c.gamma = n.number("gamma", 0.0, 0.999999);
  if (!(c.gamma > 0)) n.fail("gamma", "must be in (0, 1)");
  JsonConfig::Node w = n.at("well_learned");
  for (int m = 0; m < kNumModules; ++m)
    c.well_learned[m] = w.integer(module_name(static_cast<Module>(m)), 0, 1000000);
  std::string weighting = n.string("weighting");
  std::optional<Weighting> parsed = weighting_from_name(weighting);
  if (!parsed) n.fail("weighting", "'" + weighting + "' is not blocked or dynamic");
  c.weighting = *parsed;
  // tables saved before the key existed were optimistic
  if (n.has("untried")) {
    std::string untried = n.string("untried");
    std::optional<Untried> u = untried_from_name(untried);
    if (!u) n.fail("untried", "'" + untried + "' is not optimistic or statistics");
    c.untried = *u;
  }
  JsonConfig::Node d = n.at("dynamic");
  c.dynamic.opponent_recent = d.integer("opponent_recent", 0, 1000);
  c.dynamic.opponent_recent_mass = d.number("opponent_recent_mass", 0, 1);
  c.dynamic.kick_recent_mass = d.numbers<3>("kick_recent_mass", 0, 1);
  if (c.dynamic.kick_recent_mass[0] + c.dynamic.kick_recent_mass[1] + c.dynamic.kick_recent_mass[2] > 1)
    d.fail("kick_recent_mass", "the three shares sum to more than 1");
  c.dynamic.curiosity_kicks = d.integer("curiosity_kicks", 1, kNumKickActions);
  JsonConfig::Node p = n.at("planner");
  std::string evaluation = p.string("evaluation");
  if (evaluation != "exact" && evaluation != "sweeps") p.fail("evaluation", "'" + evaluation + "' is not exact or sweeps");
  c.planner.exact_evaluation = evaluation == "exact";
  c.planner.tolerance = p.positive("tolerance");
  c.planner.max_sweeps = p.integer("max_sweeps", 1, 100000000);
  c.planner.max_iterations = p.integer("max_iterations", 1, 1000000);
  c.epsilon = n.number("epsilon", 0, 1);
  return c;
}

AdpConfig AdpConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  AdpConfig c = read(doc.root());
  doc.finish();
  return c;
}

nlohmann::json AdpConfig::to_json() const {
  nlohmann::json wl = nlohmann::json::object();
  for (int m = 0; m < kNumModules; ++m) wl[module_name(static_cast<Module>(m))] = well_learned[m];
  return {{"gamma", gamma},
          {"well_learned", wl},
          {"weighting", weighting_name(weighting)},
          {"untried", untried_name(untried)},
          {"dynamic",
           {{"opponent_recent", dynamic.opponent_recent},
            {"opponent_recent_mass", dynamic.opponent_recent_mass},
            {"kick_recent_mass", dynamic.kick_recent_mass},
            {"curiosity_kicks", dynamic.curiosity_kicks}}},
          {"planner",
           {{"evaluation", planner.exact_evaluation ? "exact" : "sweeps"},
            {"tolerance", planner.tolerance},
            {"max_sweeps", planner.max_sweeps},
            {"max_iterations", planner.max_iterations}}},
          {"epsilon", epsilon}};
}

}  // namespace kicker
