#include "kicker/agents/console/console_server.h"

#include <httplib.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <random>
#include <stdexcept>

#include "kicker/agents/console/console_assets.h"
#include "kicker/agents/console/server_threads.h"

namespace kicker {

std::string make_console_token(int bytes) {
  std::random_device rd;
  std::string t;
  char hex[3];
  for (int i = 0; i < bytes; ++i) {
    std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(rd() & 0xffu));
    t += hex;
  }
  return t;
}

bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

namespace {
void json_reply(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body, "application/json");
}
// `what` may quote the request (its path, a parameter): bytes that are not
// UTF-8 are replaced (U+FFFD), since a throwing dump() in the error handler
// would escape httplib's worker thread and end the process
void error_reply(httplib::Response& res, int status, const std::string& what) {
  json_reply(res, status, nlohmann::json{{"error", what}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}
// the token a request carries, from X-Kicker-Token or Authorization: Bearer
std::string token_of(const httplib::Request& req) {
  if (req.has_header("X-Kicker-Token")) return req.get_header_value("X-Kicker-Token");
  const std::string auth = req.get_header_value("Authorization");
  const std::string bearer = "Bearer ";
  if (auth.compare(0, bearer.size(), bearer) == 0) return auth.substr(bearer.size());
  return "";
}
std::string sse(const char* event, const std::string& data) {
  return std::string("event: ") + event + "\ndata: " + data + "\n\n";
}
}  // namespace

ConsoleServer::ConsoleServer(const ConsoleConfig& config, const ConsoleAddress& address, const MdpModel& model,
                             nlohmann::json info)
    : config_(config),
      model_(model),
      info_(info.dump()),
      host_(address.host),
      token_(make_console_token(config.token_bytes)),
      server_(std::make_unique<httplib::Server>()) {
  for (int f = 0; f < kNumDribbleForms; ++f)
    if (f != static_cast<int>(model_.form()))
      other_models_[static_cast<std::size_t>(f)] = std::make_unique<MdpModel>(static_cast<DribbleForm>(f));
  // every server thread gives way to the control loop (server_scheduling)
  const int threads = config_.threads;
  const ConsoleConfig::Scheduling scheduling = config_.server_scheduling;
  server_->new_task_queue = [threads, scheduling] {
    return new IdleTaskQueue(static_cast<std::size_t>(threads), scheduling);
  };
  server_->set_payload_max_length(static_cast<std::size_t>(config_.max_body));
  server_->set_read_timeout(5, 0);
  server_->set_write_timeout(5, 0);
  server_->set_keep_alive_max_count(100);
  routes();
  const int port = address.port == 0 ? server_->bind_to_any_port(host_) : (server_->bind_to_port(host_, address.port) ? address.port : -1);
  if (port <= 0)
    throw std::runtime_error("kicker console: cannot listen on " + host_ + ":" + std::to_string(address.port) +
                             " (address in use, or not an address of this machine)");
  port_ = port;
  std::promise<std::string> lowered;
  std::future<std::string> got = lowered.get_future();
  thread_ = std::thread([this, scheduling, &lowered] {
    lowered.set_value(lower_this_thread(scheduling));
    server_->listen_after_bind();
    listen_returned_ = true;
  });
  scheduling_ = got.get();
  // serving before the constructor returns: a stop() that came before the
  // (lowered, maybe slow to be scheduled) thread listens would not reach it
  while (!server_->is_running() && !listen_returned_.load())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

ConsoleServer::~ConsoleServer() { stop(); }

const MdpModel& ConsoleServer::model_for(int form) const {
  if (form < 0 || form >= kNumDribbleForms || form == static_cast<int>(model_.form())) return model_;
  return *other_models_[static_cast<std::size_t>(form)];
}

void ConsoleServer::stop() {
  if (stopping_.exchange(true)) return;
  controls_.close();
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string ConsoleServer::url() const {
  const std::string shown = host_ == "0.0.0.0" ? "127.0.0.1" : host_;
  return "http://" + shown + ":" + std::to_string(port_) + "/#token=" + token_;
}

void ConsoleServer::routes() {
  httplib::Server& s = *server_;
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    error_reply(res, 500, what);
  });

  // the page
  s.Get(R"(/([A-Za-z0-9_.\-]*))", [](const httplib::Request& req, httplib::Response& res) {
    std::string path = req.path == "/" ? "/index.html" : req.path;
    const ConsoleAsset* a = find_console_asset(path);
    if (!a) return error_reply(res, 404, "no such file: " + req.path);
    res.set_header("Cache-Control", "no-cache");
    res.set_content(std::string(a->data), std::string(a->mime).c_str());
  });

  s.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) { json_reply(res, 200, info_); });
  s.Get("/api/snapshot", [this](const httplib::Request&, httplib::Response& res) {
    const auto text = snapshot_json_.get(snapshots_, [this](const ConsoleSnapshot& snap) { return to_json(snap, model_for(snap.dribble)).dump(); });
    if (!text.json) return error_reply(res, 503, "no cycle played yet");
    json_reply(res, 200, *text.json);
  });
  s.Get("/api/policy", [this](const httplib::Request&, httplib::Response& res) {
    const auto text = policy_json_.get(policies_, [this](const PolicySnapshot& p) { return to_json(p, model_for(p.dribble)).dump(); });
    json_reply(res, 200, text.json ? *text.json : to_json(PolicySnapshot{}, model_).dump());
  });
  s.Get("/api/training", [this](const httplib::Request&, httplib::Response& res) {
    TrainingSnapshot t;
    training_.read(t);
    json_reply(res, 200, to_json(t).dump());
  });

  // one state's actions: asked of the loop, which owns the agent
  s.Get("/api/state", [this](const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("state")) return error_reply(res, 400, "missing ?state=NAME");
    const std::optional<MdpState> st = state_from_name(req.get_param_value("state"));
    if (!st) return error_reply(res, 400, "no state named '" + req.get_param_value("state") + "' (kicker mdp describe)");
    // the loop copies the numbers (no JSON in the loop); another page's
    // request may overwrite them before they are read: then ask again
    auto inspection = std::make_unique<StateInspection>();
    for (int attempt = 0; attempt < 3; ++attempt) {
      ConsoleRequest r;
      r.kind = ConsoleRequest::Kind::Inspect;
      r.state = st->id;
      const std::optional<std::uint64_t> id = controls_.push(r);
      if (!id) return error_reply(res, 503, "the loop has requests waiting; try again");
      const std::optional<ConsoleAnswer> a = controls_.wait(*id, config_.answer_timeout);
      if (!a) return error_reply(res, 504, "the loop did not answer in time");
      if (a->status != 200 || !a->body.empty()) return json_reply(res, a->status, a->body);
      inspections_.read(*inspection);
      if (inspection->state == st->id) return json_reply(res, 200, to_json(*inspection, model_for(inspection->dribble)).dump());
    }
    error_reply(res, 503, "other pages asked for states at the same time; try again");
  });

  // the live stream: the newest snapshot at stream_rate, the policy and the
  // training progress whenever they change
  s.Get("/api/stream", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_.fetch_add(1) >= config_.max_streams) {
      streams_.fetch_sub(1);
      return error_reply(res, 503, "too many pages streaming (max_streams in configs/console.json)");
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Accel-Buffering", "no");
    struct Seen {
      std::uint64_t snapshot = 0, policy = 0, training = 0;
      std::chrono::steady_clock::time_point next = std::chrono::steady_clock::now();
    };
    auto seen = std::make_shared<Seen>();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / config_.stream_rate));
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, seen, period](std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) return false;
          std::this_thread::sleep_until(seen->next);
          seen->next = std::max(seen->next + period, std::chrono::steady_clock::now());
          // each version is serialized once for every page (JsonOnce)
          std::string out;
          if (snapshots_.version() != seen->snapshot) {
            const auto text =
                snapshot_json_.get(snapshots_, [this](const ConsoleSnapshot& snap) { return to_json(snap, model_for(snap.dribble)).dump(); });
            if (text.json) out += sse("snapshot", *text.json);
            seen->snapshot = text.version;
          }
          if (policies_.version() != seen->policy) {
            const auto text = policy_json_.get(policies_, [this](const PolicySnapshot& p) { return to_json(p, model_for(p.dribble)).dump(); });
            if (text.json) out += sse("policy", *text.json);
            seen->policy = text.version;
          }
          if (training_.version() != seen->training) {
            TrainingSnapshot t;
            seen->training = training_.read(t);
            out += sse("training", to_json(t).dump());
          }
          if (out.empty()) out = ": idle\n\n";
          return sink.write(out.data(), out.size());
        },
        [this](bool) { streams_.fetch_sub(1); });
  });

  // control: the token first, then the request
  s.Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) {
    if (!same_token(token_of(req), token_)) {
      refused_.fetch_add(1);
      return error_reply(res, 401, "a control request needs the console's token (printed at start-up)");
    }
    ConsoleRequest r;
    try {
      r = parse_console_request(req.body);
    } catch (const RequestError& e) {
      return error_reply(res, 400, e.what());
    }
    const std::optional<std::uint64_t> id = controls_.push(r);
    if (!id) return error_reply(res, 503, "the loop has requests waiting; try again");
    const std::optional<ConsoleAnswer> a = controls_.wait(*id, config_.answer_timeout);
    if (!a) return error_reply(res, 504, std::string("the loop did not carry out '") + console_request_name(r.kind) + "' in time");
    json_reply(res, a->status, a->body);
  });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.body.empty()) error_reply(res, res.status, "cannot " + req.method + " " + req.path);
  });
}

}  // namespace kicker
