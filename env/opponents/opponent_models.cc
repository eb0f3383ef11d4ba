#include "kicker/env/opponents/opponent_models.h"

#include <cmath>

#include "kicker/env/world/config_error.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
bool is_kick(Play p) { return p == Play::Shoot || p == Play::Pass; }
RodRole role(int r) { return static_cast<RodRole>(r); }
}  // namespace

// ---- Clear -----------------------------------------------------------------

void ClearOpponent::select(RodChoices& next) {
  for (RodChoice& c : next) c = RodChoice{Play::Clear};
}

// ---- Centered --------------------------------------------------------------

void CenteredOpponent::on_reset() {
  lost_ = 0;
  clear_until_ = -1;
  passing_ = -1;
  last_kicker_ = -1;
  passes_ = 0;
}

void CenteredOpponent::select(RodChoices& next) {
  const WorldModel& w = world();
  const Situation& s = w.situation();
  for (RodChoice& c : next) c = RodChoice{Play::Default};
  if (!s.ball_known || s.goal_for) {
    passing_ = -1;
    return;
  }
  // the rod with the ball; a pass begun goes on for a few cycles in which
  // the belief flickers while the ball stays in the rod's reach
  int r = s.controller == Controller::Robot && can_reach(s.rod, w.ball().y) ? static_cast<int>(s.rod) : -1;
  if (r >= 0) {
    lost_ = 0;
  } else if (passing_ >= 0 && status(role(passing_)) == ActionStatus::Running &&
             s.controller != Controller::Opponent &&
             std::abs(w.dx(role(passing_))) <= table().bands.lock_outer + 2 * w.config().band_margin &&
             ++lost_ <= kGraceCycles) {
    r = passing_;
  }
  if (r >= 0) {
    // an own rod has the ball: bring it in front, then pass it back to the
    // robot, gently
    const bool flicker = s.controller != Controller::Robot;
    const bool begun = passing_ == r && is_kick(choices()[r].play);
    if (begun) {
      next[r] = choices()[r];
    } else if (ready_to_kick(role(r), flicker, next[r])) {
      next[r] = RodChoice{Play::Pass};
      ++passes_;
    }
    passing_ = r;
    last_kicker_ = r;
    clear_until_ = now() + profile().clear_time;
  } else {
    passing_ = -1;
  }
  // the rods in front of the passing rod turn up until the pass has rolled
  // under them (the ball a foot's reach beyond them)
  if (last_kicker_ < 0 || now() >= clear_until_) return;
  if (passing_ < 0 && w.ball_velocity().x <= 0) return;  // not a pass of ours (any more)
  const double reach = rod_reach(table()) + 0.02;
  const Vec2 b = w.ball();
  for (int o = 0; o < kRodsPerTeam; ++o) {
    if (own_x(role(o)) <= own_x(role(last_kicker_))) continue;
    if (b.x < own_x(role(o)) + reach) next[o].play = Play::Clear;
  }
}

// ---- Blocked ---------------------------------------------------------------

void BlockedOpponent::on_reset() {
  possession_ = {};
  clear_until_ = -1;
  kicking_rod_ = -1;
  shots_ = passes_ = 0;
}

double BlockedOpponent::guard_y(RodRole) const { return world().ball().y; }

