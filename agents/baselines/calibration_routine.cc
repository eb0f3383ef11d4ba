#include "kicker/agents/baselines/calibration_routine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {
constexpr double kTurn = 2 * std::numbers::pi;
}  // namespace

CalibrationRoutineConfig CalibrationRoutineConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  CalibrationRoutineConfig c;
  c.up_angle = root.number("up_angle", -std::numbers::pi, std::numbers::pi);
  JsonConfig::Node s = root.at("slides");
  c.slides.seconds = s.positive("seconds");
  c.slides.end_margin = s.number("end_margin", 0, 0.1);
  c.slides.dwell = s.number("dwell", 0, 10);
  c.slides.arrive_tolerance = s.positive("arrive_tolerance");
  JsonConfig::Node t = root.at("turns");
  c.turns.seconds = t.number("seconds", 0, 3600);
  c.turns.turns = t.integer("turns", 1, 100);
  c.turns.dwell = t.number("dwell", 0, 10);
  c.turns.arrive_tolerance = t.positive("arrive_tolerance");
  JsonConfig::Node k = root.at("kicks");
  c.kicks.seconds = k.number("seconds", 0, 3600);
  const std::string rod = k.string("rod");
  bool known = false;
  for (int i = 0; i < kRodsPerTeam; ++i)
    if (rod == rod_role_name(static_cast<RodRole>(i))) {
      c.kicks.rod = static_cast<RodRole>(i);
      known = true;
    }
  if (!known) k.fail("rod", "'" + rod + "' is no rod (goalkeeper, defender, midfield, attacker)");
  c.kicks.wind_angle = k.number("wind_angle", 0.2, 3.0);
  c.kicks.follow_angle = k.number("follow_angle", 0.2, 3.0);
  c.kicks.box = k.numbers<2>("box", -0.2, 0.2);
  if (c.kicks.box[0] >= c.kicks.box[1]) k.fail("box", "the lower end is not below the upper");
  c.kicks.still_tolerance = k.positive("still_tolerance");
  c.kicks.still_cycles = k.integer("still_cycles", 2, 64);
  c.kicks.aim_tolerance = k.positive("aim_tolerance");
  c.kicks.dwell = k.number("dwell", 0, 10);
  c.kicks.arrive_tolerance = k.positive("arrive_tolerance");
  doc.finish();
  return c;
}

CalibrationRoutine::CalibrationRoutine(const TableConfig& table, const CalibrationRoutineConfig& config)
    : table_(table), config_(config) {}

void CalibrationRoutine::reset() {
  started_ = false;
  seen_count_ = 0;
}

bool CalibrationRoutine::rested(Rod& r, double error, double tolerance, double dwell, double now) {
  if (std::abs(error) > tolerance) {
    r.rest_since = -1;
    return false;
  }
  if (r.rest_since < 0) r.rest_since = now;
  if (now - r.rest_since < dwell) return false;
  r.rest_since = -1;
  return true;
}

void CalibrationRoutine::begin(Phase p, const Observation& obs) {
  phase_ = p;
  phase_start_ = obs.time;
  kick_ = Kick::Wind;
  for (std::size_t i = 0; i < rods_.size(); ++i) {
    Rod& r = rods_[i];
    const RodState& s = obs.rods[i];
    r.rest_since = -1;
    // figures up: the horizontal angle nearest the rod's own
    r.angle_base = config_.up_angle + kTurn * std::round((s.angle - config_.up_angle) / kTurn);
    r.angle_target = r.angle_base;
    const double end = table_.rods[i].travel - config_.slides.end_margin;
    // the slides: first to the end further away; otherwise the slide held
    r.slide_target = p == Phase::Slides ? (s.slide > 0 ? -end : end) : s.slide;
  }
  if (p == Phase::Kicks) {
    // the kicking rod wound up behind its figures, centred
    Rod& r = rods_[static_cast<std::size_t>(config_.kicks.rod)];
    const double down = kTurn * std::round(obs.rods[static_cast<std::size_t>(config_.kicks.rod)].angle / kTurn);
    r.angle_base = down - config_.kicks.wind_angle;
    r.angle_target = r.angle_base;
    r.slide_target = 0;
  }
}

