// PlannerConfig: configs/planner.json is valid, and a bad file is rejected
// with an error naming the file and the key.
#include "kicker/agents/planning/planner_config.h"

#include <gtest/gtest.h>

#include <fstream>

#include "kicker/env/world/json_config.h"

namespace kicker {
namespace {

std::string kConfigs = std::string(KICKER_SOURCE_DIR) + "/configs/";

TEST(PlannerConfig, TheShippedConfigLoads) {
  PlannerConfig c = PlannerConfig::load(kConfigs + "planner.json");
  EXPECT_GE(c.depth, 1);
  EXPECT_EQ(c.reactions.size(), 3u);
  EXPECT_EQ(c.leaf, LeafHeuristic::Hand);
  EXPECT_EQ(c.simulator.filename(), "mdp_env.json");
}

std::string with(const std::string& key, const std::string& value) {
  std::ifstream in(kConfigs + "planner.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j[key] = nlohmann::json::parse(value);
  return j.dump();
}

void expect_rejected(const std::string& text, const std::string& key) {
  try {
    JsonConfig doc = JsonConfig::parse(text, kConfigs + "planner.json");
    PlannerConfig::read(doc.root());
    doc.finish();
    FAIL() << "accepted " << key;
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("planner.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(PlannerConfig, RejectsBadValuesNamingTheKey) {
  expect_rejected(with("depth", "9"), "depth");
  expect_rejected(with("reactions", "\"hold,,clear\""), "reactions");
  expect_rejected(with("leaf", "\"oracle\""), "leaf");
  expect_rejected(with("leaf", "\"table\""), "table");
  expect_rejected(with("actions_per_layer", "[6, 2]"), "actions_per_layer");
  expect_rejected(with("model_error", "2.0"), "model_error");
  expect_rejected(with("horizon", "-1"), "horizon");
  expect_rejected(with("samples_per_layer", "[65, 1, 1, 1]"), "samples_per_layer");
  expect_rejected(with("samples_per_layer", "[1.5, 1, 1, 1]"), "samples_per_layer");
  expect_rejected(with("opponent_settle_cycles", "-1"), "opponent_settle_cycles");
}

}  // namespace
}  // namespace kicker