void BlockedOpponent::select(RodChoices& next) {
  const WorldModel& w = world();
  const Situation& s = w.situation();
  const TableConfig& t = table();
  for (RodChoice& c : next) c = RodChoice{Play::Block};
  if (!s.ball_known) {
    possession_ = {};
    return;
  }
  if (s.goal_for) {
    for (RodChoice& c : next) c = RodChoice{Play::Default};
    possession_ = {};
    return;
  }
  const Vec2 b = w.ball();
  const double reach = rod_reach(t) + 0.02;

  // the rod with the ball. A possession survives a few cycles in which the
  // belief flickers (a blurred frame, a kick's first cycle) while the ball
  // stays in the rod's reach
  int r = s.controller == Controller::Robot && can_reach(s.rod, b.y) ? static_cast<int>(s.rod) : -1;
  bool flicker = false;
  const int k = possession_.rod;
  if (r >= 0) {
    possession_.lost = 0;
  } else if (possession_.phase != Phase::None && k >= 0 && s.controller != Controller::Opponent &&
             std::abs(w.dx(role(k))) <= t.bands.lock_outer + 2 * w.config().band_margin &&
             !(is_kick(choices()[k].play) && status(role(k)) == ActionStatus::Done)) {
    if (++possession_.lost <= kGraceCycles) {
      r = k;
      flicker = true;
    }
  }
  if (r >= 0) {
    // the ball is ours: catch it, hold it, then shoot (or pass)
    if (possession_.phase == Phase::None || possession_.rod != r) {
      possession_ = Possession{};
      possession_.phase = Phase::Control;
      possession_.rod = r;
      possession_.shoot = std::uniform_real_distribution<double>(0.0, 1.0)(rng()) < profile().aggressiveness;
      possession_.direction = shot_direction();
    }
    Possession& p = possession_;
    const RodChoice& prev = choices()[r];
    if (p.phase == Phase::Kick && !is_kick(prev.play) && w.band(role(r)) == Band::NegativeLock)
      p.phase = Phase::Control;  // it rolled behind the rod: bring it in front again
    if (p.phase == Phase::Control) {
      if (ready_to_kick(role(r), flicker, next[r])) {
        if (s.locked) {
          // a locked ball is held a moment before the shot
          if (p.hold_until < 0) p.hold_until = now() + profile().hold_time;
          next[r] = RodChoice{Play::Hold};
          if (now() >= p.hold_until) p.phase = Phase::Kick;
        } else {
          p.phase = Phase::Kick;  // still but not pressed: play it as it lies
        }
      }
    }
    if (p.phase == Phase::Kick) {
      if (is_kick(prev.play)) {
        next[r] = prev;  // the kick begun goes on
      } else if (p.shoot) {
        next[r] = RodChoice{Play::Shoot, p.direction};
        ++shots_;
      } else {
        next[r] = RodChoice{Play::Pass};
        ++passes_;
      }
      kicking_rod_ = r;
      clear_until_ = now() + profile().clear_time;
    }
    // the rods in front turn up for the kick; the others stay in the way
    for (int o = 0; o < kRodsPerTeam; ++o) {
      if (o == r) continue;
      const bool in_front = own_x(role(o)) > own_x(role(r));
      next[o].play = p.phase == Phase::Kick && in_front ? Play::Clear : Play::Block;
    }
    return;
  }
  possession_ = {};

  if (s.controller == Controller::Opponent) {
    // the robot has the ball: every rod between it and the goal on its line
    for (int o = 0; o < kRodsPerTeam; ++o) {
      if (guards(role(o))) next[o] = RodChoice{Play::BlockAt, KickDirection::Forward, guard_y(role(o))};
      else next[o] = RodChoice{Play::Block};
    }
    return;
  }

  // a free ball: catch it at the rod it comes to, stay in its way elsewhere
  const bool ours = kicking_rod_ >= 0 && now() < clear_until_ && w.ball_velocity().x > 0;
  std::optional<RodRole> arriving = arriving_rod();
  for (int o = 0; o < kRodsPerTeam; ++o) {
    const RodChoice& prev = choices()[o];
    if (prev.play == Play::LockFast && status(role(o)) == ActionStatus::Running &&
        std::abs(w.dx(role(o))) <= t.bands.lock_outer + actions().lock.point && can_reach(role(o), b.y)) {
      next[o].play = Play::LockFast;  // a press under way
    } else if (ours && own_x(role(o)) > own_x(role(kicking_rod_)) && b.x < own_x(role(o)) + reach) {
      next[o].play = Play::Clear;  // our own shot passes under
    } else if (arriving && *arriving == role(o)) {
      next[o].play = w.ball_speed() < t.speed_classes.medium ? Play::LockFast : Play::SoftBlock;
    }
  }
}

// ---- Dynamic ---------------------------------------------------------------

void ShotMemory::clear() {
  for (auto& s : shots_) s.fill(Shot{});
  count_.fill(0);
  total_ = 0;
}

void ShotMemory::record(int state, double slope, int direction_class) {
  if (state < 0 || state >= kStates) return;
  shots_[state][count_[state] % kSize] = Shot{slope, direction_class};
  ++count_[state];
  ++total_;
}

std::optional<double> ShotMemory::habit(int state, int repeats) const {
  if (state < 0 || state >= kStates || repeats < 1 || repeats > kSize) return std::nullopt;
  const int n = count_[state];
  if (n < repeats) return std::nullopt;
  const Shot& last = shots_[state][(n - 1) % kSize];
  double sum = 0;
  for (int k = 1; k <= repeats; ++k) {
    const Shot& s = shots_[state][(n - k) % kSize];
    if (s.direction != last.direction) return std::nullopt;
    sum += s.slope;
  }
  return sum / repeats;
}

