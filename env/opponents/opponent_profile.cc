#include "kicker/env/opponents/opponent_profile.h"

#include <cmath>
#include <random>
#include <sstream>

namespace kicker {

const char* shot_habit_name(ShotHabit h) {
  switch (h) {
    case ShotHabit::Forward: return "forward";
    case ShotHabit::Left: return "left";
    case ShotHabit::Right: return "right";
    case ShotHabit::Alternate: return "alternate";
    case ShotHabit::Random: return "random";
  }
  return "?";
}

namespace {

ShotHabit read_habit(const JsonConfig::Node& n, std::string_view key) {
  const std::string s = n.string(key);
  for (ShotHabit h : {ShotHabit::Forward, ShotHabit::Left, ShotHabit::Right, ShotHabit::Alternate,
                      ShotHabit::Random})
    if (s == shot_habit_name(h)) return h;
  n.fail(key, "unknown habit '" + s + "' (expected forward, left, right, alternate or random)");
}

Range read_range(const JsonConfig::Node& n, std::string_view key, double lo, double hi) {
  std::array<double, 2> v = n.numbers<2>(key, lo, hi);
  if (v[0] > v[1]) {
    std::ostringstream s;
    s << "range [" << v[0] << ", " << v[1] << "] has its lower bound above its upper bound";
    n.fail(key, s.str());
  }
  return {v[0], v[1]};
}

}  // namespace

OpponentProfile OpponentProfile::read(const JsonConfig::Node& n) {
  OpponentProfile p;
  p.skills.reaction_delay_cycles = n.integer("reaction_delay_cycles", 0, kMaxReactionDelayCycles);
  p.skills.position_error = n.number("position_error", 0.0, 0.05);
  p.skills.error_time = n.number("position_error_time", 0.0, 10.0);
  JsonConfig::Node shot = n.at("shot");
  p.skills.shot_speed = shot.number("speed", 1.0, 100.0);
  p.shot.torque = shot.number("torque", 0.01, 10.0);
  p.skills.accuracy = shot.number("accuracy", 0.0, 1.0);
  p.shot.habit = read_habit(shot, "habit");
  JsonConfig::Node pass = n.at("pass");
  p.pass.speed = pass.number("speed", 1.0, 100.0);
  p.pass.torque = pass.number("torque", 0.01, 10.0);
  p.aggressiveness = n.number("aggressiveness", 0.0, 1.0);
  p.hold_time = n.number("hold_time", 0.0, 5.0);
  p.clear_time = n.number("clear_time", 0.0, 5.0);
  if (n.has("memory")) {
    JsonConfig::Node m = n.at("memory");
    Memory mem;
    mem.repeats = m.integer("repeats", 1, 8);
    mem.lateral_threshold = m.number("lateral_threshold", 0.0, 0.3);
    mem.track_distance = m.number("track_distance", 0.005, 0.2);
    p.memory = mem;
  }
  if (n.has("skills")) {
    JsonConfig::Node s = n.at("skills");
    SkillRanges r;
    Range d = read_range(s, "reaction_delay_cycles", 0, kMaxReactionDelayCycles);
    if (d.lo != std::floor(d.lo) || d.hi != std::floor(d.hi))
      s.fail("reaction_delay_cycles", "expected whole numbers of cycles");
    r.reaction_delay_cycles = {static_cast<int>(d.lo), static_cast<int>(d.hi)};
    r.position_error = read_range(s, "position_error", 0.0, 0.05);
    r.shot_speed = read_range(s, "shot_speed", 1.0, 100.0);
    r.accuracy = read_range(s, "accuracy", 0.0, 1.0);
    p.skill_ranges = r;
  }
  return p;
}

OpponentProfile OpponentProfile::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  OpponentProfile p = read(doc.root());
  doc.finish();
  p.file = file;
  return p;
}

OpponentSkills draw_skills(const OpponentProfile::SkillRanges& r, std::uint64_t seed,
                           double error_time) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](Range x) { return std::uniform_real_distribution<double>(x.lo, x.hi)(rng); };
  OpponentSkills s;
  s.error_time = error_time;
  s.reaction_delay_cycles =
      std::uniform_int_distribution<int>(r.reaction_delay_cycles[0], r.reaction_delay_cycles[1])(rng);
  s.position_error = uniform(r.position_error);
  s.shot_speed = uniform(r.shot_speed);
  s.accuracy = uniform(r.accuracy);
  return s;
}

}  // namespace kicker
