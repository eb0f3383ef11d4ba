#include "kicker/env/gym/mdp_env.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "kicker/env/opponents/registry.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

MdpEnvConfig MdpEnvConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node n = doc.root();
  MdpEnvConfig c;
  c.sim = SimConfig::load(n.file_path("sim"));
  c.world = WorldModelConfig::load(n.file_path("world"));
  c.actions = ActionConfig::load(n.file_path("actions"));
  c.player = PlayerConfig::load(n.file_path("player"));
  std::string form = n.string("dribble");
  std::optional<DribbleForm> f = dribble_form_from_name(form);
  if (!f) n.fail("dribble", "'" + form + "' is not combined, single or targetlist");
  c.dribble = *f;
  c.opponent = n.string("opponent");
  c.opponents_dir = n.file_path("opponents_dir");
  c.episode_seconds = n.positive("episode_seconds");
  c.stall_seconds = n.positive("stall_seconds");
  c.goal_confirm_seconds = n.number("goal_confirm_seconds", 0.0, 10.0);
  JsonConfig::Node r = n.at("rewards");
  c.goal_reward = r.number("opponent_goal", -1e3, 1e3);
  c.own_goal_reward = r.number("own_goal", -1e3, 1e3);
  c.step_reward = r.number("step", -1e3, 1e3);
  JsonConfig::Node s = n.at("serve");
  std::string mode = s.string("mode");
  std::optional<ServeMode> m = serve_mode_from_name(mode);
  if (!m) s.fail("mode", "'" + mode + "' is not throw_in, pass_to_attacker or pass_from_defender");
  c.serve.mode = *m;
  auto x = s.numbers<2>("x_range", -0.6, 0.6);
  auto y = s.numbers<2>("y_range", -0.34, 0.34);
  auto v = s.numbers<2>("speed_range", 0.0, 10.0);
  c.serve.x_lo = x[0];
  c.serve.x_hi = x[1];
  c.serve.y_lo = y[0];
  c.serve.y_hi = y[1];
  c.serve.speed_lo = v[0];
  c.serve.speed_hi = v[1];
  c.serve.at_rod_fraction = s.number("at_rod_fraction", 0.0, 1.0);
  JsonConfig::Node p = s.at("pass_to_attacker");
  c.serve.pass_release_gap = p.number("release_gap", 0.0, 0.1);
  c.serve.pass_y_margin = p.number("y_margin", 0.0, 0.1);
  auto pv = p.numbers<2>("speed_range", 0.01, 10.0);
  if (pv[0] > pv[1]) p.fail("speed_range", "needs lo <= hi");
  c.serve.pass_speed_lo = pv[0];
  c.serve.pass_speed_hi = pv[1];
  JsonConfig::Node a = s.at("after_possession");
  c.serve.restart_dx = a.number("dx", 0.0, 0.1);
  c.serve.restart_y_margin = a.number("y_margin", 0.0, 0.1);
  JsonConfig::Node d = s.at("pass_from_defender");
  c.serve.defender_release_gap = d.number("release_gap", 0.0, 0.05);
  c.serve.defender_y_margin = d.number("y_margin", 0.0, 0.1);
  auto dv = d.numbers<2>("speed_range", 0.01, 10.0);
  if (dv[0] > dv[1]) d.fail("speed_range", "needs lo <= hi");
  c.serve.defender_speed_lo = dv[0];
  c.serve.defender_speed_hi = dv[1];
  doc.finish();
  return c;
}

const char* serve_mode_name(ServeMode m) {
  switch (m) {
    case ServeMode::ThrowIn: return "throw_in";
    case ServeMode::PassToAttacker: return "pass_to_attacker";
    case ServeMode::PassFromDefender: return "pass_from_defender";
  }
  return "?";
}

std::optional<ServeMode> serve_mode_from_name(const std::string& name) {
  for (ServeMode m : {ServeMode::ThrowIn, ServeMode::PassToAttacker, ServeMode::PassFromDefender})
    if (name == serve_mode_name(m)) return m;
  return std::nullopt;
}

