// ConsoleServer: the page and the reads are open; a control request needs
// the token; malformed requests get a clear error and never crash it; the
// stream sends the loop's snapshots.
#include "kicker/agents/console/console_server.h"

#include <httplib.h>
#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <thread>

#include "kicker/agents/console/console_assets.h"

namespace kicker {
namespace {

ConsoleConfig test_config() {
  ConsoleConfig c;
  c.max_streams = 2;
  c.threads = 4;
  c.answer_timeout = 2;
  return c;
}

class ConsoleServerTest : public ::testing::Test {
 protected:
  MdpModel model;
  ConsoleServer server{test_config(), {"127.0.0.1", 0}, model, nlohmann::json{{"command", "test"}}};
  httplib::Client client{"127.0.0.1", server.port()};

  // the loop's side: answers every request it takes
  std::atomic<bool> done{false};
  std::atomic<int> carried_out{0};
  std::thread loop{[this] {
    while (!done) {
      if (std::optional<ConsoleRequest> r = server.controls().try_pop()) {
        ++carried_out;
        server.controls().answer(r->id, {200, nlohmann::json{{"did", console_request_name(r->kind)}}.dump()});
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }};
  ~ConsoleServerTest() override {
    done = true;
    loop.join();
  }
  httplib::Result control(const std::string& body, const std::string& token) {
    httplib::Headers h;
    if (!token.empty()) h.emplace("X-Kicker-Token", token);
    return client.Post("/api/control", h, body, "application/json");
  }
};

TEST_F(ConsoleServerTest, ServesTheEmbeddedPage) {
  auto res = client.Get("/");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_NE(res->body.find("<canvas"), std::string::npos);
  ASSERT_NE(find_console_asset("/console.js"), nullptr);
  res = client.Get("/console.js");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("text/javascript", 0), 0u);
  res = client.Get("/no-such-file.js");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
}

TEST_F(ConsoleServerTest, ListensOnLoopbackWithARandomToken) {
  EXPECT_EQ(server.host(), "127.0.0.1");
  EXPECT_EQ(server.token().size(), 32u);
  EXPECT_NE(server.url().find("#token=" + server.token()), std::string::npos);
}

TEST_F(ConsoleServerTest, AControlWithoutTheTokenIsRefusedAndNeverQueued) {
  for (const std::string& token : {std::string(), std::string("wrong"), server.token().substr(1) + "x"}) {
    auto res = control(R"({"command":"pause"})", token);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 401);
    EXPECT_NE(res->body.find("token"), std::string::npos);
  }
  httplib::Headers bearer{{"Authorization", "Bearer nope"}};
  auto res = client.Post("/api/control", bearer, R"({"command":"stop"})", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 401);
  EXPECT_EQ(carried_out.load(), 0);
  EXPECT_EQ(server.refused(), 4);
}

TEST_F(ConsoleServerTest, AControlWithTheTokenReachesTheLoopAndIsAnswered) {
  auto res = control(R"({"command":"iterate_offline"})", server.token());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(nlohmann::json::parse(res->body)["did"], "iterate_offline");
  httplib::Headers bearer{{"Authorization", "Bearer " + server.token()}};
  res = client.Post("/api/control", bearer, R"({"command":"pause"})", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(carried_out.load(), 2);
}

TEST_F(ConsoleServerTest, MalformedRequestsGetAClearErrorAndTheServerLives) {
  auto res = control("not json", server.token());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_EQ(nlohmann::json::parse(res->body)["error"], "the body is not JSON");
  res = control(std::string(10000, '{'), server.token());  // over max_body
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    std::string body(rng() % 200, '\0');
    for (char& c : body) c = static_cast<char>(rng() % 256);
    res = control(body, server.token());
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400);
  }
  res = client.Get("/api/state?state=NoSuchState");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  res = client.Get("/api/state");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  res = client.Delete("/api/control");
  ASSERT_TRUE(res);
  EXPECT_GE(res->status, 400);
  EXPECT_EQ(carried_out.load(), 0);
  res = client.Get("/api/info");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

TEST_F(ConsoleServerTest, TheStreamSendsTheSnapshotsTheLoopPublishes) {
  ConsoleSnapshot s;
  s.cycle = 42;
  s.ball_seen = true;
  s.ball_x = 0.125;
  server.snapshots().publish(s);
  std::string got;
  httplib::Client stream("127.0.0.1", server.port());
  stream.Get("/api/stream", [&](const char* data, std::size_t n) {
    got.append(data, n);
    return got.find("\n\n") == std::string::npos;  // one event is enough
  });
  ASSERT_EQ(got.rfind("event: snapshot\ndata: ", 0), 0u) << got;
  const nlohmann::json j = nlohmann::json::parse(got.substr(got.find('{'), got.find("\n\n") - got.find('{')));
  EXPECT_EQ(j["cycle"], 42);
  EXPECT_DOUBLE_EQ(j["ball"][0].get<double>(), 0.125);
}

TEST_F(ConsoleServerTest, ASnapshotIsSerializedOnceHoweverManyClientsReadIt) {
  ConsoleSnapshot s;
  s.cycle = 7;
  server.snapshots().publish(s);
  for (int i = 0; i < 5; ++i) {
    auto res = client.Get("/api/snapshot");
    ASSERT_TRUE(res);
    EXPECT_EQ(nlohmann::json::parse(res->body)["cycle"], 7);
  }
  EXPECT_EQ(server.snapshot_serializations(), 1u);
  s.cycle = 8;
  server.snapshots().publish(s);
  auto res = client.Get("/api/snapshot");
  ASSERT_TRUE(res);
  EXPECT_EQ(nlohmann::json::parse(res->body)["cycle"], 8);
  EXPECT_EQ(server.snapshot_serializations(), 2u);
}

TEST_F(ConsoleServerTest, ItsThreadsGiveWayToTheControlLoop) {
  // configs/console.json's default: SCHED_IDLE, or nice 19 where that is refused
  EXPECT_TRUE(server.scheduling() == "SCHED_IDLE" || server.scheduling() == "nice 19") << server.scheduling();
}

TEST_F(ConsoleServerTest, ASnapshotOfAnotherDribbleFormIsNamedByThatFormsModel) {
  const MdpModel single(DribbleForm::Single);
  ASSERT_NE(model.form(), DribbleForm::Single);
  // the Single form's last action: a dribble the Combined form names otherwise, or not at all
  const int a = single.num_actions() - 1;
  ConsoleSnapshot s;
  s.dribble = static_cast<int>(DribbleForm::Single);
  s.decision_action = a;
  server.snapshots().publish(s);
  auto res = client.Get("/api/snapshot");
  ASSERT_TRUE(res);
  const nlohmann::json j = nlohmann::json::parse(res->body);
  EXPECT_EQ(j["dribble"], "single");
  EXPECT_EQ(j["decision"]["action"], std::string(single.action_name(MdpAction{a})));
}

TEST_F(ConsoleServerTest, RefusesMoreStreamsThanConfigured) {
  std::atomic<bool> hold{true};
  auto hold_stream = [&] {
    httplib::Client c("127.0.0.1", server.port());
    c.Get("/api/stream", [&](const char*, std::size_t) { return hold.load(); });
  };
  std::thread a(hold_stream), b(hold_stream);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto res = client.Get("/api/stream");
  hold = false;
  a.join();
  b.join();
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 503);
}

TEST(ConsoleToken, ComparesWholeTokensOnly) {
  EXPECT_TRUE(same_token("abc", "abc"));
  EXPECT_FALSE(same_token("abc", "abd"));
  EXPECT_FALSE(same_token("abc", "ab"));
  EXPECT_FALSE(same_token("", ""));
  EXPECT_NE(make_console_token(16), make_console_token(16));
}

TEST(ConsoleAddress, ParsesPortOrAddressAndPort) {
  EXPECT_EQ(parse_console_address("8080", "127.0.0.1").host, "127.0.0.1");
  EXPECT_EQ(parse_console_address("8080", "127.0.0.1").port, 8080);
  EXPECT_EQ(parse_console_address("0.0.0.0:0", "127.0.0.1").host, "0.0.0.0");
  EXPECT_THROW(parse_console_address("http", "127.0.0.1"), std::invalid_argument);
  EXPECT_THROW(parse_console_address("70000", "127.0.0.1"), std::invalid_argument);
  EXPECT_THROW(parse_console_address(":80", "127.0.0.1"), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
