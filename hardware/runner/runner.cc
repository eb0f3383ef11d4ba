#include "kicker/hardware/runner/runner.h"

#include <array>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "kicker/env/mdp/async_selector.h"
#include "kicker/hardware/drives/rod_axes.h"

namespace kicker {

namespace {
// every rod commanded to stay where it is (the boot, the stop)
RodCommands hold_where(const RodStates& rods) {
  RodCommands hold{};
  for (int i = 0; i < kRodsPerTeam; ++i) hold[i] = {rods[i].slide, rods[i].angle};
  return hold;
}
}  // namespace

Runner::Runner(const RunnerConfig& config, const MdpModel& model, DriveMaster& master, BallSensor& camera,
               const Clock& clock, Selector& selector, AdpAgent* agent, RunLog* log)
    : config_(config),
      model_(&model),
      master_(master),
      clock_(clock),
      body_(master, camera, clock, config_.camera_latency, config_.encoder_max_age),
      player_(std::make_unique<Player>(config_.table, config_.world, config_.actions, config_.player, model)),
      selector_(selector),
      agent_(agent),
      log_(log),
      supervisor_(config_.safety, config_.drives),
      policy_(kNumMdpStates) {
  if (agent_) {
    agent_->set_plan_before_choose(config_.planning.converge_at_decision);
    for (int s = 0; s < kNumMdpStates; ++s) policy_[s] = agent_->policy(MdpState{s});
  }
}

void Runner::start() {
  master_.set_enabled(true);
  master_.set_quick_stop(false);
  master_.start();
  if (log_) log_->push(LogLine(clock_.now(), "start").integer("drives", kAxes).number("period", config_.period));
}

SafetyInputs Runner::inputs(const Observation& obs) const {
  SafetyInputs in;
  in.time = obs.time;
  const BallReading& r = body_.camera();
  in.last_frame = r.last_frame;
  in.last_ball = r.last_ball;
  in.bus = master_.bus_state();
  in.transmit_failed = master_.stats().send_failures > send_failures_;
  for (int i = 0; i < kAxes; ++i) {
    const AxisFeedback& f = master_.axis(i).feedback();
    in.health[static_cast<std::size_t>(i)] = f.health;
    if (voltage_lost(f)) in.emergency_stop = true;
  }
  in.rods = obs.rods;
  return in;
}

void Runner::set_controller(RunnerController* controller) {
  if (controller_ && !controller) player_->reset();  // the Player starts a new episode
  controller_ = controller;
}

void Runner::switch_model(const MdpModel& model, AdpAgent* agent) {
  model_ = &model;
  kicks_done_ += player_->kicks();
  player_ = std::make_unique<Player>(config_.table, config_.world, config_.actions, config_.player, model);
  if (playing_) player_->reset();
  agent_ = agent;
  if (agent_) agent_->set_plan_before_choose(config_.planning.converge_at_decision);
  for (int s = 0; s < kNumMdpStates; ++s) policy_[s] = agent_ ? agent_->policy(MdpState{s}) : std::nullopt;
}

bool Runner::update(const Observation& obs) {
  if (controller_) {
    try {
      return controller_->update(obs, commands_);
    } catch (const std::exception& e) {
      ++stats_.player_errors;
      if (log_) log_->push(LogLine(obs.time, "error").text("what", e.what()));
      return false;
    }
  }
  try {
    if (player_->tick(obs, commands_)) {
      const MdpState s = player_->decision_state();
      selector_.perceive(decision_context(player_->world()));
      // a selector that decides across cycles: the rods hold until it answers
      std::optional<MdpAction> answer;
      if (auto* async = dynamic_cast<AsyncSelector*>(&selector_)) answer = async->poll(s, player_->mask());
      else answer = selector_.choose(s, player_->mask());
      if (!answer) return true;
      const MdpAction a = *answer;
      player_->decide(a);
      ++stats_.decisions;
      if (log_)
        log_->push(LogLine(obs.time, "decision")
                       .text("state", state_name(s))
                       .text("action", model_->action_name(a))
                       .text("module", module_name(player_->decision_module())));
    }
    for (const Transition& t : player_->transitions()) {
      selector_.observe(t);
      ++stats_.transitions;
      if (log_)
        log_->push(LogLine(obs.time, "transition")
                       .text("module", module_name(t.module))
                       .text("state", state_name(t.state))
                       .text("action", model_->action_name(t.action))
                       .text("next", state_name(t.next))
                       .number("duration", t.duration)
                       .integer("kicks", t.kicks)
                       .boolean("credited", t.credited));
    }
    player_->clear_transitions();
    if (std::optional<MdpState> goal = player_->terminal()) {
      const bool ours = *goal == kOpponentGoal;
      (ours ? stats_.goals_for : stats_.goals_against) += 1;
      if (log_) log_->push(LogLine(obs.time, "goal").text("for", ours ? "robot" : "opponent"));
      kicks_done_ += player_->kicks();
      player_->reset();  // the next episode starts when the ball is back
    }
    stats_.kicks = kicks_done_ + player_->kicks();
    return true;
  } catch (const std::exception& e) {
    ++stats_.player_errors;
    if (log_) log_->push(LogLine(obs.time, "error").text("what", e.what()));
    return false;
  }
}

void Runner::plan() {
  if (!agent_ || config_.planning.sweeps_per_cycle <= 0) return;
  if (!agent_->plan(PlanBudget::of_sweeps(config_.planning.sweeps_per_cycle))) return;
  // converged: which states' actions changed (the thesis's policy log)
  for (int s = 0; s < kNumMdpStates; ++s) {
    const std::optional<MdpAction> now = agent_->policy(MdpState{s});
    if (now == policy_[s]) continue;
    ++stats_.policy_changes;
    if (log_)
      log_->push(LogLine(clock_.now(), "policy")
                     .text("state", state_name(MdpState{s}))
                     .text("from", policy_[s] ? model_->action_name(*policy_[s]) : "none")
                     .text("to", now ? model_->action_name(*now) : "none")
                     .number("utility", agent_->utility(MdpState{s})));
    policy_[s] = now;
  }
}

void Runner::log_observation(const Observation& obs) {
  if (!log_ || !config_.log_observations) return;
  std::array<double, 2 * kRodsPerTeam> rods{};
  for (int i = 0; i < kRodsPerTeam; ++i) {
    rods[static_cast<std::size_t>(2 * i)] = obs.rods[i].slide;
    rods[static_cast<std::size_t>(2 * i + 1)] = obs.rods[i].angle;
  }
  LogLine line(obs.time, "obs");
  if (obs.ball) {
    const double ball[2] = {obs.ball->x, obs.ball->y};
    line.numbers("ball", ball);
  } else {
    line.null("ball");
  }
  line.numbers("rods", rods, 2).text("mode", player_->mode_name()).text("safety", safety_state_name(last_decision_.state));
  log_->push(line);
}

void Runner::cycle() {
  const Observation obs = body_.read();

  // the boot: the drives hold where they stand until every axis is enabled
  if (!playing_) {
    ++stats_.boot_cycles;
    if (master_.phase() == DriveMaster::Phase::Failed)
      throw std::runtime_error("the drives failed to boot: " + master_.failure());
    if (all_axes_ok(master_)) {
      playing_ = true;
      player_->reset();
      if (log_) log_->push(LogLine(obs.time, "playing").integer("boot_cycles", stats_.boot_cycles));
    } else if (stats_.boot_cycles > config_.boot_cycles) {
      std::string why;
      for (int i = 0; i < kAxes; ++i)
        why += std::string(i ? ", " : "") + master_.axis(i).config().name + " " +
               axis_health_name(master_.axis(i).health());
      throw std::runtime_error("the drives are not enabled after " + std::to_string(config_.boot_cycles) +
                               " cycles: " + why);
    }
    body_.write(hold_where(obs.rods));
    return;
  }

  ++stats_.cycles;
  const SafetyInputs in = inputs(obs);
  send_failures_ = master_.stats().send_failures;
  const bool fresh = update(obs);
  const SafetyState before = supervisor_.state();
  last_decision_ = supervisor_.supervise(fresh ? &commands_ : nullptr, in);
  if (last_decision_.state != before) {
    ++stats_.safety_events;
    if (log_)
      log_->push(LogLine(obs.time, "safety")
                     .text("from", safety_state_name(before))
                     .text("to", safety_state_name(last_decision_.state))
                     .text("cause", safety_cause_name(last_decision_.cause)));
  }
  // the ball gone from view (a goal, a hand, a stalled camera): whatever
  // module ran is dropped without a transition
  if (last_decision_.ball_unknown && !ball_unknown_) player_->abandon();
  ball_unknown_ = last_decision_.ball_unknown;
  master_.set_quick_stop(last_decision_.quick_stop);
  master_.set_enabled(last_decision_.enable);
  body_.write(last_decision_.commands);
  plan();
  log_observation(obs);
  if (recorder_) record(obs);
  stats_.played_seconds += config_.period;
}

void Runner::record(const Observation& obs) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  CycleRecord r;
  r.time = obs.time;
  r.frame_time = obs.ball ? obs.ball_time + config_.camera_latency : kNone;
  r.ball[0] = obs.ball ? obs.ball->x : kNone;
  r.ball[1] = obs.ball ? obs.ball->y : kNone;
  for (std::size_t i = 0; i < kRodsPerTeam; ++i) {
    const RodState& s = obs.rods[i];
    r.rods[i][0] = s.slide;
    r.rods[i][1] = s.angle;
    r.rods[i][2] = s.slide_velocity;
    r.rods[i][3] = s.angle_velocity;
    const RodCommand& c = last_decision_.commands[i];
    const double cmd[8] = {c.slide, c.angle, c.slide_speed, c.slide_accel, c.angle_speed, c.angle_accel,
                           c.force_limit, c.torque_limit};
    for (int k = 0; k < 8; ++k) r.commands[i][k] = cmd[k];
  }
  r.flags = last_decision_.enable && !last_decision_.quick_stop ? CycleRecord::kPlaying : 0;
  recorder_->record(r);
}

