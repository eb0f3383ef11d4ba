// Table files: save → load is exact, and every malformed file is rejected
// with an error naming the file and line (agents/adp/table_file.h).
#include "kicker/agents/adp/table_file.h"

#include <random>
#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "adp_test_util.h"
#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

using test::S;

// an agent of `form` that saw n random possible transitions
void fill(AdpAgent& agent, int n, std::uint64_t seed) {
  test::random_transitions(agent.model(), agent.table(), n, seed, [&](MdpState s, MdpAction a, MdpState next) {
    agent.observe(Transition{*module_of(s), s, a, next, 1.0, 0, false});
  });
}

PlayerConfig player() { return PlayerConfig::load(test::config_dir() + "/player.json"); }

TEST(TableFile, SaveThenLoadIsExactForEveryDribbleForm) {
  test::ScratchDir dir;
  for (DribbleForm form : {DribbleForm::Combined, DribbleForm::Single, DribbleForm::TargetList}) {
    MdpModel model(form);
    AdpConfig config = AdpConfig::load(test::config_dir() + "/adp.json");
    config.weighting = Weighting::Dynamic;
    config.gamma = 0.9;
    AdpAgent agent(model, config, Rewards{}, 1);
    fill(agent, 5000, 2);
    agent.iterate_offline();
    TableData data = TableData::from_agent(agent, player(), {{"opponent", "blocked"}, {"note", "two words"}});
    auto file = dir.path() / "t.txt";
    save_table(file, data, &agent);

    TableData back = load_table(file, form);
    EXPECT_EQ(back.form, form);
    EXPECT_EQ(back.info, data.info);
    EXPECT_EQ(back.config.to_json(), config.to_json());
    EXPECT_EQ(back.player.to_json(), data.player.to_json());
    AdpAgent copy(model, back.config, back.rewards, 1);
    back.apply_to(copy);
    EXPECT_TRUE(copy.table().same_data(agent.table())) << dribble_form_name(form);
    copy.iterate_offline();
    for (MdpState s : all_states()) {
      EXPECT_EQ(copy.policy(s), agent.policy(s));
      EXPECT_DOUBLE_EQ(copy.utility(s), agent.utility(s));
    }
    // the text itself round-trips
    EXPECT_EQ(format_table(back, &copy), format_table(data, &agent));
  }
}

TEST(TableFile, PolicyAndUtilitiesAreWrittenByName) {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  agent.iterate_offline();
  std::string text = format_table(TableData::from_agent(agent, player()), &agent);
  EXPECT_NE(text.find("StillAttackerMiddle KickFastForward 0.949000"), std::string::npos);
  EXPECT_NE(text.find("OwnGoal - -1.000000"), std::string::npos);
}

// a valid small table, as text, to break in the tests below
std::string valid_text() {
  MdpModel model(DribbleForm::Combined);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  fill(agent, 300, 5);
  return format_table(TableData::from_agent(agent, player()), &agent);
}

