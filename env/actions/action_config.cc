#include "kicker/env/actions/action_config.h"

#include <string>

namespace kicker {

namespace {
// ActionParams as the doubles it is made of
constexpr std::size_t kParams = sizeof(ActionParams) / sizeof(double);
static_assert(sizeof(ActionParams) % sizeof(double) == 0, "ActionParams holds doubles only");
double* params(ActionParams& p) { return reinterpret_cast<double*>(&p); }
const double* params(const ActionParams& p) { return reinterpret_cast<const double*>(&p); }

// a pass section's near, far and torque_near/mid/far
ActionParams::PressByDistance read_press(const JsonConfig::Node& n) {
  ActionParams::PressByDistance p;
  p.near = n.number("near", 0.0, 0.1);
  p.far = n.number("far", p.near, 0.1);
  p.torque_near = n.positive("torque_near");
  p.torque_mid = n.positive("torque_mid");
  p.torque_far = n.positive("torque_far");
  return p;
}
}  // namespace

ActionConfig ActionConfig::for_rod(RodRole rod) const {
  ActionConfig c;
  static_cast<ActionParams&>(c) = *this;
  for (const auto& [i, v] : rod_keys_[static_cast<std::size_t>(rod)]) params(c)[i] = v;
  return c;
}

ActionConfig ActionConfig::read(const JsonConfig::Node& n) {
  ActionConfig c;
  JsonConfig::Node m = n.at("motion");
  c.motion.aside = m.number("aside", 0.0, 0.2);
  c.motion.clear_y = m.number("clear_y", 0.0, 0.2);
  c.motion.low_zone = m.number("low_zone", 0.0, 3.0);
  c.motion.aligned = m.positive("aligned");
  c.motion.turned = m.positive("turned");
  JsonConfig::Node a = n.at("angles");
  c.angles.raised = a.number("raised", 0.0, 3.2);
  c.angles.up = a.number("up", 0.0, 3.2);
  JsonConfig::Node b = n.at("block");
  c.block.horizon = b.positive("horizon");
  c.block.soft_torque = b.positive("soft_torque");
  JsonConfig::Node l = n.at("lock");
  c.lock.point = l.number("point", 0.0, 0.1);
  c.lock.slow_point = l.number("slow_point", 0.0, 0.1);
  c.lock.slow_below = l.positive("slow_below");
  c.lock.ready_angle = l.number("ready_angle", 0.0, 1.6);
  c.lock.contact_margin = l.number("contact_margin", 0.0, 1.0);
  c.lock.hover = l.number("hover", 0.0, c.lock.contact_margin);
  c.lock.press_angle = l.number("press_angle", 0.0, 1.6);
  c.lock.press_speed = l.positive("press_speed");
  c.lock.torque = l.positive("torque");
  c.lock.lead_time = l.number("lead_time", 0.0, 0.5);
  c.lock.slow_lead = l.number("slow_lead", 0.0, 1.0);
  c.lock.slow_y_tolerance = l.positive("slow_y_tolerance");
  c.lock.lift_speed = l.positive("lift_speed");
  c.lock.turn_speed = l.positive("turn_speed");
  c.lock.turn_accel = l.positive("turn_accel");
  JsonConfig::Node k = n.at("kick");
  c.kick.wind_angle = k.number("wind_angle", 0.0, 3.2);
  c.kick.follow_angle = k.number("follow_angle", 0.0, 3.2);
  c.kick.side_offset = k.number("side_offset", 0.0, 0.05);
  c.kick.lift_speed = k.positive("lift_speed");
  c.kick.lift_margin = k.positive("lift_margin");
  c.kick.fast_speed = k.positive("fast_speed");
  c.kick.fast_torque = k.positive("fast_torque");
  c.kick.slow_speed = k.positive("slow_speed");
  c.kick.slow_torque = k.positive("slow_torque");
  JsonConfig::Node p = n.at("pass_long_back");
  c.pass_long_back.distance = p.number("distance", 0.0, 0.4);
  c.pass_long_back.speed = p.positive("speed");
  c.pass_long_back.accel = p.positive("accel");
  c.pass_long_back.press = read_press(p);
  // thesis 3.3: the press rises with the ball's distance from the axis, low
  // near it (a strong press kicks a near ball away), high far out (a weak
  // one lets a far ball slip)
  const ActionParams::PressByDistance& lb = c.pass_long_back.press;
  if (lb.torque_mid < lb.torque_near)
    p.fail("torque_mid", "must not be below torque_near: the press rises with the ball's distance from the axis");
  if (lb.torque_far < lb.torque_mid)
    p.fail("torque_far", "must not be below torque_mid: the press rises with the ball's distance from the axis");
  c.pass_long_back.angle = p.number("angle", -0.5, 1.6);
  JsonConfig::Node s = n.at("pass_short_back");
  c.pass_short_back.distance = s.number("distance", 0.0, 0.4);
  c.pass_short_back.speed = s.positive("speed");
  c.pass_short_back.accel = s.positive("accel");
  c.pass_short_back.press = read_press(s);
  c.pass_short_back.angle = s.number("angle", -0.5, 1.6);
  c.pass_short_back.release = s.number("release", 0.0, 0.2);
  JsonConfig::Node q = n.at("pass_parallel");
  c.pass_parallel.distance = q.number("distance", 0.0, 0.4);
  c.pass_parallel.lift_after = q.number("lift_after", 0.0, c.pass_parallel.distance);
  c.pass_parallel.speed = q.positive("speed");
  c.pass_parallel.accel = q.positive("accel");
  c.pass_parallel.torque = q.positive("torque");
  c.pass_parallel.drift = q.number("drift", 0.0, 0.05);
  c.pass_parallel.drift_delay = q.number("drift_delay", 0.0, 1.0);
  c.pass_parallel.escape = q.number("escape", 0.0, 0.2);
  c.pass_parallel.slip_offset = q.number("slip_offset", 0.0, 0.05);
  c.pass_parallel.angle = q.number("angle", -0.5, 1.6);
  JsonConfig::Node t = n.at("touch");
  c.touch.gap = t.number("gap", 0.0, 0.05);
  c.touch.distance = t.number("distance", 0.0, 0.3);
  c.touch.speed = t.positive("speed");
  c.touch.accel = t.positive("accel");
  c.touch.turn = t.number("turn", 0.0, 1.5);
  c.touch.turn_speed = t.positive("turn_speed");
  return c;
}

ActionConfig ActionConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  ActionConfig c = read(doc.root());
  if (doc.root().has("rods")) {
    // each rod's parameters: the shared sections with the rod's keys set,
    // read (and range-checked) as a whole
    const nlohmann::json& raw = doc.json();
    nlohmann::json shared = raw;
    shared.erase("rods");
    JsonConfig::Node rods = doc.root().at("rods");
    for (auto it = raw.at("rods").begin(); it != raw.at("rods").end(); ++it) {
      bool known = false;
      for (int r = 0; r < kRodsPerTeam; ++r) known |= it.key() == rod_role_name(static_cast<RodRole>(r));
      if (!known && it.key().rfind('_', 0) != 0)
        rods.fail(it.key(), "not a rod: goalkeeper, defender, midfield or attacker");
    }
    for (int r = 0; r < kRodsPerTeam; ++r) {
      const std::string name = rod_role_name(static_cast<RodRole>(r));
      nlohmann::json merged = shared;
      if (rods.has(name)) {
        JsonConfig::Node rod = rods.at(name);
        const nlohmann::json& patch = raw.at("rods").at(name);
        if (!patch.is_object()) rods.fail(name, "expected an object of sections");
        for (auto sec = patch.begin(); sec != patch.end(); ++sec) {
          if (sec.key().rfind('_', 0) == 0) continue;
          if (!shared.contains(sec.key())) rod.fail(sec.key(), "not a section of this file");
          JsonConfig::Node section = rod.at(sec.key());
          if (!sec->is_object()) rod.fail(sec.key(), "expected an object of keys");
          for (auto k = sec->begin(); k != sec->end(); ++k) {
            if (!shared[sec.key()].contains(k.key())) section.fail(k.key(), "not a key of this section");
            section.number(k.key(), -1e9, 1e9);  // a number; its range is checked below
            merged[sec.key()][k.key()] = *k;
          }
        }
      }
      JsonConfig one = JsonConfig::parse(merged.dump(), file.string() + " (rods." + name + ")");
      const ActionConfig mine = read(one.root());
      // the rod's keys: the doubles its parameters differ in
      for (std::size_t i = 0; i < kParams; ++i)
        if (params(mine)[i] != params(c)[i]) c.rod_keys_[static_cast<std::size_t>(r)].emplace_back(i, params(mine)[i]);
    }
  }
  doc.finish();
  return c;
}

}  // namespace kicker
