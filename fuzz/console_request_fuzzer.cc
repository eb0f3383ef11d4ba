// Fuzz target: the operator console's requests (agents/console), what any
// client on the console's address can send. The first byte picks the path:
//   even  the rest is a control request's body, given to
//         parse_console_request directly. Bad input ends in a RequestError;
//         an accepted request is well-formed (a control, never an
//         inspection; an opponent that exists; a relative, NUL-terminated
//         .table file without "..") and, written back as JSON, parses to
//         the same request.
//   odd   the rest is raw bytes of an HTTP connection to a ConsoleServer of
//         this process on 127.0.0.1 (its real routes: token check, parse,
//         the control queue), every "@TOKEN@" replaced by the server's
//         token; a loop thread here takes every queued request and answers
//         it, as the runner's loop would. Whatever the server answers is an
//         HTTP response, and no control request reaches the loop unless the
//         input carried the token (inspections, GET /api/state, are open).
// The live stream (GET /api/stream) answers for as long as the client
// stays: a connection is read for at most kReadSeconds, then closed.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

#include "kicker/agents/console/console_request.h"
#include "kicker/agents/console/console_server.h"
#include "kicker/env/opponents/registry.h"

namespace {

using kicker::ConsoleRequest;

constexpr double kReadSeconds = 2.0;

[[noreturn]] void fail(const std::string& what, std::string_view input) {
  std::fprintf(stderr, "%s (input: %zu bytes)\n", what.c_str(), input.size());
  std::abort();
}

// ---- the parser

// an accepted request written back as the page would send it
std::string to_body(const ConsoleRequest& r) {
  nlohmann::json j{{"command", kicker::console_request_name(r.kind)}};
  if (r.kind == ConsoleRequest::Kind::Opponent) j["opponent"] = kicker::opponent_names()[static_cast<std::size_t>(r.opponent)];
  if (r.kind == ConsoleRequest::Kind::SaveTable && r.file[0] != '\0') j["file"] = std::string(r.file.data());
  return j.dump();
}

void check_well_formed(const ConsoleRequest& r, std::string_view body) {
  if (r.kind == ConsoleRequest::Kind::Inspect) fail("a control body was parsed as an inspection", body);
  if (r.kind == ConsoleRequest::Kind::Opponent &&
      (r.opponent < 0 || r.opponent >= static_cast<int>(kicker::opponent_names().size())))
    fail("an opponent request names no opponent: " + std::to_string(r.opponent), body);
  if (r.file.back() != '\0') fail("a table file without its terminating NUL", body);
  const std::string_view file(r.file.data());
  if (r.kind != ConsoleRequest::Kind::SaveTable && !file.empty()) fail("a file on a request that takes none", body);
  if (!file.empty()) {
    if (file.front() == '/') fail("an absolute table file was accepted: " + std::string(file), body);
    if (file.size() < 6 || file.substr(file.size() - 6) != ".table")
      fail("a table file not ending in .table was accepted: " + std::string(file), body);
    const std::string wrapped = "/" + std::string(file) + "/";
    if (wrapped.find("/../") != std::string::npos) fail("a table file with '..' was accepted: " + std::string(file), body);
  }
}

void fuzz_parser(std::string_view body) {
  ConsoleRequest r;
  try {
    r = kicker::parse_console_request(body);
  } catch (const kicker::RequestError&) {
    return;
  }
  check_well_formed(r, body);
  const std::string again = to_body(r);
  ConsoleRequest r2;
  try {
    r2 = kicker::parse_console_request(again);
  } catch (const kicker::RequestError& e) {
    fail(std::string("an accepted request, written back, is refused: ") + e.what() + ": " + again, body);
  }
  if (r2.kind != r.kind || r2.opponent != r.opponent || r2.file != r.file)
    fail("an accepted request, written back, parses differently: " + again, body);
}

// ---- the server

// one server for the process, and a loop thread answering its queue
struct Console {
  kicker::MdpModel model;
  kicker::ConsoleServer server{config(), {"127.0.0.1", 0}, model, nlohmann::json{{"fuzz", true}}};
  std::atomic<std::int64_t> controls{0};  // control requests the loop took
  std::atomic<bool> done{false};
  std::thread loop{[this] {
    while (!done.load()) {
      if (std::optional<ConsoleRequest> r = server.controls().try_pop()) {
        if (r->kind != ConsoleRequest::Kind::Inspect) controls.fetch_add(1);
        server.controls().answer(r->id, {200, R"({"done":true})"});
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
    }
  }};

  static kicker::ConsoleConfig config() {
    kicker::ConsoleConfig c;
    c.threads = 2;
    c.max_streams = 1;
    c.answer_timeout = 1;
    return c;
  }
  ~Console() {
    done = true;
    loop.join();
    server.stop();
  }
};

Console& console() {
  static Console c;
  return c;
}

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail(std::string("socket: ") + std::strerror(errno), {});
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    fail(std::string("cannot connect to the console: ") + std::strerror(errno), {});
  return fd;
}

// sends `request`, half-closes, and returns what the server answered
// before it closed (or kReadSeconds passed)
std::string exchange(int port, const std::string& request) {
  const int fd = connect_to(port);
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server closed early (a refused request)
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  std::string reply;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kReadSeconds);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    reply.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return reply;
}

void fuzz_server(std::string_view bytes) {
  Console& c = console();
  std::string request(bytes);
  const std::string placeholder = "@TOKEN@";
  for (std::size_t at = request.find(placeholder); at != std::string::npos; at = request.find(placeholder, at)) {
    request.replace(at, placeholder.size(), c.server.token());
    at += c.server.token().size();
  }
  const bool has_token = request.find(c.server.token()) != std::string::npos;
  const std::int64_t controls_before = c.controls.load();
  const std::string reply = exchange(c.server.port(), request);
  if (!reply.empty() && reply.compare(0, 9, "HTTP/1.1 ") != 0) fail("the console answered no HTTP response", bytes);
  if (!has_token && c.controls.load() != controls_before)
    fail("a control request without the token reached the loop", bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1u) == 0) fuzz_parser(rest);
  else fuzz_server(rest);
  return 0;
}