void Runner::run(const std::atomic<bool>& stop, double seconds, const std::function<void()>& between) {
  using namespace std::chrono;
  const bool real_time = clock_.real_time();
  const auto period = duration_cast<steady_clock::duration>(duration<double>(config_.period));
  auto next = steady_clock::now();
  const double start = stats_.played_seconds;
  // room for an hour of cycles: nothing allocates inside the cycle after this
  const std::size_t room = static_cast<std::size_t>(3600.0 / config_.period);
  stats_.cycle_seconds.reserve(stats_.cycle_seconds.size() + room);
  if (real_time) stats_.period_seconds.reserve(stats_.period_seconds.size() + room);
  std::optional<steady_clock::time_point> last;
  while (!stop.load() && (seconds < 0 || stats_.played_seconds - start < seconds - 1e-9)) {
    const auto t0 = steady_clock::now();
    if (real_time && last) stats_.period_seconds.push_back(duration<double>(t0 - *last).count());
    last = t0;
    cycle();
    const double work = duration<double>(steady_clock::now() - t0).count();
    stats_.cycle_seconds.push_back(work);
    if (between) between();
    if (!real_time) continue;
    next += period;
    const auto now = steady_clock::now();
    if (now > next) {
      ++stats_.overruns;
      next = now;  // late: keep the period from here, do not catch up
    } else {
      std::this_thread::sleep_until(next);
    }
  }
}