OpponentFactory default_opponent_factory() {
  return [](const MdpEnvConfig& c) -> std::shared_ptr<OpponentPolicy> {
    OpponentProfile profile;
    if (is_scripted_opponent(c.opponent)) profile = OpponentProfile::load(c.opponents_dir / (c.opponent + ".json"));
    return make_opponent(c.opponent, profile, c.sim.table, c.world, c.actions);
  };
}

MdpEnv::MdpEnv(const MdpEnvConfig& config, OpponentFactory factory)
    : config_(config), model_(config.dribble), sim_(config.sim),
      trace_(std::getenv("KICKER_PLAYER_TRACE") != nullptr) {
  player_ = std::make_unique<Player>(sim_.table(), config_.world, config_.actions, config_.player, model_);
  if (!factory) factory = default_opponent_factory();
  opponent_ = factory(config_);
  sim_.set_opponent(opponent_);
}

MdpEnv::~MdpEnv() = default;

std::string_view MdpEnv::state_name(int id) const {
  if (id < 0 || id >= kNumMdpStates) throw std::out_of_range("MdpEnv: no state " + std::to_string(id));
  return kicker::state_name(MdpState{id});
}

std::string_view MdpEnv::action_name(int id) const {
  if (!model_.valid(MdpAction{id})) throw std::out_of_range("MdpEnv: no action " + std::to_string(id));
  return model_.action_name(MdpAction{id});
}

void serve_ball(const MdpEnvConfig::Serve& s, std::mt19937_64& rng, SimTable& sim) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const TableConfig& t = sim.table();
  if (s.at_rod_fraction > 0 && u(rng) < s.at_rod_fraction) {
    // at rest in a robot rod's control range, where one of its figures reaches
    RodRole rod = static_cast<RodRole>(std::min(kRodsPerTeam - 1, static_cast<int>(u(rng) * kRodsPerTeam)));
    const RodTypeConfig& rt = t.rod_type(rod);
    int f = std::min(rt.figures - 1, static_cast<int>(u(rng) * rt.figures));
    double y = figure_y(t, rod, f, 0.0) + (2 * u(rng) - 1) * rt.travel;
    const double wall = 0.5 * t.field.width - t.ball.radius;
    y = std::clamp(y, -wall, wall);
    double x = rod_x(t, Team::Robot, rod) + (2 * u(rng) - 1) * (t.bands.lock_outer - 0.005);
    sim.place_ball({x, y, t.rest_height(x, y)});
    return;
  }
  const double r = t.ball.radius;
  if (s.mode == ServeMode::PassToAttacker) {
    // from just in front of the opponent attacker, out of its figures'
    // reach, rolling along +x to the robot's attacker, inside the reach of
    // its figures
    std::array<double, 2> reach = figures_y_reach(t, RodRole::Attacker, s.pass_y_margin);
    double x = rod_x(t, Team::Opponent, RodRole::Attacker) + rod_reach(t) + s.pass_release_gap;
    double y = reach[0] + (reach[1] - reach[0]) * u(rng);
    double v = s.pass_speed_lo + (s.pass_speed_hi - s.pass_speed_lo) * u(rng);
    sim.place_ball({x, y, r}, {v, 0, 0}, {0, v / r, 0});
    return;
  }
  if (s.mode == ServeMode::PassFromDefender) {
    // from just in front of the opponent defender (its forward is -x), out
    // of its figures' reach, rolling along -x to the robot's attacker,
    // inside the reach of its figures
    std::array<double, 2> reach = figures_y_reach(t, RodRole::Attacker, s.defender_y_margin);
    double x = rod_x(t, Team::Opponent, RodRole::Defender) - rod_reach(t) - s.defender_release_gap;
    double y = reach[0] + (reach[1] - reach[0]) * u(rng);
    double v = s.defender_speed_lo + (s.defender_speed_hi - s.defender_speed_lo) * u(rng);
    sim.place_ball({x, y, r}, {-v, 0, 0}, {0, -v / r, 0});
    return;
  }
  double x = s.x_lo + (s.x_hi - s.x_lo) * u(rng);
  double y = s.y_lo + (s.y_hi - s.y_lo) * u(rng);
  double v = s.speed_lo + (s.speed_hi - s.speed_lo) * u(rng);
  double a = 2 * M_PI * u(rng);
  double vx = v * std::cos(a), vy = v * std::sin(a);
  sim.place_ball({x, y, r}, {vx, vy, 0}, {-vy / r, vx / r, 0});
}

