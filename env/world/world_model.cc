#include "kicker/env/world/world_model.h"

#include <cmath>

#include "kicker/env/world/json_config.h"

namespace kicker {

const char* controller_name(Controller c) {
  switch (c) {
    case Controller::Nobody: return "nobody";
    case Controller::Robot: return "robot";
    case Controller::Opponent: return "opponent";
  }
  return "?";
}

WorldModelConfig WorldModelConfig::read(const JsonConfig::Node& n) {
  WorldModelConfig c;
  c.filter = BallFilterConfig::read(n.at("filter"));
  JsonConfig::Node h = n.at("hysteresis");
  c.band_margin = h.number("band_margin", 0.0, 0.02);
  c.region_margin = h.number("region_margin", 0.0, 0.05);
  c.speed_margin = h.number("speed_margin", 0.0, 0.9);
  c.still_cycles = h.integer("still_cycles", 1, 100);
  JsonConfig::Node l = n.at("lock");
  c.lock_angle_min = l.number("angle_min", 0.0, 1.5);
  c.lock_y_tolerance = l.number("y_tolerance", 0.0, 0.05);
  c.goal_margin = n.number("goal_margin", 0.0, 0.1);
  c.goal_unseen = n.number("goal_unseen", 0.0, c.filter.max_coast);
  c.reach_margin = n.number("reach_margin", 0.0, 0.2);
  return c;
}

WorldModelConfig WorldModelConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  WorldModelConfig c = read(doc.root());
  doc.finish();
  return c;
}

WorldModel::WorldModel(const TableConfig& table, const WorldModelConfig& config)
    : table_(table), config_(config), filter_(config.filter) {
  for (int r = 0; r < kRodsPerTeam; ++r) {
    rod_x_[r] = kicker::rod_x(table_, Team::Robot, static_cast<RodRole>(r));
    opponent_rod_x_[r] = kicker::rod_x(table_, Team::Opponent, static_cast<RodRole>(r));
  }
  reset();
}

void WorldModel::reset() {
  filter_.reset();
  time_ = 0;
  ball_ = {};
  rods_ = {};
  bands_.fill(Band::None);
  regions_.fill(Region::Middle);
  figures_.fill(-1);
  situation_ = {};
  speed_ = SpeedClass::Fast;
  still_count_ = 0;
}

Vec2 WorldModel::ball_in(double dt) const { return filter_.predict(time_ + dt); }

std::optional<double> WorldModel::time_to_x(double c) const {
  std::optional<double> t = filter_.time_to_x(c);
  if (!t) return t;
  // the filter counts from its own (older) estimate time
  double from_now = *t - (time_ - filter_.time());
  return from_now;
}

double WorldModel::figure_y(RodRole r, int figure) const {
  return kicker::figure_y(table_, r, figure, rod(r).slide);
}

// keep the previous band while dx is within the margin of its interval
Band WorldModel::band_with_hysteresis(Band previous, double dx) const {
  Band raw = band_of(table_, dx);
  if (raw == previous) return raw;
  const double k = table_.bands.kickable, o = table_.bands.lock_outer, m = config_.band_margin;
  switch (previous) {
    case Band::Kickable:
      if (std::abs(dx) <= k + m) return previous;
      break;
    case Band::PositiveLock:
      if (dx >= k - m && dx <= o + m) return previous;
      break;
    case Band::NegativeLock:
      if (dx <= -(k - m) && dx >= -(o + m)) return previous;
      break;
    case Band::None:
      if (std::abs(dx) >= o - m) return previous;
      break;
  }
  return raw;
}

Region WorldModel::region_with_hysteresis(RodRole r, Region previous, double y) const {
  std::optional<Region> raw = region_of(table_, r, y);
  if (!raw) return previous;
  if (*raw == previous) return *raw;
  // the previous region's interval, widened by the margin
  const double w = table_.regions.width, m = config_.region_margin;
  int i = static_cast<int>(previous);
  double lo = (i - 2.5) * w, hi = (i - 1.5) * w;
  if (r == RodRole::Goalkeeper) {
    if (previous == Region::Right0) lo = -1e9;
    if (previous == Region::Left0) hi = 1e9;
  }
  if (previous == Region::Right1) lo = -1e9;
  if (previous == Region::Left1) hi = 1e9;
  if (y >= lo - m && y <= hi + m) return previous;
  return *raw;
}

// the speed class changes only when the speed is past the bound by a
// fraction of it; Still needs still_cycles consecutive cycles
SpeedClass WorldModel::speed_with_hysteresis(double speed) {
  const double bounds[3] = {table_.speed_classes.still, table_.speed_classes.slow,
                            table_.speed_classes.medium};
  SpeedClass raw = speed_class(table_, speed);
  int prev = static_cast<int>(speed_);
  int now = static_cast<int>(raw);
  int next = prev;
  if (now > prev) {
    // faster: past the upper bound of the previous class by the margin
    if (speed > bounds[prev] * (1 + config_.speed_margin)) next = now;
  } else if (now < prev) {
    // slower: below the lower bound of the previous class by the margin
    if (speed < bounds[prev - 1] * (1 - config_.speed_margin)) next = now;
    // from Slow to Still: the raw class is enough (the count below confirms)
    if (now == 0 && prev == 1) next = 0;
  }
  // Still is confirmed by consecutive slow-enough cycles
  if (raw == SpeedClass::Still) ++still_count_;
  else if (next != 0) still_count_ = 0;
  if (next == 0 && still_count_ < config_.still_cycles) next = 1;
  return static_cast<SpeedClass>(next);
}

