#include "kicker/agents/calibration/calibration_config.h"

#include <array>
#include <sstream>

#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

namespace {
CalibrationConfig::Axis axis(const JsonConfig::Node& n) {
  CalibrationConfig::Axis a;
  a.min_cycles = n.integer("min_cycles", 2, 1000);
  a.min_distance = n.positive("min_distance");
  a.brake_margin = n.number("brake_margin", 0, 10);
  a.loss_scale = n.positive("loss_scale");
  a.target_tolerance = n.positive("target_tolerance");
  a.min_cruise_cycles = n.integer("min_cruise_cycles", 1, 1000);
  return a;
}
}  // namespace

CalibrationConfig CalibrationConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  CalibrationConfig c;
  JsonConfig::Node b = root.at("ball");
  c.ball.window_frames = b.integer("window_frames", 5, 1000);
  c.ball.min_speed = b.positive("min_speed");
  c.ball.max_speed = b.number("max_speed", c.ball.min_speed, 20);
  c.ball.wall_margin = b.number("wall_margin", 0, 0.3);
  c.ball.end_margin = b.number("end_margin", 0, 0.5);
  c.ball.residual_factor = b.number("residual_factor", 1, 100);
  c.ball.max_gap_factor = b.number("max_gap_factor", 1, 10);
  c.ball.up_tolerance = b.number("up_tolerance", 0, 2);
  c.slide = axis(root.at("slide"));
  c.hinge = axis(root.at("hinge"));
  JsonConfig::Node w = root.at("wall");
  c.wall.frames = w.integer("frames", 2, 100);
  c.wall.impact_margin = w.number("impact_margin", 0, 0.2);
  c.wall.min_normal_speed = w.positive("min_normal_speed");
  c.wall.end_margin = w.number("end_margin", 0, 0.5);
  c.wall.residual_factor = w.number("residual_factor", 1, 100);
  c.wall.max_gap_factor = w.number("max_gap_factor", 1, 10);
  c.wall.min_bounces = w.integer("min_bounces", 2, 100000);
  c.wall.up_tolerance = w.number("up_tolerance", 0, 2);
  c.wall.max_contact = w.positive("max_contact");
  JsonConfig::Node wr = root.at("wall_reference");
  c.wall_reference.y0 = wr.number("y0", 0.03, 0.6);
  c.wall_reference.seconds = wr.number("seconds", 0.1, 10);
  c.wall_reference.step = wr.number("step", 1e-4, 0.5);
  c.wall_reference.bounces = wr.integer("bounces", 1, 1000);
  c.wall_reference.phases = wr.integer("phases", 1, 64);
  JsonConfig::Node l = root.at("latency");
  const std::string rod = l.string("rod");
  c.latency.rod = -1;
  for (int i = 0; i < kRodsPerTeam; ++i)
    if (rod == rod_role_name(static_cast<RodRole>(i))) c.latency.rod = i;
  if (c.latency.rod < 0) l.fail("rod", "'" + rod + "' is no rod (goalkeeper, defender, midfield, attacker)");
  c.latency.rest_frames = l.integer("rest_frames", 2, 1000);
  c.latency.rest_tolerance = l.positive("rest_tolerance");
  const std::array<double, 2> box = l.numbers<2>("box", -0.2, 0.2);
  if (box[0] >= box[1]) l.fail("box", "the lower end is not below the upper");
  c.latency.box[0] = box[0];
  c.latency.box[1] = box[1];
  c.latency.kick_frames = l.integer("kick_frames", 2, 100);
  c.latency.min_kick_speed = l.positive("min_kick_speed");
  c.latency.max_latency = l.positive("max_latency");
  c.latency.min_kicks = l.integer("min_kicks", 2, 100000);
  JsonConfig::Node z = root.at("randomize");
  try {
    c.randomize.across = parse_randomize_across(z.string("across"));
  } catch (const std::invalid_argument& e) {
    z.fail("across", e.what());
  }
  c.randomize.cut_sigmas = z.number("cut_sigmas", 0.1, 10);
  c.randomize.floor = z.number("floor", 0, 1);
  c.randomize.attempts = z.integer("attempts", 1, 100000);
  JsonConfig::Node k = root.at("contacts");
  {
    std::stringstream names(k.string("games"));
    for (std::string g; std::getline(names, g, ',');)
      if (!g.empty()) c.contacts.games.push_back(g);
    if (c.contacts.games.empty()) k.fail("games", "no games named");
  }
  c.contacts.trials = k.integer("trials", 1, 100000);
  c.contacts.seed = k.uint64("seed");
  c.contacts.algorithm = k.string("algorithm");
  c.contacts.max_evaluations = k.integer("max_evaluations", 1, 100000);
  c.contacts.initial_step = k.number("initial_step", 1e-4, 1);
  c.contacts.xtol = k.number("xtol", 0, 1);
  c.contacts.sensitivity_step = k.number("sensitivity_step", 1e-4, 0.5);
  JsonConfig::Node ps = k.at("params");
  for (const auto& [name, v] : doc.json().at("contacts").at("params").items()) {
    if (!name.empty() && name[0] == '_') continue;
    JsonConfig::Node p = ps.at(name);
    CalibrationConfig::ContactParam cp;
    cp.name = name;
    cp.file = p.string("file");
    cp.key = p.string("key");
    cp.index = p.integer("index", -1, 1000);
    const std::array<double, 2> bounds = p.numbers<2>("bounds", -1e9, 1e9);
    if (!(bounds[0] < bounds[1])) p.fail("bounds", "the lower bound is not below the upper");
    cp.lo = bounds[0];
    cp.hi = bounds[1];
    c.contacts.params.push_back(cp);
  }
  if (c.contacts.params.empty()) k.fail("params", "no parameters");
  JsonConfig::Node r = root.at("roll_reference");
  c.roll.speed = r.positive("speed");
  c.roll.x0 = r.number("x0", -0.6, 0.6);
  c.roll.y = r.number("y", -0.3, 0.3);
  c.roll.seconds = r.number("seconds", 0.1, 10);
  doc.finish();
  return c;
}

}  // namespace kicker