bool CalibrationRoutine::ball_still_in_box(const Observation& obs) const {
  const int n = config_.kicks.still_cycles;
  if (!obs.ball || seen_count_ < n) return false;
  const Vec2 now = *obs.ball;
  for (int k = 1; k <= n; ++k) {
    const Vec2& p = seen_[static_cast<std::size_t>((seen_next_ - k + 64) % 64)];
    if (std::isnan(p.x) || std::hypot(p.x - now.x, p.y - now.y) > config_.kicks.still_tolerance) return false;
  }
  const double dx = now.x - rod_x(table_, Team::Robot, config_.kicks.rod);
  const std::array<double, 2> reach = figures_y_reach(table_, config_.kicks.rod);
  return dx >= config_.kicks.box[0] && dx <= config_.kicks.box[1] && now.y >= reach[0] && now.y <= reach[1];
}

void CalibrationRoutine::kick(const Observation& obs, Rod& r) {
  const CalibrationRoutineConfig::Kicks& k = config_.kicks;
  const RodState& s = obs.rods[static_cast<std::size_t>(k.rod)];
  const bool still = ball_still_in_box(obs);
  switch (kick_) {
    case Kick::Wind:  // wound up; a still ball in front: aim at it
      if (std::abs(s.angle - r.angle_base) < k.arrive_tolerance && still) {
        const int f = figure_for(table_, k.rod, obs.ball->y);
        r.slide_target = slide_for(table_, k.rod, f, obs.ball->y);
        kick_ = Kick::Aim;
      }
      break;
    case Kick::Aim:  // the figure behind the ball: swing through it
      if (!still) {
        kick_ = Kick::Wind;
      } else if (rested(r, s.slide - r.slide_target, k.aim_tolerance, k.dwell, obs.time)) {
        r.angle_target = r.angle_base + k.wind_angle + k.follow_angle;
        kick_ = Kick::Swing;
        ++kicks_;
      }
      break;
    case Kick::Swing:  // through: back to wound up
      if (rested(r, s.angle - r.angle_target, k.arrive_tolerance, k.dwell, obs.time)) {
        r.angle_target = r.angle_base;
        kick_ = Kick::Wind;
      }
      break;
  }
}

void CalibrationRoutine::update(const Observation& obs, RodCommands& commands) {
  if (!started_) {
    started_ = true;
    begin(Phase::Slides, obs);
  }
  // the ball's recent positions (a fixed ring: nothing allocates)
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  seen_[static_cast<std::size_t>(seen_next_)] = obs.ball ? *obs.ball : Vec2{kNan, kNan};
  seen_next_ = (seen_next_ + 1) % 64;
  seen_count_ = std::min(seen_count_ + 1, 64);
  // the phases in turn; a phase of no length is left out
  const double lengths[3] = {config_.slides.seconds, config_.turns.seconds, config_.kicks.seconds};
  if (obs.time - phase_start_ >= lengths[static_cast<int>(phase_)]) {
    int next = static_cast<int>(phase_);
    do next = (next + 1) % 3;
    while (!(lengths[next] > 0));
    begin(static_cast<Phase>(next), obs);
  }
  for (std::size_t i = 0; i < rods_.size(); ++i) {
    Rod& r = rods_[i];
    const RodState& s = obs.rods[i];
    if (phase_ == Phase::Slides) {
      // end to end: the other end once this one is reached and rested at
      if (rested(r, s.slide - r.slide_target, config_.slides.arrive_tolerance, config_.slides.dwell, obs.time))
        r.slide_target = -r.slide_target;
    } else if (phase_ == Phase::Turns) {
      // full turns forward, then back to the figures-up angle
      if (rested(r, s.angle - r.angle_target, config_.turns.arrive_tolerance, config_.turns.dwell, obs.time)) {
        const double out = r.angle_base + kTurn * config_.turns.turns;
        r.angle_target = r.angle_target == r.angle_base ? out : r.angle_base;
      }
    } else if (static_cast<int>(i) == static_cast<int>(config_.kicks.rod)) {
      kick(obs, r);
    }
    commands[i] = RodCommand{};
    commands[i].slide = r.slide_target;
    commands[i].angle = r.angle_target;
  }
}

}  // namespace kicker
