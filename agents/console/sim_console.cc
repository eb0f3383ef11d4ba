#include "kicker/agents/console/sim_console.h"

#include <cstring>
#include <thread>

#include "kicker/agents/console/policy_view.h"

namespace kicker {

SimConsole::SimConsole(ConsoleServer& server, const char* phase, double target_seconds, std::int64_t target_transitions)
    : server_(server), start_(std::chrono::steady_clock::now()) {
  training_.active = true;
  training_.target_seconds = target_seconds;
  training_.target_transitions = target_transitions;
  set_phase(phase);
  server_.training().publish(training_);
  server_.policies().publish(policy_);
}

void SimConsole::set_phase(const char* phase) {
  std::memset(training_.phase, 0, sizeof training_.phase);
  std::strncpy(training_.phase, phase, sizeof training_.phase - 1);
}

void SimConsole::cycle(const SimTable& sim, const Player& player) {
  const WorldModel& w = player.world();
  ++snap_.cycle;
  snap_.time = sim.time();
  snap_.playing = true;
  snap_.ball_seen = w.ball_known();
  snap_.ball_x = w.ball().x;
  snap_.ball_y = w.ball().y;
  const BallState b = sim.ball();
  snap_.has_truth = true;
  snap_.true_ball_x = b.position.x;
  snap_.true_ball_y = b.position.y;
  snap_.rods = sim.rods(Team::Robot);
  snap_.opponent_rods = sim.rods(Team::Opponent);
  std::strncpy(snap_.mode, player.mode_name(), sizeof snap_.mode - 1);
  server_.snapshots().publish(snap_);
}

void SimConsole::decided(MdpState s, MdpAction a, Module m, double t) {
  snap_.decision_state = s.id;
  snap_.decision_action = a.id;
  snap_.decision_module = static_cast<int>(m);
  snap_.decision_time = t;
  ++snap_.decisions;
  snap_.add({ConsoleEvent::Kind::Decision, t, s.id, a.id, -1});
}

void SimConsole::progress(std::int64_t transitions, double sim_seconds, std::int64_t goals_for,
                          std::int64_t goals_against, std::int64_t games, const AdpAgent* agent) {
  training_.transitions = transitions;
  training_.sim_seconds = sim_seconds;
  training_.goals_for = goals_for;
  training_.goals_against = goals_against;
  training_.games = games;
  training_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  snap_.goals_for = goals_for;
  snap_.goals_against = goals_against;
  snap_.transitions = transitions;
  if (agent) {
    training_.well_learned = well_learned_fractions(*agent);
    fill_policy(policy_, *agent, snap_.cycle);
    server_.policies().publish(policy_);
  }
  server_.training().publish(training_);
}

bool SimConsole::serve(const AdpAgent* agent) {
  ControlQueue& c = server_.controls();
  while (std::optional<ConsoleRequest> r = c.try_pop()) {
    if (r->kind == ConsoleRequest::Kind::Inspect) {
      // this thread waits for the slot: simulated play has no period to keep
      fill_inspection(*inspection_, agent, MdpState{r->state});
      while (!server_.inspections().publish(*inspection_)) std::this_thread::yield();
      c.answer(r->id, {200, {}});
    } else if (r->kind == ConsoleRequest::Kind::Stop) {
      stop_ = true;
      c.answer(r->id, {200, R"({"stopping":true})"});
    } else {
      c.answer(r->id, {409, nlohmann::json{{"error", std::string(console_request_name(r->kind)) +
                                                         ": not offered here (only stop; the robot's controls are on kicker run and kicker virtual-table)"}}
                                .dump()});
    }
  }
  return !stop_;
}

}  // namespace kicker
