#include "kicker/env/opponents/scripted_opponent.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kicker/env/world/geometry.h"

namespace kicker {

const char* play_name(Play p) {
  switch (p) {
    case Play::Default: return "Default";
    case Play::Block: return "Block";
    case Play::SoftBlock: return "SoftBlock";
    case Play::BlockAt: return "BlockAt";
    case Play::Clear: return "Clear";
    case Play::LockFast: return "LockFast";
    case Play::LockSlow: return "LockSlow";
    case Play::Shoot: return "Shoot";
    case Play::Pass: return "Pass";
    case Play::BackTap: return "BackTap";
    case Play::ShortBack: return "ShortBack";
    case Play::Hold: return "Hold";
  }
  return "?";
}

// every atomic action one rod may run, built once
struct ScriptedOpponent::RodActions {
  RodActions(RodRole r, const ActionConfig& c)
      : def(r, c), block(r, c), soft(r, c, true), at(r, c, 0.0), clear(r, c), lock_fast(r, c),
        lock_slow(r, c),
        shoot{Kick(r, c, KickSpeed::Fast, KickDirection::Forward),
              Kick(r, c, KickSpeed::Fast, KickDirection::Left),
              Kick(r, c, KickSpeed::Fast, KickDirection::Right)},
        pass(r, c, KickSpeed::Slow, KickDirection::Forward),
        back_tap(r, c, c.kick.slow_speed, c.kick.slow_torque),
        short_back{LockedPass(r, c, LockedPass::Kind::ShortBack, PassDirection::Left),
                   LockedPass(r, c, LockedPass::Kind::ShortBack, PassDirection::Right)},
        hold(r) {}
  DefaultAction def;
  Block block, soft;
  BlockAtPos at;
  Clear clear;
  LockFast lock_fast;
  LockSlow lock_slow;
  std::array<Kick, 3> shoot;
  Kick pass;
  BackTap back_tap;
  std::array<LockedPass, 2> short_back;  // by PassDirection
  DoNothing hold;
};

namespace {
WorldModelConfig perceiving(WorldModelConfig c, double position_error) {
  // the filter expects the player's own error, so it does not take every
  // blurred frame for a kick
  c.filter.measurement_sigma = std::max(c.filter.measurement_sigma, position_error);
  return c;
}
}  // namespace

ScriptedOpponent::ScriptedOpponent(const char* name, const TableConfig& table,
                                   const WorldModelConfig& world, const ActionConfig& actions,
                                   const OpponentProfile& profile, std::uint64_t player_seed)
    : name_(name), table_(table), world_config_(world), base_actions_(actions), actions_(actions),
      profile_(profile), player_seed_(player_seed), skills_(profile.skills),
      world_(table, perceiving(world, profile.skills.position_error)) {
  apply_skills();
  reset(0);
}

ScriptedOpponent::~ScriptedOpponent() = default;

void ScriptedOpponent::apply_skills() {
  actions_ = base_actions_;
  actions_.kick.fast_speed = skills_.shot_speed;
  actions_.kick.fast_torque = profile_.shot.torque;
  actions_.kick.slow_speed = profile_.pass.speed;
  actions_.kick.slow_torque = profile_.pass.torque;
  world_ = WorldModel(table_, perceiving(world_config_, skills_.position_error));
}

void ScriptedOpponent::set_player(int index) {
  player_ = index;
  skills_ = profile_.skills;
  if (index >= 0 && profile_.skill_ranges)
    skills_ = draw_skills(*profile_.skill_ranges,
                          player_seed_ + static_cast<std::uint64_t>(index) * 0x9e3779b97f4a7c15ULL,
                          profile_.skills.error_time);
  apply_skills();
  // the new player starts with an empty delay line (the next reset starts his episode)
  head_ = 0;
  stored_ = 0;
  on_new_player();
}

void ScriptedOpponent::reset(std::uint64_t seed) {
  // the end of an episode: the player still sees what happened during his
  // reaction delay (a goal scored against him, say) before the new one
  const int n = static_cast<int>(ring_.size());
  const int pending = std::min(skills_.reaction_delay_cycles, stored_ - 1);
  for (int k = pending - 1; k >= 0; --k) {
    const Observation& late = ring_[(head_ - k + n) % n];
    perceive(late, late);
  }
  rng_.seed(seed);
  world_.reset();
  head_ = 0;
  stored_ = 0;
  seen_ = Observation{};
  error_ = {};
  error_started_ = false;
  error_frame_ = -1;
  alternate_ = 0;
  last_ = RodCommands{};
  for (int r = 0; r < kRodsPerTeam; ++r) {
    // his actions afresh, as the robot's Player's: what an atomic action
    // remembers belongs to one episode (what he learned of the robot, the
    // Dynamic model's memory, is on_reset()'s to keep)
    rods_[r] = std::make_unique<RodActions>(static_cast<RodRole>(r), actions_);
    current_[r] = RodChoice{};
    active_[r] = &rods_[r]->def;
    active_[r]->reset();
    status_[r] = ActionStatus::Running;
  }
  on_reset();
}

void ScriptedOpponent::perceive(const Observation& late, const Observation& now_view) {
  seen_.time = now_view.time;
  seen_.rods = now_view.rods;  // his own hands: no delay
  seen_.ball_time = late.ball_time;
  seen_.opponent_rods = late.opponent_rods;
  seen_.ball = late.ball;
  if (skills_.position_error > 0) {
    // a Gauss-Markov error: stationary σ = position_error, correlated over error_time
    std::normal_distribution<double> unit(0.0, 1.0);
    const double rho = skills_.error_time > 0 ? std::exp(-period_ / skills_.error_time) : 0.0;
    const double kick = std::sqrt(1 - rho * rho) * skills_.position_error;
    if (!error_started_) {
      error_ = {unit(rng_) * skills_.position_error, unit(rng_) * skills_.position_error};
      error_started_ = true;
    } else if (late.ball_time != error_frame_) {  // one error per frame, however often it is seen
      error_.x = rho * error_.x + kick * unit(rng_);
      error_.y = rho * error_.y + kick * unit(rng_);
    }
    error_frame_ = late.ball_time;
    if (seen_.ball) {
      seen_.ball->x += error_.x;
      seen_.ball->y += error_.y;
    }
  }
  world_.update(seen_);
  observe(seen_);
}

double ScriptedOpponent::robot_x(RodRole r) const { return rod_x(table_, Team::Opponent, r); }

bool ScriptedOpponent::guards(RodRole r) const {
  return own_x(r) < world_.ball().x - table_.bands.lock_outer;
}

bool ScriptedOpponent::can_reach(RodRole r, double y) const {
  const int f = figure_for(table_, r, y);
  const double fy = figure_y(table_, r, f, slide_for(table_, r, f, y));
  return std::abs(fy - y) <= 0.5 * (table_.figure.width + table_.ball.radius);
}

std::optional<RodRole> ScriptedOpponent::arriving_rod() const {
  std::optional<RodRole> best;
  double best_t = actions_.block.horizon;
  for (int i = 0; i < kRodsPerTeam; ++i) {
    RodRole r = static_cast<RodRole>(i);
    std::optional<double> t = world_.time_to_x(own_x(r));
    if (!t || *t < 0 || *t > best_t) continue;
    best_t = *t;
    best = r;
  }
  return best;
}

bool ScriptedOpponent::ready_to_kick(RodRole rod, bool flicker, RodChoice& c) const {
  const int r = static_cast<int>(rod);
  const Situation& s = world_.situation();
  const RodChoice& prev = current_[r];
  const bool running = status_[r] == ActionStatus::Running;
  if (flicker) {
    c = prev;
    return false;
  }
  if ((prev.play == Play::ShortBack || prev.play == Play::BackTap) && running) {
    c = prev;  // the manoeuvre goes on
    return false;
  }
  const bool pressing = prev.play == Play::LockFast && running;
  if (world_.band(rod) == Band::NegativeLock) {
    const double y = world_.ball().y;
    const bool mouth = std::abs(y) < 0.5 * table_.field.goal_width + table_.ball.radius;
    if (rod != RodRole::Goalkeeper || !mouth) {
      c = RodChoice{Play::BackTap};  // back to the rod behind, or off the end wall
    } else if (s.locked) {
      // in front of the own goal: along the rod, away from the middle
      c = RodChoice{Play::ShortBack};
      c.y = y >= 0 ? 1.0 : -1.0;
    } else {
      c = RodChoice{pressing ? Play::LockFast : Play::LockSlow};
    }
    return false;
  }
  if (s.locked || s.speed == SpeedClass::Still) return true;
  c = RodChoice{pressing ? Play::LockFast : Play::LockSlow};
  return false;
}

double ScriptedOpponent::fold(double y) const {
  const double half = 0.5 * table_.field.width - table_.ball.radius;
  for (int k = 0; k < 4 && std::abs(y) > half; ++k) y = y > half ? 2 * half - y : -2 * half - y;
  return std::clamp(y, -half, half);
}

KickDirection ScriptedOpponent::shot_direction() {
  KickDirection d = KickDirection::Forward;
  switch (profile_.shot.habit) {
    case ShotHabit::Forward: d = KickDirection::Forward; break;
    case ShotHabit::Left: d = KickDirection::Left; break;
    case ShotHabit::Right: d = KickDirection::Right; break;
    case ShotHabit::Alternate: d = (alternate_++ % 2) == 0 ? KickDirection::Left : KickDirection::Right; break;
    case ShotHabit::Random:
      d = static_cast<KickDirection>(std::uniform_int_distribution<int>(0, 2)(rng_));
      break;
  }
  if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) >= skills_.accuracy)
    d = static_cast<KickDirection>(std::uniform_int_distribution<int>(0, 2)(rng_));
  return d;
}

