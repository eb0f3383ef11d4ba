// ConsoleServer against the requests its fuzzer (fuzz/console_request_fuzzer.cc)
// once crashed it with: each is answered with an error, and the server
// still serves the next request.
#include "kicker/agents/console/console_server.h"

#include <httplib.h>
#include <gtest/gtest.h>

#include <string>

namespace kicker {
namespace {

class ConsoleServerRegression : public ::testing::Test {
 protected:
  MdpModel model;
  ConsoleServer server{ConsoleConfig{}, {"127.0.0.1", 0}, model, nlohmann::json{{"command", "test"}}};
  httplib::Client client{"127.0.0.1", server.port()};

  void expect_still_serving() {
    auto res = client.Get("/api/info");
    ASSERT_TRUE(res) << "the server no longer answers";
    EXPECT_EQ(res->status, 200);
  }
};

// fuzz/regressions/console_request/invalid_utf8_in_path: the 404's error
// named the path, whose bytes are not UTF-8; the JSON writer threw inside
// httplib's error handler, outside any catch, and the process ended
TEST_F(ConsoleServerRegression, APathThatIsNotUtf8GetsA404) {
  auto res = client.Get("/api/\xe6policy");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
  EXPECT_TRUE(nlohmann::json::parse(res->body).contains("error"));
  expect_still_serving();
}

TEST_F(ConsoleServerRegression, AStateNameThatIsNotUtf8GetsA400) {
  auto res = client.Get("/api/state?state=%FF%FE");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_TRUE(nlohmann::json::parse(res->body).contains("error"));
  expect_still_serving();
}

}  // namespace
}  // namespace kicker
