// Opponent profiles (configs/opponents/*.json) and the registry: every key
// validated, errors naming the file and the key; the players Dynamic draws.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include "opponent_test_util.h"

namespace kicker {
namespace {
using namespace test;

const char* kGood = R"({
  "reaction_delay_cycles": 5,
  "position_error": 0.004,
  "position_error_time": 0.2,
  "shot": { "speed": 100.0, "torque": 3.0, "accuracy": 0.9, "habit": "forward" },
  "pass": { "speed": 12.0, "torque": 0.6 },
  "aggressiveness": 0.8,
  "hold_time": 0.3,
  "clear_time": 1.0,
  "memory": { "repeats": 4, "lateral_threshold": 0.03, "track_distance": 0.03 },
  "skills": { "reaction_delay_cycles": [3, 12], "position_error": [0.002, 0.008],
              "shot_speed": [40.0, 100.0], "accuracy": [0.6, 1.0] }
})";

// the good profile with one piece of text replaced, written to a file
std::filesystem::path profile_with(const std::string& from, const std::string& to) {
  std::string text = kGood;
  if (!from.empty()) {
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  static int n = 0;
  auto file = std::filesystem::temp_directory_path() /
              ("kicker_opponent_profile_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".json");
  std::ofstream(file) << text;
  return file;
}

std::string load_error(const std::filesystem::path& file) {
  try {
    OpponentProfile::load(file);
  } catch (const ConfigError& e) {
    std::filesystem::remove(file);
    return e.what();
  }
  std::filesystem::remove(file);
  return "";
}

TEST(OpponentProfile, TheShippedProfilesLoad) {
  for (const char* name : {"clear", "centered", "blocked", "dynamic"}) {
    OpponentProfile p = OpponentProfile::load(opponent_profile_path(name, config_dir()));
    EXPECT_EQ(p.file, opponent_profile_path(name, config_dir()));
    EXPECT_GE(p.skills.reaction_delay_cycles, 0) << name;
  }
  OpponentProfile d = OpponentProfile::load(opponent_profile_path("dynamic", config_dir()));
  ASSERT_TRUE(d.memory && d.skill_ranges);
  EXPECT_EQ(d.memory->repeats, 4);
  OpponentProfile b = OpponentProfile::load(opponent_profile_path("blocked", config_dir()));
  EXPECT_FALSE(b.memory);
  EXPECT_EQ(b.shot.habit, ShotHabit::Forward);
  // Centered's pass is slower than Blocked's shot
  OpponentProfile c = OpponentProfile::load(opponent_profile_path("centered", config_dir()));
  EXPECT_LT(c.pass.speed, b.skills.shot_speed);
}

TEST(OpponentProfile, AGoodProfileReadsEveryValue) {
  auto file = profile_with("", "");
  OpponentProfile p = OpponentProfile::load(file);
  std::filesystem::remove(file);
  EXPECT_EQ(p.skills.reaction_delay_cycles, 5);
  EXPECT_DOUBLE_EQ(p.skills.position_error, 0.004);
  EXPECT_DOUBLE_EQ(p.skills.error_time, 0.2);
  EXPECT_DOUBLE_EQ(p.skills.shot_speed, 100.0);
  EXPECT_DOUBLE_EQ(p.shot.torque, 3.0);
  EXPECT_DOUBLE_EQ(p.skills.accuracy, 0.9);
  EXPECT_DOUBLE_EQ(p.pass.speed, 12.0);
  EXPECT_DOUBLE_EQ(p.aggressiveness, 0.8);
  EXPECT_DOUBLE_EQ(p.hold_time, 0.3);
  EXPECT_DOUBLE_EQ(p.clear_time, 1.0);
  ASSERT_TRUE(p.skill_ranges);
  EXPECT_EQ(p.skill_ranges->reaction_delay_cycles[1], 12);
  EXPECT_DOUBLE_EQ(p.skill_ranges->accuracy.lo, 0.6);
}

struct BadCase {
  const char* from;
  const char* to;
  const char* key;   // the key the message must name
  const char* what;  // and this
};

TEST(OpponentProfile, ABadKeyOrValueIsNamedWithItsFile) {
  const BadCase cases[] = {
      {"\"aggressiveness\": 0.8", "\"agressiveness\": 0.8", "'aggressiveness'", "missing"},
      {"\"aggressiveness\": 0.8", "\"aggressiveness\": 1.5", "'aggressiveness'", "out of range"},
      {"\"reaction_delay_cycles\": 5", "\"reaction_delay_cycles\": 5.5", "'reaction_delay_cycles'", "integer"},
      {"\"reaction_delay_cycles\": 5", "\"reaction_delay_cycles\": 99", "'reaction_delay_cycles'", "out of range"},
      {"\"position_error\": 0.004", "\"position_error\": -0.001", "'position_error'", "out of range"},
      {"\"habit\": \"forward\"", "\"habit\": \"sideways\"", "'shot.habit'", "unknown habit"},
      {"\"torque\": 3.0", "\"torque\": \"strong\"", "'shot.torque'", "expected a number"},
      {"\"hold_time\": 0.3,", "", "'hold_time'", "missing"},
      {"\"repeats\": 4", "\"repeats\": 0", "'memory.repeats'", "out of range"},
      {"\"accuracy\": [0.6, 1.0]", "\"accuracy\": [0.9, 0.5]", "'skills.accuracy'", "lower bound"},
      {"\"reaction_delay_cycles\": [3, 12]", "\"reaction_delay_cycles\": [3.5, 12]",
       "'skills.reaction_delay_cycles'", "whole numbers"},
      {"\"clear_time\": 1.0,", "\"clear_time\": 1.0, \"clear_tme\": 2.0,", "'clear_tme'", "unknown key"},
  };
  for (const BadCase& c : cases) {
    auto file = profile_with(c.from, c.to);
    std::string msg = load_error(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << c.to << " -> " << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.to << " -> " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.to << " -> " << msg;
  }
}

TEST(OpponentProfile, DynamicNeedsItsMemoryAndSkillRanges) {
  const OpponentConfigs c = OpponentConfigs::load("blocked", config_dir());  // no memory, no skills
  try {
    make_scripted_opponent("dynamic", c.profile, c.table, c.world, c.actions);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'memory'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blocked.json"), std::string::npos) << e.what();
  }
}

TEST(OpponentRegistry, MakesEveryNamedOpponentAndRejectsOthers) {
  std::set<std::string> names(opponent_names().begin(), opponent_names().end());
  EXPECT_EQ(names, (std::set<std::string>{"clear", "centered", "blocked", "dynamic", "tracker"}));
  for (const std::string& n : opponent_names()) {
    std::unique_ptr<OpponentPolicy> p = make_opponent(n, config_dir(), 7);
    ASSERT_TRUE(p) << n;
    auto* s = dynamic_cast<ScriptedOpponent*>(p.get());
    EXPECT_EQ(s != nullptr, is_scripted_opponent(n)) << n;
    if (s) {
      EXPECT_EQ(std::string(s->name()), n);
    }
  }
  EXPECT_THROW(make_opponent("goalie", config_dir()), std::invalid_argument);
  EXPECT_THROW(make_scripted_opponent("tracker", config_dir()), std::invalid_argument);
  // a missing configs directory is a config error naming the file
  try {
    make_opponent("blocked", std::filesystem::path("/nonexistent/configs"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/configs"), std::string::npos) << e.what();
  }
}

TEST(OpponentPlayers, EachPlayerDrawsItsOwnSkillsFromTheRanges) {
  std::unique_ptr<ScriptedOpponent> d = make_scripted_opponent("dynamic", config_dir(), 42);
  const OpponentProfile::SkillRanges r = *d->profile().skill_ranges;
  // the nominal player first
  EXPECT_EQ(d->player(), -1);
  EXPECT_EQ(d->skills().reaction_delay_cycles, d->profile().skills.reaction_delay_cycles);
  std::set<int> delays;
  std::set<double> speeds;
  for (int k = 0; k < 20; ++k) {
    d->set_player(k);
    const OpponentSkills s = d->skills();
    EXPECT_EQ(d->player(), k);
    EXPECT_GE(s.reaction_delay_cycles, r.reaction_delay_cycles[0]);
    EXPECT_LE(s.reaction_delay_cycles, r.reaction_delay_cycles[1]);
    EXPECT_GE(s.position_error, r.position_error.lo);
    EXPECT_LE(s.position_error, r.position_error.hi);
    EXPECT_GE(s.shot_speed, r.shot_speed.lo);
    EXPECT_LE(s.shot_speed, r.shot_speed.hi);
    EXPECT_GE(s.accuracy, r.accuracy.lo);
    EXPECT_LE(s.accuracy, r.accuracy.hi);
    delays.insert(s.reaction_delay_cycles);
    speeds.insert(s.shot_speed);
  }
  EXPECT_GE(delays.size(), 4u);  // strangers with very different skills
  EXPECT_EQ(speeds.size(), 20u);
  // the same player comes back with the same skills; another seed, others
  d->set_player(3);
  const OpponentSkills three = d->skills();
  d->set_player(5);
  d->set_player(3);
  EXPECT_EQ(d->skills().shot_speed, three.shot_speed);
  std::unique_ptr<ScriptedOpponent> e = make_scripted_opponent("dynamic", config_dir(), 43);
  e->set_player(3);
  EXPECT_NE(e->skills().shot_speed, three.shot_speed);
  // back to the nominal player
  d->set_player(-1);
  EXPECT_EQ(d->skills().shot_speed, d->profile().skills.shot_speed);
}

}  // namespace
}  // namespace kicker