DynamicOpponent::DynamicOpponent(const TableConfig& table, const WorldModelConfig& world,
                                 const ActionConfig& actions, const OpponentProfile& profile,
                                 std::uint64_t player_seed)
    : BlockedOpponent("dynamic", table, world, actions, profile, player_seed) {
  if (!profile.memory)
    throw ConfigError(profile.file.string() + ": key 'memory': missing (the dynamic opponent needs it)");
  if (!profile.skill_ranges)
    throw ConfigError(profile.file.string() + ": key 'skills': missing (the dynamic opponent needs it)");
  config_ = *profile.memory;
}

void DynamicOpponent::on_reset() {
  BlockedOpponent::on_reset();
  state_ = -1;
  slope_.reset();
  anticipating_ = false;
  tracking_ = false;
  track_state_ = -1;
  track_frames_ = 0;
}

void DynamicOpponent::on_new_player() {
  memory_.clear();
  anticipations_ = 0;
  on_reset();
}

double DynamicOpponent::guard_y(RodRole rod) const {
  if (!slope_) return BlockedOpponent::guard_y(rod);
  // stand on the line the robot's habit predicts
  const Vec2 b = world().ball();
  return fold(b.y + *slope_ * (own_x(rod) - b.x));
}

void DynamicOpponent::finish_track() {
  if (track_frames_ > 0 && sxx_ > 0) {
    const double slope = sxy_ / sxx_;
    // the lateral shift where the shot crosses the own goalkeeper's line
    const double lateral = slope * (own_x(RodRole::Goalkeeper) - start_.x);
    const int cls = std::abs(lateral) < config_.lateral_threshold ? 0 : (lateral > 0 ? 1 : -1);
    if (memory_.habit(track_state_, config_.repeats)) ++anticipations_;
    memory_.record(track_state_, slope, cls);
  }
  tracking_ = false;
  track_state_ = -1;
  track_frames_ = 0;
  sxx_ = sxy_ = 0;
}

void DynamicOpponent::observe(const Observation& seen) {
  const WorldModel& w = world();
  const Situation& s = w.situation();
  if (s.ball_known && s.controller == Controller::Opponent) {
    // the robot controls the ball: its state as this player sees it (the
    // region in the robot's own frame: y mirrored back)
    const Vec2 b = w.filter().position();
    const Region g = region_of(table(), s.rod, -b.y).value_or(Region::Middle);
    const int st = ShotMemory::state(s.rod, g);
    if (st != state_ || !anticipating_) {
      slope_ = memory_.habit(st, config_.repeats);
      anticipating_ = slope_.has_value();
    }
    state_ = st;
    // the ball's resting place: only while it is still, so the first
    // frame of a kick does not move it
    if (s.speed == SpeedClass::Still || track_state_ != st) start_ = b;
    tracking_ = false;
    track_state_ = st;
    track_frames_ = 0;
    sxx_ = sxy_ = 0;
    return;
  }
  if (state_ >= 0) release_time_ = seen.ball_time;  // the first frame after the robot's control
  state_ = -1;
  slope_.reset();
  anticipating_ = false;
  if (track_state_ < 0 || !seen.ball) return;
  // the robot let the ball go: measure the shot's direction from where it
  // lay, over the frames before it can reach the first own rod in its way
  const Vec2 p = *seen.ball;
  const double dx = p.x - start_.x, dy = p.y - start_.y;
  if (!tracking_) {
    if (dx < -config_.track_distance) {
      tracking_ = true;
    } else if (std::hypot(dx, dy) > 0.1 || seen.ball_time - release_time_ > 1.0) {
      track_state_ = -1;  // it went elsewhere: not a shot at the goal
      return;
    } else {
      return;
    }
  }
  double first_rod = -1e9;  // x of the first own rod between the start and the goal
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const double x = own_x(role(r));
    if (x < start_.x - table().bands.lock_outer && x > first_rod) first_rod = x;
  }
  const double limit = first_rod + rod_reach(table());
  const bool before_rod = p.x > limit;
  if (dx < 0 && (before_rod || track_frames_ == 0)) {
    sxx_ += dx * dx;
    sxy_ += dx * dy;
    ++track_frames_;
  }
  if (!before_rod || dx >= 0 || track_frames_ >= 4) finish_track();
}

}  // namespace kicker
