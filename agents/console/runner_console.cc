#include "kicker/agents/console/runner_console.h"

#include <chrono>
#include <cstring>
#include <stdexcept>

#include "kicker/agents/console/policy_view.h"
#include "kicker/env/opponents/registry.h"

namespace kicker {

DecisionWatch::DecisionWatch(Selector& inner, std::size_t record_capacity) : inner_(&inner) {
  recorded_.reserve(record_capacity);
}

MdpAction DecisionWatch::choose(MdpState state, const ActionMask& mask) {
  const MdpAction a = inner_->choose(state, mask);
  state_ = state;
  action_ = a;
  ++decisions_;
  return a;
}

void DecisionWatch::observe(const Transition& t) {
  inner_->observe(t);
  if (!recording_) return;
  if (recorded_.size() < recorded_.capacity()) recorded_.push_back(t);
  else overflowed_ = true;
}

void DecisionWatch::start_recording() {
  recorded_.clear();
  overflowed_ = false;
  recording_ = true;
}
void DecisionWatch::stop_recording() { recording_ = false; }

namespace {
std::string answer_json(const nlohmann::json& j) { return j.dump(); }
ConsoleAnswer refuse(int status, const std::string& what) { return {status, nlohmann::json{{"error", what}}.dump()}; }
}  // namespace

RunnerConsole::RunnerConsole(ConsoleServer& server, Runner& runner, DecisionWatch& watch, AdpAgent* agent,
                             ConsoleHooks hooks, int policy_every)
    : server_(server), runner_(runner), watch_(watch), agent_(agent), hooks_(std::move(hooks)),
      policy_every_(policy_every < 1 ? 1 : policy_every) {
  snap_.opponent = hooks_.opponent;
  snap_.dribble = hooks_.dribble;
  publish_policy();
}

RunnerConsole::~RunnerConsole() {
  if (offline_thread_.joinable()) offline_thread_.join();
  if (offline_request_) server_.controls().answer(offline_request_, refuse(503, "the run ended before Iterate Offline finished"));
}

void RunnerConsole::fill_snapshot() {
  const RunnerStats& st = runner_.stats();
  const Player& p = runner_.player();
  const WorldModel& w = p.world();
  snap_.cycle = static_cast<std::uint64_t>(st.cycles);
  snap_.time = w.time();
  snap_.playing = runner_.playing();
  snap_.paused = paused_;
  snap_.ball_seen = w.ball_known();
  snap_.ball_x = w.ball().x;
  snap_.ball_y = w.ball().y;
  snap_.rods = w.rods();
  std::strncpy(snap_.mode, p.mode_name(), sizeof snap_.mode - 1);
  if (watch_.decisions() != last_decisions_) {
    last_decisions_ = watch_.decisions();
    snap_.decision_state = watch_.last_state().id;
    snap_.decision_action = watch_.last_action().id;
    snap_.decision_module = static_cast<int>(p.decision_module());
    snap_.decision_time = w.time();
    snap_.add({ConsoleEvent::Kind::Decision, w.time(), snap_.decision_state, snap_.decision_action, -1});
  }
  snap_.decisions = st.decisions;
  snap_.transitions = st.transitions;
  snap_.kicks = st.kicks;
  if (st.goals_for != last_goals_for_) snap_.add({ConsoleEvent::Kind::Goal, w.time(), 1, -1, -1});
  if (st.goals_against != last_goals_against_) snap_.add({ConsoleEvent::Kind::Goal, w.time(), 0, -1, -1});
  last_goals_for_ = st.goals_for;
  last_goals_against_ = st.goals_against;
  snap_.goals_for = st.goals_for;
  snap_.goals_against = st.goals_against;
  const int safety = static_cast<int>(runner_.supervisor().state());
  if (safety != last_safety_)
    snap_.add({ConsoleEvent::Kind::Safety, w.time(), last_safety_, safety, static_cast<int>(runner_.supervisor().last_cause())});
  last_safety_ = safety;
  snap_.safety_state = safety;
  snap_.safety_cause = static_cast<int>(runner_.supervisor().last_cause());
  snap_.safety_events = st.safety_events;
  if (hooks_.truth) hooks_.truth(snap_);
  if (hooks_.game) hooks_.game(snap_.game);
}

void RunnerConsole::publish_policy() {
  if (agent_) fill_policy(policy_, *agent_, static_cast<std::uint64_t>(runner_.stats().cycles));
  server_.policies().publish(policy_);
}

void RunnerConsole::after_cycle() {
  fill_snapshot();
  server_.snapshots().publish(snap_);
  if (runner_.stats().cycles % policy_every_ == 0) publish_policy();
  if (offline_done_.load()) finish_offline();
  // one request per boundary: no client can make one cycle long
  if (held_) {
    if (inspect(*held_)) held_.reset();
  } else if (std::optional<ConsoleRequest> r = server_.controls().try_pop()) {
    handle(*r);
  }
  // paused (the virtual table): the world waits with the loop
  while (paused_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (offline_done_.load()) finish_offline();
    while (std::optional<ConsoleRequest> r = server_.controls().try_pop()) handle(*r);
    snap_.paused = paused_;
    server_.snapshots().publish(snap_);
  }
}

bool RunnerConsole::inspect(const ConsoleRequest& r) {
  fill_inspection(inspection_, agent_, MdpState{r.state});
  if (!server_.inspections().publish(inspection_)) return false;
  server_.controls().answer(r.id, {200, {}});
  return true;
}

void RunnerConsole::handle(const ConsoleRequest& r) {
  ControlQueue& c = server_.controls();
  const char* name = console_request_name(r.kind);
  auto not_here = [&](const std::string& why) { c.answer(r.id, refuse(409, std::string(name) + ": " + why)); };
  try {
    switch (r.kind) {
      case ConsoleRequest::Kind::Inspect:
        if (!inspect(r)) held_ = r;
        return;
      case ConsoleRequest::Kind::Opponent: {
        const std::string opponent = opponent_names()[static_cast<std::size_t>(r.opponent)];
        nlohmann::json done = {{"opponent", opponent}};
        if (!hooks_.set_opponent && !agent_) return not_here("no scripted opponent here and no table to weight");
        if (hooks_.set_opponent) {
          hooks_.set_opponent(opponent);
          snap_.opponent = r.opponent;
          done["scripted"] = true;
        }
        if (agent_) {
          // the robot's opponent model: Blocked or Dynamic weighting, a new player
          if (const std::optional<Weighting> w = weighting_from_name(opponent)) {
            agent_->set_weighting(*w);
            done["weighting"] = weighting_name(*w);
          }
          agent_->new_player();
        }
        c.answer(r.id, {200, answer_json(done)});
        return;
      }
      case ConsoleRequest::Kind::Pause:
        if (!hooks_.can_pause) return not_here("the real table does not pause; 'stop' ends the run");
        paused_ = true;
        c.answer(r.id, {200, R"({"paused":true})"});
        return;
      case ConsoleRequest::Kind::Resume:
        if (!hooks_.can_pause) return not_here("the real table does not pause");
        paused_ = false;
        c.answer(r.id, {200, R"({"paused":false})"});
        return;
      case ConsoleRequest::Kind::Stop:
        if (!hooks_.stop) return not_here("this command cannot be stopped from the console");
        paused_ = false;
        hooks_.stop();
        c.answer(r.id, {200, R"({"stopping":true})"});
        return;
      case ConsoleRequest::Kind::SaveTable: {
        if (!hooks_.save_table || !agent_) return not_here("no table plays (a baseline)");
        const std::filesystem::path written = hooks_.save_table(std::filesystem::path(r.file.data()));
        const auto bytes = std::filesystem::file_size(written);
        c.answer(r.id, {200, answer_json({{"file", written.string()}, {"bytes", bytes}})});
        return;
      }
      case ConsoleRequest::Kind::Game: {
        if (!hooks_.start_game) return not_here("no action games on this command");
        const GameKind kind = static_cast<GameKind>(r.game);
        const RodRole rod = static_cast<RodRole>(r.rod);
        hooks_.start_game(kind, rod, r.trials);
        c.answer(r.id, {200, answer_json({{"game", game_name(kind)}, {"rod", rod_role_name(rod)},
                                          {"trials", r.trials}, {"started", true}})});
        return;
      }
      case ConsoleRequest::Kind::Dribble: {
        if (!hooks_.set_dribble) return not_here("this command cannot switch the Dribble form");
        if (offline_) return not_here("Iterate Offline is running on the table of this form; switch when it is done");
        const DribbleForm form = static_cast<DribbleForm>(r.dribble);
        agent_ = hooks_.set_dribble(form);
        snap_.dribble = r.dribble;
        publish_policy();
        c.answer(r.id, {200, answer_json({{"dribble", dribble_form_name(form)}, {"table", agent_ != nullptr}})});
        return;
      }
      case ConsoleRequest::Kind::IterateOffline: {
        if (!agent_) return not_here("no table plays (a baseline)");
        if (offline_) return not_here("already running");
        // a copy solved in its own thread; the loop goes on with the agent
        offline_ = std::make_unique<AdpAgent>(*agent_);
        offline_request_ = r.id;
        offline_done_ = false;
        watch_.start_recording();
        offline_thread_ = std::thread([this] {
          offline_stats_ = offline_->iterate_offline();
          offline_done_ = true;
        });
        return;  // answered by finish_offline()
      }
    }
  } catch (const std::logic_error& e) {
    not_here(e.what());
  } catch (const std::exception& e) {
    c.answer(r.id, refuse(500, std::string(name) + ": " + e.what()));
  }
}

void RunnerConsole::finish_offline() {
  offline_thread_.join();
  offline_done_ = false;
  watch_.stop_recording();
  const std::uint64_t id = offline_request_;
  offline_request_ = 0;
  std::unique_ptr<AdpAgent> solved = std::move(offline_);
  if (watch_.overflowed()) {
    server_.controls().answer(id, refuse(409, "iterate_offline: too many transitions came while it ran; the result was dropped"));
    return;
  }
  // what the loop learned meanwhile, then the solved agent takes over
  for (const Transition& t : watch_.recorded()) solved->observe(t);
  int changed = 0;
  for (int s = 0; s < kNumMdpStates; ++s)
    if (solved->policy(MdpState{s}) != agent_->policy(MdpState{s})) ++changed;
  *agent_ = std::move(*solved);
  publish_policy();
  server_.controls().answer(id, {200, answer_json({{"steps", offline_stats_.iterations},
                                                   {"sweeps", offline_stats_.sweeps},
                                                   {"exact", offline_stats_.exact},
                                                   {"seconds", offline_stats_.seconds},
                                                   {"converged", offline_stats_.converged},
                                                   {"replayed", watch_.recorded().size()},
                                                   {"policy_changed", changed}})});
}

}  // namespace kicker