int line_of(const std::string& text, const std::string& needle) {
  std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// expects parse_table to throw a ConfigError "t.txt:<line>: ...<what>..."
void expect_rejected(const std::string& text, int line, const std::string& what,
                     std::optional<DribbleForm> expected = std::nullopt) {
  try {
    parse_table(text, "t.txt", expected);
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const ConfigError& e) {
    std::string msg = e.what();
    EXPECT_EQ(msg.rfind("t.txt:" + std::to_string(line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(TableFile, RejectsAnEmptyFile) { expect_rejected("", 1, "empty file"); }

TEST(TableFile, RejectsAnotherFileKind) { expect_rejected("{\"gamma\": 1}\n", 1, "not a kicker MDP table"); }

TEST(TableFile, RejectsAnotherFormatVersion) {
  expect_rejected(replace(valid_text(), "kicker-mdp-table 1", "kicker-mdp-table 9"), 1, "version 9");
}

TEST(TableFile, RejectsAnotherDribbleFormThanExpected) {
  std::string t = valid_text();
  expect_rejected(t, line_of(t, "dribble combined"), "not single", DribbleForm::Single);
}

TEST(TableFile, RejectsATruncatedFile) {
  std::string t = valid_text();
  std::size_t cut = t.find("[recent]");
  std::string truncated = t.substr(0, cut);
  int last = static_cast<int>(std::count(truncated.begin(), truncated.end(), '\n'));
  expect_rejected(truncated, last, "truncated table: no [end] line ([recent] missing)");
  // cut mid-line in the counts
  expect_rejected(t.substr(0, t.find("[counts]") + 60), line_of(t, "[counts]") + 2, "");
}

TEST(TableFile, RejectsUnknownStateNames) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  int line = line_of(t, counts) + 2;
  expect_rejected(replace(t, counts, counts + "DefenderLeft7NegativeLock SoftBlock OwnGoal 3\n"), line,
                  "unknown state 'DefenderLeft7NegativeLock'");
}

TEST(TableFile, RejectsActionsOfAnotherDribbleForm) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  int line = line_of(t, counts) + 2;
  expect_rejected(replace(t, counts,
                          counts + "DefenderLeft1NegativeLock Dribble(PassLongBackRight,StillDefenderLeft0) "
                                   "StillDefenderLeft0 3\n"),
                  line, "is not an action of the combined dribble form");
}

TEST(TableFile, RejectsImpossibleTransitions) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  int line = line_of(t, counts) + 2;
  expect_rejected(replace(t, counts, counts + "OpponentAttacker SoftBlock StillAttackerMiddle 3\n"), line,
                  "is not a possible transition");
  expect_rejected(replace(t, counts, counts + "OpponentAttacker KickFastForward OwnGoal 3\n"), line,
                  "KickFastForward does not apply in OpponentAttacker");
}

TEST(TableFile, RejectsNegativeZeroAndNonIntegerCounts) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  int line = line_of(t, counts) + 2;
  expect_rejected(replace(t, counts, counts + "OpponentAttacker SoftBlock OwnGoal -4\n"), line, "must be positive");
  expect_rejected(replace(t, counts, counts + "OpponentAttacker SoftBlock OwnGoal 0\n"), line, "must be positive");
  expect_rejected(replace(t, counts, counts + "OpponentAttacker SoftBlock OwnGoal 2.5\n"), line, "not an integer");
  expect_rejected(replace(t, counts, counts + "OpponentAttacker SoftBlock OwnGoal\n"), line,
                  "expected 'state action next count'");
}

TEST(TableFile, RejectsDuplicateCounts) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  std::string extra = "OpponentAttacker SoftBlock OwnGoal 1\n";
  int line = line_of(t, counts) + 3;
  expect_rejected(replace(t, counts, counts + extra + extra), line, "duplicate count");
}

TEST(TableFile, RejectsRecentListsTheConfigDoesNotKeep) {
  std::string t = valid_text();
  std::string counts = "[counts]\n# state action next count\n";
  t = replace(t, counts, counts + "RollingAttackerMiddle KickFastForward OwnGoal 1\n");
  std::string recent = "[recent]\n# state action next states, oldest first\n";
  int line = line_of(t, recent) + 2;
  expect_rejected(replace(t, recent, recent + "RollingAttackerMiddle KickFastForward OwnGoal OwnGoal OwnGoal OwnGoal\n"),
                  line, "this row keeps 3");
  expect_rejected(replace(t, recent, recent + "RollingAttackerMiddle KickFastForward OpponentGoal\n"), line,
                  "was never counted");
}

TEST(TableFile, RejectsBadConfigValuesAtTheirLine) {
  std::string t = valid_text();
  expect_rejected(replace(t, "gamma 0.95", "gamma 2"), line_of(t, "gamma 0.95"), "[config]");
  expect_rejected(replace(t, "gamma 0.95", "gamma 2"), line_of(t, "gamma 0.95"), "gamma");
  expect_rejected(replace(t, "weighting \"blocked\"", "weighting \"greedy\""), line_of(t, "weighting \"blocked\""),
                  "'greedy' is not blocked or dynamic");
  expect_rejected(replace(t, "gamma 0.95", "gamma 0.95 ,"), line_of(t, "gamma 0.95"), "not valid JSON");
  expect_rejected(replace(t, "gamma 0.95\n", "gama 0.95\n"), line_of(t, "[config]"), "gamma");
  expect_rejected(replace(t, "settle_cycles 3", "settle_cycles 3\nsettle_cycle 3"),
                  line_of(t, "settle_cycles 3") + 1, "settle_cycle");
}

TEST(TableFile, RejectsSectionsOutOfOrder) {
  std::string t = valid_text();
  expect_rejected(replace(t, "[rewards]\n", ""), line_of(t, "[player]") - 1, "section [rewards] is missing");
  expect_rejected(replace(t, "[end]\n", "[end]\nOwnGoal - 1\n"), line_of(t, "[end]") + 1, "text after [end]");
  expect_rejected(replace(t, "[end]\n", "[bogus]\n"), line_of(t, "[end]"), "unexpected section [bogus]");
}

TEST(TableFile, AMissingFileIsAClearError) {
  try {
    load_table("/nonexistent/table.txt");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/table.txt: cannot open"), std::string::npos);
  }
}

TEST(TableFile, AKillDuringASaveNeverLeavesADamagedTable) {
  test::ScratchDir dir;
  MdpModel model(DribbleForm::Single);
  AdpAgent agent(model, AdpConfig{}, Rewards{}, 1);
  fill(agent, 20000, 3);
  auto file = dir.path() / "t.txt";
  const TableData old_data = TableData::from_agent(agent, player());
  save_table(file, old_data);
  fill(agent, 20000, 4);
  const TableData new_data = TableData::from_agent(agent, player());
  const std::string old_text = format_table(old_data), new_text = format_table(new_data);
  // a child saves the new table over and over; it is killed at some moment
  for (int trial = 0; trial < 5; ++trial) {
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (;;) save_table(file, trial % 2 ? old_data : new_data);
    }
    ::usleep(static_cast<useconds_t>(20000 + 15000 * trial));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    // whatever moment it died at, the file is one whole table
    std::string text = format_table(load_table(file, DribbleForm::Single));
    EXPECT_TRUE(text == old_text || text == new_text) << "trial " << trial;
  }
}

}  // namespace
}  // namespace kicker
