// parse_console_request: every control request is validated before it is
// queued for the loop, with an error that says what is wrong.
#include "kicker/agents/console/console_request.h"

#include <gtest/gtest.h>

#include "kicker/env/games/action_games.h"
#include "kicker/env/mdp/mdp_action.h"

#include <random>
#include <string>

namespace kicker {
namespace {

TEST(ConsoleRequest, ParsesTheOpponentModelByName) {
  const ConsoleRequest r = parse_console_request(R"({"command":"opponent","opponent":"dynamic"})");
  EXPECT_EQ(r.kind, ConsoleRequest::Kind::Opponent);
  EXPECT_GE(r.opponent, 0);
}

TEST(ConsoleRequest, ParsesTheCommandsWithoutArguments) {
  EXPECT_EQ(parse_console_request(R"({"command":"pause"})").kind, ConsoleRequest::Kind::Pause);
  EXPECT_EQ(parse_console_request(R"({"command":"resume"})").kind, ConsoleRequest::Kind::Resume);
  EXPECT_EQ(parse_console_request(R"({"command":"stop"})").kind, ConsoleRequest::Kind::Stop);
  EXPECT_EQ(parse_console_request(R"({"command":"iterate_offline"})").kind, ConsoleRequest::Kind::IterateOffline);
}

TEST(ConsoleRequest, SaveTableTakesARelativeTableFileOrNone) {
  EXPECT_STREQ(parse_console_request(R"({"command":"save_table"})").file.data(), "");
  EXPECT_STREQ(parse_console_request(R"({"command":"save_table","file":"out/a.table"})").file.data(), "out/a.table");
}

TEST(ConsoleRequest, AGameNamesTheGameTheRodAndTheTrials) {
  const ConsoleRequest r = parse_console_request(R"({"command":"game","game":"kickslow","rod":"midfield","trials":12})");
  EXPECT_EQ(r.kind, ConsoleRequest::Kind::Game);
  EXPECT_EQ(r.game, static_cast<int>(GameKind::KickSlow));
  EXPECT_EQ(r.rod, static_cast<int>(RodRole::Midfield));
  EXPECT_EQ(r.trials, 12);
}

TEST(ConsoleRequest, TheDribbleFormIsOneOfTheThesisTwo) {
  EXPECT_EQ(parse_console_request(R"({"command":"dribble","form":"single"})").dribble, static_cast<int>(DribbleForm::Single));
  EXPECT_EQ(parse_console_request(R"({"command":"dribble","form":"combined"})").dribble,
            static_cast<int>(DribbleForm::Combined));
}

void expect_refused(const std::string& body, const std::string& says) {
  try {
    parse_console_request(body);
    ADD_FAILURE() << "accepted: " << body;
  } catch (const RequestError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << body << " → " << e.what();
  }
}

TEST(ConsoleRequest, RefusesWhatIsNotAWellFormedRequest) {
  expect_refused("", "not JSON");
  expect_refused("{", "not JSON");
  expect_refused("[1,2]", "JSON object");
  expect_refused("{}", "missing 'command'");
  expect_refused(R"({"command":7})", "must be a string");
  expect_refused(R"({"command":"fly"})", "unknown command 'fly'");
  expect_refused(R"({"command":"opponent"})", "missing 'opponent'");
  expect_refused(R"({"command":"opponent","opponent":"pele"})", "no opponent model");
  expect_refused(R"({"command":"pause","extra":1})", "unknown key 'extra'");
  expect_refused(R"({"command":"save_table","file":"/etc/passwd.table"})", "relative");
  expect_refused(R"({"command":"save_table","file":"../up.table"})", "'..'");
  expect_refused(R"({"command":"save_table","file":"a.txt"})", ".table");
  expect_refused(R"({"command":"save_table","file":")" + std::string(300, 'a') + R"(.table"})", "too long");
}

TEST(ConsoleRequest, RefusesAGameOrDribbleFormItDoesNotKnow) {
  expect_refused(R"({"command":"game","rod":"defender","trials":3})", "missing 'game'");
  expect_refused(R"({"command":"game","game":"penalty","rod":"defender","trials":3})", "no action game (lockfast,");
  expect_refused(R"({"command":"game","game":"touch","rod":"striker","trials":3})", "no rod (goalkeeper,");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender"})", "missing 'trials'");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender","trials":0})", "'trials' must be");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender","trials":2.5})", "'trials' must be");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender","trials":"9"})", "'trials' must be");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender","trials":100001})", "'trials' must be");
  expect_refused(R"({"command":"game","game":"touch","rod":"defender","trials":3,"speed":1})", "unknown key 'speed'");
  expect_refused(R"({"command":"dribble"})", "missing 'form'");
  expect_refused(R"({"command":"dribble","form":"targetlist"})", "no Dribble form to switch to");
  expect_refused(R"({"command":"dribble","form":"double"})", "no Dribble form to switch to");
}

TEST(ConsoleRequest, RandomBytesAreRefusedNeverCrash) {
  std::mt19937 rng(5);
  for (int i = 0; i < 5000; ++i) {
    std::string body(rng() % 64, '\0');
    for (char& c : body) c = static_cast<char>(rng() % 256);
    if (i % 2) body = R"({"command":")" + body + "\"}";
    EXPECT_THROW(parse_console_request(body), RequestError);
  }
}

}  // namespace
}  // namespace kicker
