#include "kicker/agents/calibration/calibration_config.h"

#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {
CalibrationConfig::Axis axis(const JsonConfig::Node& n) {
  CalibrationConfig::Axis a;
  a.min_cycles = n.integer("min_cycles", 2, 1000);
  a.min_distance = n.positive("min_distance");
  a.brake_margin = n.number("brake_margin", 0, 10);
  a.loss_scale = n.positive("loss_scale");
  a.target_tolerance = n.positive("target_tolerance");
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
  c.slide = axis(root.at("slide"));
  c.hinge = axis(root.at("hinge"));
  JsonConfig::Node z = root.at("randomize");
  c.randomize.cut_sigmas = z.number("cut_sigmas", 0.1, 10);
  c.randomize.floor = z.number("floor", 0, 1);
  JsonConfig::Node r = root.at("roll_reference");
  c.roll.speed = r.positive("speed");
  c.roll.x0 = r.number("x0", -0.6, 0.6);
  c.roll.y = r.number("y", -0.3, 0.3);
  c.roll.seconds = r.number("seconds", 0.1, 10);
  doc.finish();
  return c;
}

}  // namespace kicker