bool Runner::all_disabled() const {
  for (int a = 0; a < kAxes; ++a) {
    const cia402::State s = master_.axis(a).feedback().state;
    if (s != cia402::State::SwitchOnDisabled && s != cia402::State::Fault && s != cia402::State::NotReadyToSwitchOn)
      return false;
  }
  return true;
}

void Runner::stop_rods(int max_cycles, const std::function<void()>& between) {
  master_.set_quick_stop(true);
  for (int i = 0; i < max_cycles; ++i) {
    const Observation obs = body_.read();
    const RodCommands hold = hold_where(obs.rods);
    bool stopped = true;
    for (int a = 0; a < kAxes; ++a) {
      const cia402::State s = master_.axis(a).feedback().state;
      if (s == cia402::State::OperationEnabled) stopped = false;
    }
    if (stopped || i >= 2) master_.set_enabled(false);
    body_.write(hold);
    if (between) between();
    if (clock_.real_time()) std::this_thread::sleep_for(std::chrono::duration<double>(config_.period));
    if (stopped && !master_.enabled() && all_disabled()) break;
  }
  playing_ = false;
  if (log_) {
    log_->push(LogLine(clock_.now(), "stopped")
                   .integer("cycles", stats_.cycles)
                   .integer("goals_for", stats_.goals_for)
                   .integer("goals_against", stats_.goals_against));
    log_->flush();
  }
}

}  // namespace kicker