AtomicAction& ScriptedOpponent::action_for(int r, const RodChoice& c) {
  RodActions& a = *rods_[r];
  switch (c.play) {
    case Play::Default: return a.def;
    case Play::Block: return a.block;
    case Play::SoftBlock: return a.soft;
    case Play::BlockAt: a.at.set_position(c.y); return a.at;
    case Play::Clear: return a.clear;
    case Play::LockFast: return a.lock_fast;
    case Play::LockSlow: return a.lock_slow;
    case Play::Shoot: return a.shoot[static_cast<int>(c.direction)];
    case Play::Pass: return a.pass;
    case Play::BackTap: return a.back_tap;
    case Play::ShortBack: return a.short_back[c.y > 0 ? 0 : 1];
    case Play::Hold: return a.hold;
  }
  return a.def;
}

const char* ScriptedOpponent::action_name(RodRole r) const {
  return active_[static_cast<int>(r)]->name();
}

void ScriptedOpponent::act(const Observation& view, RodCommands& commands) {
  // the delay line: the newest view in ring_[head_]
  const int n = static_cast<int>(ring_.size());
  head_ = (head_ + 1) % n;
  ring_[head_] = view;
  stored_ = std::min(stored_ + 1, n);
  if (stored_ > 1) {
    const double dt = view.time - ring_[(head_ - 1 + n) % n].time;
    if (dt > 0) period_ = dt;
  }
  const int delay = std::min(skills_.reaction_delay_cycles, stored_ - 1);
  const Observation& late = ring_[(head_ - delay + n) % n];

  perceive(late, view);

  RodChoices next = current_;
  select(next);
  // every action writes its rod's command; DoNothing (Hold) keeps the last
  // one, whatever the caller passed in
  commands = last_;
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodChoice& c = next[r];
    const bool same = c.play == current_[r].play &&
                      (c.play != Play::Shoot || c.direction == current_[r].direction);
    AtomicAction& a = action_for(r, c);
    if (!same || active_[r] != &a) a.reset();
    active_[r] = &a;
    current_[r] = c;
    status_[r] = a.tick(world_, commands);
  }
  last_ = commands;
}

}  // namespace kicker
