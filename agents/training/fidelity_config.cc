#include "kicker/agents/training/fidelity_config.h"

#include "kicker/env/opponents/registry.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {

std::array<int, 2> counts(const JsonConfig::Node& n, const char* key) {
  std::array<double, 2> v = n.numbers<2>(key, 0.0, 1e6);
  for (double x : v)
    if (x != static_cast<double>(static_cast<int>(x))) n.fail(key, "counts must be whole numbers");
  if (v[0] + v[1] <= 0) n.fail(key, "needs at least one trial");
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

std::string opponent(const JsonConfig::Node& n) {
  std::string name = n.string("opponent");
  if (!is_scripted_opponent(name)) n.fail("opponent", "'" + name + "' is not clear, centered, blocked or dynamic");
  return name;
}

FidelityConfig::Thesis thesis(const JsonConfig::Node& n) {
  return {n.positive("seconds"), n.positive("kicks")};
}

}  // namespace

FidelityConfig FidelityConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  FidelityConfig c;
  c.file = file;

  JsonConfig::Node g = root.at("action_games");
  JsonConfig::Node tol = g.at("tolerance");
  c.defender_tolerance = tol.number("defender", 0.0, 1.0);
  c.other_rods_tolerance = tol.number("other_rods", 0.0, 1.0);
  JsonConfig::Node lf = g.at("lockfast");
  c.lockfast_slow_below = lf.positive("slow_below");
  c.lockfast_slow_min = lf.number("slow_min", 0.0, 1.0);
  c.lockfast_slow_thesis = lf.number("slow_thesis", 0.0, 1.0);
  c.lockfast_fast_above = lf.positive("fast_above");
  if (c.lockfast_fast_above <= c.lockfast_slow_below) lf.fail("fast_above", "must be above slow_below");
  c.lockfast_fast_max = lf.number("fast_max", 0.0, 1.0);
  JsonConfig::Node p = g.at("pass_thesis");
  c.passparallel_thesis = p.number("passparallel", 0.0, 1.0);
  c.passshortback_thesis = p.number("passshortback", 0.0, 1.0);
  c.passlongback_thesis = p.number("passlongback", 0.0, 1.0);
  c.touch_thesis = counts(g, "touch_thesis");
  c.lockslow_thesis = counts(g, "lockslow_thesis");
  c.aimed_kick_min = g.number("aimed_kick_min", 0.0, 1.0);
  c.trials = g.integer("trials", 1, 1000000);
  if (g.has("ruled_out")) {
    JsonConfig::Node ro = g.at("ruled_out");
    for (const char* game : {"passparallel", "passshortback", "passlongback"}) {
      if (!ro.has(game)) continue;
      JsonConfig::Node by_rod = ro.at(game);
      if (by_rod.has("defender"))
        by_rod.fail("defender", "the defender's figures are the thesis's: its targets cannot be ruled out");
      for (const char* rod : {"goalkeeper", "midfield", "attacker"}) {
        if (!by_rod.has(rod)) continue;
        std::string reason = by_rod.string(rod);
        if (reason.empty()) by_rod.fail(rod, "needs the reason (measured, in docs/fidelity.md)");
        c.ruled_out[std::string(game) + "/" + rod] = reason;
      }
    }
  }

  JsonConfig::Node h = root.at("ball_height");
  c.height_opponent = opponent(h);
  c.height_envs = h.integer("envs", 1, 64);
  c.height_minutes = h.number("minutes", 1.0, 1e5);
  JsonConfig::Node low = h.at("low");
  c.low_height = low.positive("height");
  c.low_max_fraction = low.number("max_fraction", 0.0, 1.0);
  JsonConfig::Node fl = h.at("flights");
  c.flight_height = fl.positive("height");
  c.flights_max_per_minute = fl.number("max_per_minute", 0.0, 1e6);
  JsonConfig::Node hi = h.at("high_or_out");
  c.high_height = hi.positive("height");
  c.high_or_out_max_per_hour = hi.number("max_per_hour", 0.0, 1e6);
  c.max_overruled_share = h.number("max_overruled_share", 0.0, 1.0);

  JsonConfig::Node t = root.at("table_7_3");
  c.table73_opponent = opponent(t);
  std::string serve = t.string("serve");
  std::optional<ServeMode> mode = serve_mode_from_name(serve);
  if (!mode) t.fail("serve", "'" + serve + "' is not throw_in, pass_to_attacker or pass_from_defender");
  c.table73_serve = *mode;
  c.table73_combined_table = t.string("combined_table");
  c.table73_single_table = t.string("single_table");
  const std::string actions = t.string("actions");
  if (actions != "small_game" && actions != "all") t.fail("actions", "'" + actions + "' is not small_game or all");
  c.table73_small_game = actions == "small_game";
  c.goals = t.integer("goals", 1, 1000);
  c.max_sim_seconds = t.positive("max_sim_seconds");
  c.factor = t.number("factor", 1.0, 1e3);
  JsonConfig::Node th = t.at("thesis");
  c.decision_tree = thesis(th.at("decision_tree"));
  c.clear_model = thesis(th.at("clear_model"));
  c.combined_dribble = thesis(th.at("combined_dribble"));
  c.single_dribble = thesis(th.at("single_dribble"));
  doc.finish();
  return c;
}

}  // namespace kicker
