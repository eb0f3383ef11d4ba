#include "kicker/agents/planning/planner_config.h"

#include <algorithm>
#include <array>
#include <string>

namespace kicker {

const char* leaf_heuristic_name(LeafHeuristic h) { return h == LeafHeuristic::Hand ? "hand" : "table"; }

namespace {
std::vector<int> layer_counts(const JsonConfig::Node& n, std::string_view key) {
  std::array<double, kMaxPlanningDepth> v = n.numbers<kMaxPlanningDepth>(key, 1, 1000);
  std::vector<int> out;
  for (double e : v) {
    if (e != static_cast<int>(e)) n.fail(key, "every entry must be an integer");
    out.push_back(static_cast<int>(e));
  }
  return out;
}
}  // namespace

PlannerConfig PlannerConfig::read(const JsonConfig::Node& n) {
  PlannerConfig c;
  c.depth = n.integer("depth", 1, kMaxPlanningDepth);
  c.actions_per_layer = layer_counts(n, "actions_per_layer");
  c.reactions_per_layer = layer_counts(n, "reactions_per_layer");
  c.samples_per_layer = layer_counts(n, "samples_per_layer");
  for (int k : c.samples_per_layer)
    if (k > kMaxPlanningSamples) n.fail("samples_per_layer", "at most " + std::to_string(kMaxPlanningSamples) + " playouts a pair");
  c.horizon = n.number("horizon", 0.02, 30.0);
  c.watch_cycles = n.integer("watch_cycles", 1, 100);
  c.settle_cycles = n.integer("settle_cycles", 1, 500);
  c.opponent_settle_cycles = n.integer("opponent_settle_cycles", 0, 500);
  c.reactions.clear();
  const std::string names = n.string("reactions");
  for (std::size_t i = 0; i <= names.size();) {
    std::size_t j = std::min(names.find(',', i), names.size());
    if (j == i) n.fail("reactions", "'" + names + "' has an empty name (a comma-separated list of opponent names)");
    c.reactions.push_back(names.substr(i, j - i));
    i = j + 1;
  }
  if (c.reactions.size() > static_cast<std::size_t>(kMaxPlanningReactions))
    n.fail("reactions", "at most " + std::to_string(kMaxPlanningReactions) + " hypotheses");
  c.prior_count = n.number("prior_count", 1e-6, 1e6);
  c.gamma = n.number("gamma", 0.0, 1.0);
  c.step_reward = n.number("step_reward", -1.0, 1.0);
  JsonConfig::Node h = n.at("hand");
  c.hand.ball_x = h.number("ball_x", 0.0, 1.0);
  c.hand.control = h.number("control", 0.0, 1.0);
  const std::string leaf = n.string("leaf");
  if (leaf == "hand") c.leaf = LeafHeuristic::Hand;
  else if (leaf == "table") c.leaf = LeafHeuristic::Table;
  else n.fail("leaf", "'" + leaf + "' is not hand or table");
  if (n.has("table")) {
    const std::string t = n.string("table");
    if (!t.empty()) c.table = n.file_path("table");
  }
  if (c.leaf == LeafHeuristic::Table && c.table.empty()) n.fail("table", "leaf 'table' needs a table file");
  c.simulator = n.file_path("simulator");
  c.deadline = n.number("deadline", 0.0, 10.0);
  c.threads = n.integer("threads", 1, 64);
  c.model_error = n.number("model_error", 0.0, 0.9);
  c.seed = n.uint64("seed");
  return c;
}

PlannerConfig PlannerConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  PlannerConfig c = read(doc.root());
  doc.finish();
  return c;
}

}  // namespace kicker