void restart_ball(const MdpEnvConfig::Serve& s, std::mt19937_64& rng, SimTable& sim, PossessionZone to) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const TableConfig& t = sim.table();
  std::array<double, 2> reach = figures_y_reach(t, to.rod, s.restart_y_margin);
  Vec2 own{t.rod_type(to.rod).x + s.restart_dx, reach[0] + (reach[1] - reach[0]) * u(rng)};
  Vec2 p = to.team == Team::Robot ? own : mirror(own);
  sim.place_ball({p.x, p.y, t.rest_height(p.x, p.y)});
}

// the ball into play (serve_ball)
void MdpEnv::serve() {
  serve_ball(config_.serve, rng_, sim_);
  last_progress_ = sim_.time();
  possession_.reset();
}

bool MdpEnv::enforce_possession() {
  const PossessionRule& rule = config_.player.possession;
  if (!rule.enabled) return false;
  possession_.update(sim_.table(), sim_.time(), sim_.ball().position.x);
  std::optional<PossessionZone> z = possession_.zone();
  if (!z) return false;
  const double held = possession_.held(sim_.time());
  if (z->team == Team::Robot) longest_possession_ = std::max(longest_possession_, held);
  if (held < possession_limit(rule, *z)) return false;
  const PossessionZone to = possession_given_to(*z);
  if (trace_)
    std::fprintf(stderr, "[mdp_env %.2f] %s held the ball %.2f s at its %s: given to the %s's %s\n", sim_.time(),
                 z->team == Team::Robot ? "robot" : "opponent", held, rod_role_name(z->rod),
                 to.team == Team::Robot ? "robot" : "opponent", rod_role_name(to.rod));
  if (z->team == Team::Robot) {
    ++possession_lost_;
    player_->concede(opponent_state(to.rod));
  } else {
    ++possession_won_;
    player_->abandon();
  }
  restart_ball(config_.serve, rng_, sim_, to);
  last_progress_ = sim_.time();
  possession_.reset();
  return true;
}

// plays on (the rods as the Player left them) until the simulation has a
// goal, the ball is out of play, or goal_confirm_seconds have passed
bool MdpEnv::goal_confirmed() {
  const GoalEvent want = *player_->terminal() == kOpponentGoal ? GoalEvent::RobotScored : GoalEvent::OpponentScored;
  const double t0 = sim_.time();
  while (sim_.goal() == GoalEvent::None && !sim_.ball_out_of_play() &&
         sim_.time() - t0 < config_.goal_confirm_seconds) {
    sim_.write(commands_);
    if (on_cycle_) on_cycle_(sim_);
  }
  return sim_.goal() == want;
}

std::pair<int, MdpInfo> MdpEnv::reset(std::uint64_t seed) { return start(seed, nullptr); }

std::pair<int, MdpInfo> MdpEnv::reset(std::uint64_t seed, const BallPlacement& placement) {
  return start(seed, &placement);
}

std::pair<int, MdpInfo> MdpEnv::start(std::uint64_t seed, const BallPlacement* placement) {
  rng_.seed(seed);
  overruled_ = 0;
  dead_seconds_ = 0;
  possession_lost_ = possession_won_ = 0;
  longest_possession_ = 0;
  sim_.reset(rng_());
  opponent_->reset(rng_());
  player_->reset();
  commands_ = RodCommands{};
  if (placement) {
    apply_placement(*placement, sim_);
    // the Player watches the ball first, the robot's rods held as placed
    RodCommands hold{};
    const RodStates rods = sim_.rods(Team::Robot);
    for (int i = 0; i < kRodsPerTeam; ++i) {
      hold[i].slide = rods[i].slide;
      hold[i].angle = rods[i].angle;
    }
    for (int i = 0; i < placement->watch_cycles; ++i) {
      player_->watch(sim_.read());
      sim_.write(hold);
      if (on_cycle_) on_cycle_(sim_);
    }
    if (placement->start_in) player_->start_in(*placement->start_in);
    last_progress_ = sim_.time();
  } else {
    serve();
  }
  MdpStepResult r;
  play(r);
  // an episode that ended before its first decision is served again (a
  // placement's transitions are kept)
  std::vector<Transition> before;
  while (r.terminated || r.truncated) {
    if (placement) before.insert(before.end(), r.info.transitions.begin(), r.info.transitions.end());
    sim_.reset(rng_());
    player_->reset();
    serve();
    r = MdpStepResult{};
    play(r);
  }
  if (!before.empty()) r.info.transitions.insert(r.info.transitions.begin(), before.begin(), before.end());
  return {r.observation, std::move(r.info)};
}

