#include "kicker/env/world/table_config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

TableConfig::Contact read_contact(const JsonConfig::Node& n) {
  TableConfig::Contact c;
  c.condim = n.integer("condim", 1, 6);
  if (c.condim != 1 && c.condim != 3 && c.condim != 4 && c.condim != 6)
    n.fail("condim", "must be 1, 3, 4 or 6 (MuJoCo's contact dimensions)");
  c.friction = n.numbers<3>("friction", 0.0, 10.0);
  c.solref = n.numbers<2>("solref", 1e-5, 10.0);
  c.solimp = n.numbers<3>("solimp", 0.0, 1.0);
  if (!(c.solimp[0] <= c.solimp[1] && c.solimp[1] < 1.0 && c.solimp[2] > 0.0))
    n.fail("solimp", "must be dmin <= dmax < 1 and a width > 0 (MuJoCo's impedance)");
  return c;
}
}  // namespace

const char* rod_role_name(RodRole role) {
  switch (role) {
    case RodRole::Goalkeeper: return "goalkeeper";
    case RodRole::Defender: return "defender";
    case RodRole::Midfield: return "midfield";
    case RodRole::Attacker: return "attacker";
  }
  return "?";
}

std::optional<TableConfig::Schedule> TableConfig::schedule_from_name(const std::string& name) {
  if (name == "adaptive") return Schedule::Adaptive;
  if (name == "fine") return Schedule::Fine;
  if (name == "coarse") return Schedule::Coarse;
  return std::nullopt;
}

double TableConfig::raised(double x, double y) const {
  const double L = field.length, W = field.width, g = field.goal_width;
  // a corner ramp: height grows with the distance from its foot, the line
  // from (±L/2, ±g/2) at 45° to the side wall, and is corner_ramp_height in
  // the corner, (W − g) / (2√2) from the foot
  const double foot = (std::abs(x) - L / 2 + std::abs(y) - g / 2) / std::numbers::sqrt2;
  const double corner = (W - g) / (2 * std::numbers::sqrt2);
  const double ramp = std::max(0.0, foot) * field.corner_ramp_height / corner;
  const double strip =
      std::max(0.0, std::abs(y) - (W / 2 - field.side_strip_width)) * field.side_strip_height / field.side_strip_width;
  return std::max(ramp, strip);
}