void WorldModel::update(const Observation& obs) {
  time_ = obs.time;
  rods_ = obs.rods;
  filter_.update(obs.ball_time, obs.ball);
  if (filter_.valid()) ball_ = filter_.predict(time_);
  if (filter_.valid() && filter_.reinitialized()) {
    // a kick or a bounce: the ball is moving again
    speed_ = speed_class(table_, filter_.speed());
    if (speed_ == SpeedClass::Still) speed_ = SpeedClass::Slow;
    still_count_ = 0;
  }
  if (filter_.valid()) speed_ = speed_with_hysteresis(filter_.speed());

  for (int i = 0; i < kRodsPerTeam; ++i) {
    RodRole r = static_cast<RodRole>(i);
    bands_[i] = filter_.valid() ? band_with_hysteresis(bands_[i], dx(r)) : Band::None;
    if (filter_.valid()) {
      regions_[i] = region_with_hysteresis(r, regions_[i], ball_.y);
      // keep the figure while it can reach the ball's y to within the margin
      int prev = figures_[i];
      const RodTypeConfig& rt = table_.rod_type(r);
      bool keep = prev >= 0 && std::abs(ball_.y - kicker::figure_y(table_, r, prev, 0.0)) <=
                                   rt.travel + config_.region_margin;
      if (!keep) figures_[i] = figure_for(table_, r, ball_.y, prev);
    }
  }
  classify();
}

bool WorldModel::reaches(RodRole r, double y) const {
  const RodTypeConfig& rt = table_.rod_type(r);
  for (int f = 0; f < rt.figures; ++f)
    if (std::abs(y - kicker::figure_y(table_, r, f, 0.0)) <= rt.travel + config_.reach_margin) return true;
  return false;
}

void WorldModel::classify() {
  Situation s;
  s.ball_known = filter_.valid();
  s.speed = speed_;
  if (!s.ball_known) {
    situation_ = s;
    return;
  }
  // goals: the whole ball behind a goal line, inside the mouth; seen there
  // (where the camera saw it: a ball struck back before the line is a
  // surprise the filter does not fuse, and its estimate runs on past the
  // line), or lost from view long enough that it is not a bounce off a post
  const double line = table_.goal_line();
  const std::optional<Vec2> seen = filter_.frames_missed() == 0 ? filter_.last_measurement() : std::nullopt;
  if (seen || filter_.unseen_for() >= config_.goal_unseen) {
    const Vec2 b = seen ? *seen : ball_;
    if (std::abs(b.y) <= 0.5 * table_.field.goal_width && std::abs(b.x) >= line + (seen ? config_.goal_margin : 0.0)) {
      s.goal_for = b.x > 0 ? Team::Robot : Team::Opponent;
      situation_ = s;
      return;
    }
  }
  // control: a controllable ball (still or slow) in a rod's control range
  const bool controllable = speed_ == SpeedClass::Still || speed_ == SpeedClass::Slow;
  if (controllable) {
    for (int i = 0; i < kRodsPerTeam; ++i) {
      RodRole r = static_cast<RodRole>(i);
      if (bands_[i] == Band::None || !reaches(r, ball_.y)) continue;
      s.controller = Controller::Robot;
      s.rod = r;
      s.band = bands_[i];
      s.region = regions_[i];
      // locked: still, in a lock band, under a figure tilted towards it
      if (speed_ == SpeedClass::Still && s.band != Band::Kickable) {
        double a = std::remainder(rod(r).angle, 2 * M_PI);
        double side = s.band == Band::PositiveLock ? 1.0 : -1.0;
        bool tilted = a * side >= config_.lock_angle_min && a * side < 0.5 * M_PI;
        // any figure of the rod may be the one on the ball
        bool over = false;
        for (int f = 0; f < table_.rod_type(r).figures; ++f)
          over |= std::abs(figure_y(r, f) - ball_.y) <= config_.lock_y_tolerance;
        s.locked = tilted && over;
      }
      situation_ = s;
      return;
    }
    const double reach = table_.bands.lock_outer + config_.band_margin;
    for (int i = 0; i < kRodsPerTeam; ++i) {
      // the opponent's frame is the robot's mirrored: its reach at −y
      if (std::abs(ball_.x - opponent_rod_x_[i]) > reach || !reaches(static_cast<RodRole>(i), -ball_.y)) continue;
      s.controller = Controller::Opponent;
      s.rod = static_cast<RodRole>(i);
      situation_ = s;
      return;
    }
  }
  situation_ = s;
}

}  // namespace kicker