MdpStepResult MdpEnv::step(int action) {
  if (player_->terminal()) throw std::logic_error("MdpEnv::step: the episode is over; call reset()");
  if (!player_->awaiting_decision()) throw std::logic_error("MdpEnv::step: call reset() first");
  if (!model_.valid(MdpAction{action}))
    throw std::invalid_argument("MdpEnv::step: action " + std::to_string(action) + " is out of range [0, " +
                                std::to_string(model_.num_actions()) + ")");
  player_->decide(MdpAction{action});  // throws when the mask does not allow it
  MdpStepResult r;
  play(r);
  return r;
}

void MdpEnv::play(MdpStepResult& r) {
  player_->clear_transitions();
  for (;;) {
    bool decision = player_->tick(sim_.read(), commands_);
    if (decision) break;
    if (player_->terminal()) {
      if (goal_confirmed()) {
        r.terminated = true;
        break;
      }
      if (trace_)
        std::fprintf(stderr, "[mdp_env %.2f] goal overruled: ball at (%.3f, %.3f, %.3f)\n", sim_.time(),
                     sim_.ball().position.x, sim_.ball().position.y, sim_.ball().position.z);
      ++overruled_;
      player_->overrule_goal();
      serve();
      continue;
    }
    sim_.write(commands_);
    if (on_cycle_) on_cycle_(sim_);
    if (enforce_possession()) continue;
    if (sim_.time() >= config_.episode_seconds) {
      r.truncated = true;
      break;
    }
    // a ball at rest that the robot does not control (nobody plays it), or
    // out of play: served again
    BallState b = sim_.ball();
    const bool at_rest = std::hypot(b.velocity.x, b.velocity.y) < sim_.table().speed_classes.still;
    const bool robots = player_->world().situation().controller == Controller::Robot;
    if (!at_rest || robots) last_progress_ = sim_.time();
    const bool out = sim_.ball_out_of_play();
    if (out || sim_.time() - last_progress_ > config_.stall_seconds) {
      if (trace_)
        std::fprintf(stderr, "[mdp_env %.2f] serve again: ball %s at (%.3f, %.3f, %.3f)\n", sim_.time(),
                     out ? "out of play" : "at rest, not the robot's", b.position.x, b.position.y, b.position.z);
      if (!out) dead_seconds_ += sim_.time() - last_progress_;
      player_->abandon();
      serve();
    }
  }
  r.info.transitions = player_->transitions();
  for (const Transition& t : r.info.transitions) {
    if (t.credited) continue;
    if (t.next == kOpponentGoal) r.reward += config_.goal_reward;
    else if (t.next == kOwnGoal) r.reward += config_.own_goal_reward;
    else r.reward += config_.step_reward;
  }
  // a goal with no module running enters the goal state too
  if (player_->terminal() && (r.info.transitions.empty() || r.info.transitions.back().next != *player_->terminal())) {
    r.reward += *player_->terminal() == kOpponentGoal ? config_.goal_reward : config_.own_goal_reward;
  }
  if (player_->terminal()) {
    r.observation = player_->terminal()->id;
    r.info.goals_for = *player_->terminal() == kOpponentGoal;
    r.info.goals_against = *player_->terminal() == kOwnGoal;
  } else {
    r.observation = player_->decision_state().id;
    r.info.action_mask = player_->mask();
    r.info.module = player_->decision_module();
  }
  r.info.sim_seconds = sim_.time();
  r.info.kicks = player_->kicks();
  r.info.goals_overruled = overruled_;
  r.info.dead_seconds = dead_seconds_;
  r.info.possession_lost = possession_lost_;
  r.info.possession_won = possession_won_;
  r.info.longest_possession = longest_possession_;
}

}  // namespace kicker
