// ConsoleServer: the operator console's HTTP server (cpp-httplib), on its own
// threads beside the control loop (docs/console.md). It serves the page (static
// files embedded in the binary), a Server-Sent-Events stream of the loop's
// newest snapshot, the learned policy, and control requests. Reads are open;
// a control request needs the token printed at start-up (header
// "X-Kicker-Token" or "Authorization: Bearer"), so nobody else on the network
// can command the motors. It listens on 127.0.0.1 unless told otherwise.
//
//   GET  /, /console.js, ...   the page
//   GET  /api/info             what the page draws: table, states, actions, controls
//   GET  /api/snapshot         the newest ConsoleSnapshot as JSON
//   GET  /api/policy           utilities and the policy per state
//   GET  /api/training         training progress (kicker train, kicker play)
//   GET  /api/state?state=S    one state's actions: Q values and learned transitions
//   GET  /api/stream           SSE: "snapshot" events at stream_rate, "policy" and "training" when they change
//   POST /api/control          a ConsoleRequest (console_request.h), token required
//
// The loop side: publish into snapshots(), policies(), training(); take
// requests from controls() at a cycle boundary. None of these waits.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "kicker/env/mdp/mdp_model.h"
#include "kicker/agents/console/console_config.h"
#include "kicker/agents/console/console_snapshot.h"
#include "kicker/agents/console/control_queue.h"
#include "kicker/agents/console/json_once.h"
#include "kicker/agents/console/latest.h"
#include "kicker/agents/console/training_snapshot.h"

namespace httplib {
class Server;
}

namespace kicker {

class ConsoleServer {
 public:
  // binds and starts serving; throws std::runtime_error naming the address
  // when it cannot listen. `info` is served as /api/info; `model` names
  // states and actions (it outlives the server).
  ConsoleServer(const ConsoleConfig& config, const ConsoleAddress& address, const MdpModel& model, nlohmann::json info);
  ~ConsoleServer();  // stops serving, answers waiting clients
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  int port() const { return port_; }
  const std::string& host() const { return host_; }
  const std::string& token() const { return token_; }
  // the page's address with the token in its fragment (never sent over the network)
  std::string url() const;

  Latest<ConsoleSnapshot>& snapshots() { return snapshots_; }
  Latest<PolicySnapshot>& policies() { return policies_; }
  Latest<TrainingSnapshot>& training() { return training_; }
  // the loop answers GET /api/state by publishing here, then answering the request with an empty body
  Latest<StateInspection>& inspections() { return inspections_; }
  ControlQueue& controls() { return controls_; }

  // snapshots turned into JSON (once per published version, however many clients read it)
  std::uint64_t snapshot_serializations() const { return snapshot_json_.made(); }
  // how the server's threads are scheduled (lower_this_thread's answer for its listening thread)
  const std::string& scheduling() const { return scheduling_; }

  // requests refused for a missing or wrong token (tests, the report)
  std::int64_t refused() const { return refused_.load(); }
  void stop();

 private:
  void routes();
  // the model that names a snapshot's actions: its Dribble form's (−1: the one given)
  const MdpModel& model_for(int form) const;

  ConsoleConfig config_;
  const MdpModel& model_;
  // the other Dribble forms' models, for a run switched to another form
  std::array<std::unique_ptr<MdpModel>, kNumDribbleForms> other_models_;
  std::string info_;  // /api/info, formatted once
  std::string host_;
  int port_ = 0;
  std::string token_;
  Latest<ConsoleSnapshot> snapshots_;
  Latest<PolicySnapshot> policies_;
  Latest<TrainingSnapshot> training_;
  Latest<StateInspection> inspections_;
  JsonOnce<ConsoleSnapshot> snapshot_json_;
  JsonOnce<PolicySnapshot> policy_json_;
  std::string scheduling_;
  ControlQueue controls_;
  std::atomic<int> streams_{0};
  std::atomic<std::int64_t> refused_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<bool> listen_returned_{false};  // the listening thread is done
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

// a random hex token of `bytes` bytes (std::random_device)
std::string make_console_token(int bytes);
// equal, in a time that does not depend on where they differ
bool same_token(const std::string& a, const std::string& b);

}  // namespace kicker