TableConfig TableConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  TableConfig t;

  JsonConfig::Node f = root.at("field");
  t.field.length = f.number("length", 0.3, 3.0);
  t.field.width = f.number("width", 0.2, 2.0);
  t.field.goal_width = f.number("goal_width", 0.05, t.field.width);
  t.field.goal_depth = f.number("goal_depth", 0.01, 0.5);
  t.field.goal_height = f.number("goal_height", 0.01, 0.5);
  t.field.wall_height = f.number("wall_height", 0.01, 0.5);
  t.field.wall_thickness = f.number("wall_thickness", 0.001, 0.2);
  t.field.corner_ramp_height = f.number("corner_ramp_height", 0.0, 0.05);
  t.field.side_strip_width = f.number("side_strip_width", 0.001, t.field.width / 4);
  t.field.side_strip_height = f.number("side_strip_height", 0.0, t.field.side_strip_width);

  JsonConfig::Node s = root.at("surface");
  t.surface.thickness = s.number("thickness", 0.001, 0.1);
  t.surface.rgba = s.numbers<4>("rgba", 0.0, 1.0);

  JsonConfig::Node b = root.at("ball");
  t.ball.radius = b.number("radius", 0.005, 0.05);
  t.ball.mass = b.number("mass", 0.001, 0.5);

  JsonConfig::Node r = root.at("rod");
  t.rod.axis_height = r.number("axis_height", 2 * t.ball.radius, 0.5);
  t.rod.radius = r.number("radius", 0.001, 0.05);
  t.rod.length = r.number("length", t.field.width, 3.0);

  JsonConfig::Node g = root.at("figure");
  t.figure.mass = g.number("mass", 0.001, 5.0);
  t.figure.foot_clearance = g.number("foot_clearance", 0.0, 0.02);
  t.figure.top_offset = g.number("top_offset", 0.0, t.rod.axis_height / 2);
  t.figure.thickness = g.number("thickness", 0.002, 0.1);
  t.figure.width = g.number("width", t.figure.thickness, 0.1);

  JsonConfig::Node ct = root.at("contacts");
  t.contacts.ball_field = read_contact(ct.at("ball_field"));
  t.contacts.ball_figure = read_contact(ct.at("ball_figure"));
  t.contacts.ball_wall = read_contact(ct.at("ball_wall"));

  JsonConfig::Node rods = root.at("rods");
  for (int i = 0; i < kRodsPerTeam; ++i) {
    JsonConfig::Node n = rods.at(rod_role_name(static_cast<RodRole>(i)));
    RodTypeConfig& c = t.rods[i];
    c.x = n.number("x", -t.field.length / 2, t.field.length / 2);
    c.figures = n.integer("figures", 1, 11);
    c.spacing = n.number("spacing", 0.0, t.field.width);
    c.travel = n.number("travel", 0.0, t.field.width / 2);
    c.rod_mass = n.number("rod_mass", 0.01, 20.0);
    c.slide_speed = n.positive("slide_speed");
    c.slide_accel = n.positive("slide_accel");
    c.slide_force_max = n.positive("slide_force_max");
    c.torque_max = n.positive("torque_max");
    if (c.figures > 1 && c.spacing <= 2 * t.ball.radius)
      n.fail("spacing", "must exceed the ball diameter when a rod has several figures");
  }
  for (int i = 1; i < kRodsPerTeam; ++i)
    if (!(t.rods[i].x > t.rods[i - 1].x))
      rods.fail(rod_role_name(static_cast<RodRole>(i)),
                "rod x positions must increase from goalkeeper to attacker");

  JsonConfig::Node rot = root.at("rotary");
  t.rotary.speed = rot.positive("speed");
  t.rotary.accel = rot.positive("accel");
  t.rotary.torque_scale = rot.number("torque_scale", 0.05, 20.0);

  JsonConfig::Node sv = root.at("servo");
  t.servo.slide_bandwidth_hz = sv.number("slide_bandwidth_hz", 0.1, 500.0);
  t.servo.hinge_bandwidth_hz = sv.number("hinge_bandwidth_hz", 0.1, 500.0);
  t.servo.damping_ratio = sv.number("damping_ratio", 0.05, 10.0);
  t.servo.slide_armature = sv.number("slide_armature", 0.0, 100.0);
  t.servo.hinge_armature = sv.number("hinge_armature", 0.0, 1.0);
  t.servo.slide_damping = sv.number("slide_damping", 0.0, kInf);
  t.servo.hinge_damping = sv.number("hinge_damping", 0.0, kInf);

  JsonConfig::Node bands = root.at("bands");
  t.bands.kickable = bands.number("kickable", 0.0, 0.2);
  t.bands.lock_outer = bands.number("lock_outer", t.bands.kickable, 0.3);

  t.regions.width = root.at("regions").number("width", 0.01, t.field.width / 5);

  JsonConfig::Node sc = root.at("speed_classes");
  t.speed_classes.still = sc.positive("still");
  t.speed_classes.slow = sc.number("slow", t.speed_classes.still, 100.0);
  t.speed_classes.medium = sc.number("medium", t.speed_classes.slow, 100.0);

  JsonConfig::Node ph = root.at("physics");
  t.physics.timestep = ph.number("timestep", 1e-5, 0.01);
  t.physics.gravity = ph.number("gravity", 0.0, 100.0);
  t.physics.impratio = ph.number("impratio", 1.0, 1000.0);
  const std::optional<Schedule> schedule = schedule_from_name(ph.string("schedule"));
  if (!schedule) ph.fail("schedule", "must be adaptive, fine or coarse");
  t.physics.schedule = *schedule;
  t.physics.min_timestep = ph.number("min_timestep", 1e-6, t.physics.timestep);
  {
    const double k = std::log2(t.physics.timestep / t.physics.min_timestep);
    if (std::abs(k - std::round(k)) > 1e-9)
      ph.fail("min_timestep", "must be timestep / 2^k");
  }
  t.physics.max_approach = ph.number("max_approach", 1e-5, 0.1);
  t.physics.margin = ph.number("margin", 0.0, 0.1);
  t.physics.free_steps = ph.boolean("free_steps");
  t.physics.partial_steps = ph.boolean("partial_steps");
  t.physics.rest_steps = ph.boolean("rest_steps");
  t.physics.rest_speed = ph.number("rest_speed", 0.0, 1e-3);
  t.physics.rest_acceleration = ph.number("rest_acceleration", 0.0, 0.1);
  {
    const std::string solver = ph.string("free_solver");
    if (solver == "Newton") {
      t.physics.free_solver = Physics::Solver::Newton;
    } else if (solver == "CG") {
      t.physics.free_solver = Physics::Solver::CG;
    } else {
      ph.fail("free_solver", "must be Newton or CG");
    }
  }
  t.physics.newton_below = ph.number("newton_below", 0.0, 10.0);
  t.physics.near_pairs = ph.boolean("near_pairs");
  t.physics.near_pair_slack = ph.number("near_pair_slack", 0.0, 0.1);
  t.physics.limit_worlds = ph.boolean("limit_worlds");
  t.physics.contact_steps = ph.boolean("contact_steps");
  t.physics.contact_slack = ph.number("contact_slack", 0.0, 0.1);

  JsonConfig::Node cam = root.at("cameras");
  t.cameras.below_width = cam.integer("below_width", 16, 4096);
  t.cameras.below_height = cam.integer("below_height", 16, 4096);
  t.cameras.below_distance = cam.number("below_distance", 0.05, 5.0);
  t.cameras.top_height = cam.number("top_height", 0.1, 10.0);
  t.cameras.top_back = cam.number("top_back", 0.0, 10.0);
  t.cameras.offscreen_width = cam.integer("offscreen_width", t.cameras.below_width, 8192);
  t.cameras.offscreen_height = cam.integer("offscreen_height", t.cameras.below_height, 8192);

  if (t.leg_length() <= t.figure.top_offset)
    g.fail("top_offset", "the leg must start above the foot");
  doc.finish();
  return t;
}

}  // namespace kicker
