#include "kicker/agents/planning/playout.h"

#include <algorithm>
#include <stdexcept>

#include "kicker/env/opponents/registry.h"

namespace kicker {

std::shared_ptr<OpponentPolicy> make_reaction(const std::string& name, const PlanningModel& model) {
  if (name == "hold") return std::make_shared<HoldCentered>();
  OpponentProfile profile;
  if (is_scripted_opponent(name)) profile = OpponentProfile::load(model.opponents_dir / (name + ".json"));
  try {
    return make_opponent(name, profile, model.sim.table, model.world, model.actions);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("planner: reaction '" + name + "' is neither hold nor an opponent of the registry");
  }
}

PlayoutWorker::PlayoutWorker(const PlanningModel& model, const MdpModel& mdp, const PlannerConfig& config)
    : config_(config), sim_(model.sim),
      player_(sim_.table(), model.world, model.actions, model.player, mdp) {
  for (const std::string& name : config.reactions) reactions_.push_back(make_reaction(name, model));
}

std::optional<PlanningNode> PlayoutWorker::root(const DecisionContext& c, MdpState state) {
  if (!c.ball_known) return std::nullopt;
  const TableConfig& t = sim_.table();
  sim_.reset(config_.seed);
  PlanningNode n;
  n.state = state;
  for (int i = 0; i < kRodsPerTeam; ++i) {
    const RodRole role = static_cast<RodRole>(i);
    sim_.place_rod(Team::Robot, role, c.rods[i].slide, c.rods[i].angle);
    n.hold[i].slide = c.rods[i].slide;
    n.hold[i].angle = c.rods[i].angle;
  }
  // the ball where the robot estimates it, rolling (no slip) as estimated
  const double wall_x = 0.5 * t.field.length - t.ball.radius, wall_y = 0.5 * t.field.width - t.ball.radius;
  const double x = std::clamp(c.ball.x, -wall_x, wall_x), y = std::clamp(c.ball.y, -wall_y, wall_y);
  const double r = t.ball.radius, vx = c.ball_velocity.x, vy = c.ball_velocity.y;
  sim_.place_ball({x, y, t.rest_height(x, y)}, {vx, vy, 0}, {-vy / r, vx / r, 0});
  n.root = true;
  n.sim = sim_.save();
  return n;
}

void PlayoutWorker::cycle(const RodCommands& commands) {
  sim_.write(commands);
  ++cycles_;
}

void PlayoutWorker::leaf_facts(PlayoutResult& r) const {
  r.ball_x = sim_.ball().position.x;
  r.controller = player_.world().situation().controller;
}

bool PlayoutWorker::settle(const PlanningNode& node, OpponentPolicy& reaction, std::uint64_t key) {
  player_.reset();
  const std::optional<Module> module = module_of(node.state);
  for (const Settled& s : settled_) {
    if (s.key != key) continue;
    // replayed: the Player and the reaction are given what they were given
    // the first time, and the simulator is where it ended
    // (the settle's last tick, when the Player waited, had no cycle after it)
    const std::size_t watch = static_cast<std::size_t>(config_.watch_cycles), pre = s.opponent_settle;
    RodCommands opponent{};
    for (std::size_t i = 0; i < pre; ++i) {
      opponent = s.incoming[i];
      reaction.act(s.view[i], opponent);
    }
    for (std::size_t i = 0; i < s.robot.size(); ++i) {
      if (i < watch) {
        player_.watch(s.robot[i]);
      } else {
        if (i == watch && module) player_.start_in(module_start_set(*module));
        player_.tick(s.robot[i], commands_);
      }
      if (pre + i < s.view.size()) {
        opponent = s.incoming[pre + i];
        reaction.act(s.view[pre + i], opponent);
      }
    }
    if (s.robot.size() <= watch && module) player_.start_in(module_start_set(*module));
    commands_ = s.commands;
    sim_.restore(s.end);
    return s.waiting;
  }
  sim_.restore(node.sim);
  Settled s;
  s.key = key;
  auto step = [&](const RodCommands& commands) {
    s.view.push_back(sim_.opponent_view());
    s.incoming.push_back(sim_.opponent_commands());
    cycle(commands);
  };
  if (node.root && config_.opponent_settle_cycles > 0) {
    // the reaction settles the rods the robot cannot see, the ball held as
    // estimated; then the root again (its ball, time and camera, which saw
    // none of this) with the opponent's rods where they settled
    const BallState ball = sim_.ball();
    for (int i = 0; i < config_.opponent_settle_cycles; ++i) {
      sim_.place_ball(ball.position, ball.velocity, ball.angular_velocity);
      step(node.hold);
    }
    const RodStates settled = sim_.rods(Team::Opponent);
    sim_.restore(node.sim);
    for (int i = 0; i < kRodsPerTeam; ++i)
      sim_.place_rod(Team::Opponent, static_cast<RodRole>(i), settled[static_cast<std::size_t>(i)].slide,
                     settled[static_cast<std::size_t>(i)].angle);
    s.opponent_settle = static_cast<std::size_t>(config_.opponent_settle_cycles);
  }
  for (int i = 0; i < config_.watch_cycles; ++i) {
    s.robot.push_back(sim_.read());
    player_.watch(s.robot.back());
    step(node.hold);
  }
  if (module) player_.start_in(module_start_set(*module));
  bool waiting = false;
  for (int i = 0; i < config_.settle_cycles && !waiting; ++i) {
    s.robot.push_back(sim_.read());
    waiting = player_.tick(s.robot.back(), commands_);
    if (!waiting) step(commands_);
    if (player_.terminal() || sim_.goal() != GoalEvent::None) break;
  }
  s.waiting = waiting;
  s.commands = commands_;
  s.end = sim_.save();
  settled_.push_back(std::move(s));
  return waiting;
}

PlayoutResult PlayoutWorker::play(const PlanningNode& node, MdpAction action, int reaction, std::uint64_t seed,
                                  std::uint64_t settle_key) {
  if (reaction < 0 || reaction >= reactions()) throw std::out_of_range("PlayoutWorker::play: no such reaction");
  PlayoutResult r;
  OpponentPolicy& h = *reactions_[static_cast<std::size_t>(reaction)];
  sim_.set_opponent(reactions_[static_cast<std::size_t>(reaction)]);
  h.reset(seed);

  // the Player watches the ball with the rods held, then reaches its decision
  const bool waiting = settle(node, h, settle_key);
  if (!waiting || !player_.mask().test(action)) {
    leaf_facts(r);
    return r;
  }
  r.played = true;
  player_.decide(action);
  player_.clear_transitions();
  const double t0 = sim_.time();
  for (;;) {
    const bool decision = player_.tick(sim_.read(), commands_);
    // the robot's action ended: in the opponent's control or a goal
    for (const Transition& t : player_.transitions()) {
      if (t.credited) continue;
      const Outcome o = outcome_of(t.next);
      if (o == Outcome::RobotControl) continue;
      r.outcome = o;
      r.end_state = t.next;
      break;
    }
    if (r.outcome != Outcome::Undecided) break;
    if (decision) {
      r.outcome = Outcome::RobotControl;
      r.end_state = player_.decision_state();
      r.next = PlanningNode{sim_.save(), commands_, player_.decision_state()};
      r.next_mask = OwnedMask(player_.mask());
      break;
    }
    cycle(commands_);
    if (sim_.goal() != GoalEvent::None) {
      r.outcome = sim_.goal() == GoalEvent::RobotScored ? Outcome::GoalFor : Outcome::GoalAgainst;
      r.end_state = r.outcome == Outcome::GoalFor ? kOpponentGoal : kOwnGoal;
      break;
    }
    if (sim_.ball_out_of_play() || sim_.time() - t0 >= config_.horizon) break;
  }
  r.seconds = sim_.time() - t0;
  leaf_facts(r);
  return r;
}

}  // namespace kicker
