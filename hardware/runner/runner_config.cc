#include "kicker/hardware/runner/runner_config.h"

#include <cmath>
#include <string>

#include "kicker/hardware/can/config_section.h"

namespace kicker {

namespace {

SafetyConfig load_safety(const JsonConfig::Node& n) {
  SafetyConfig s;
  s.command_timeout_cycles = n.integer("command_timeout_cycles", 1, 50);
  s.hold_cycles = n.integer("hold_cycles", 0, 50);
  s.transmit_fail_cycles = n.integer("transmit_fail_cycles", 1, 50);
  s.camera_stale = n.positive("camera_stale");
  s.stop_seconds = n.positive("stop_seconds");
  s.safe_slide = n.number("safe_slide", -1, 1);
  s.safe_angle = n.number("safe_angle", -3.2, 3.2);
  s.safe_speed_fraction = n.number("safe_speed_fraction", 0.01, 1);
  return s;
}

}  // namespace

RunnerConfig RunnerConfig::load(const std::filesystem::path& hardware_json) {
  JsonConfig doc = load_config_section(hardware_json, "runner");
  JsonConfig::Node r = doc.root().at("runner");
  RunnerConfig c;
  c.period = r.positive("period");
  c.boot_cycles = r.integer("boot_cycles", 1, 100000);
  c.camera_latency = r.number("camera_latency", 0, 1);
  c.encoder_max_age = r.number("encoder_max_age", 0, 1);
  c.table = TableConfig::load(r.file_path("table"));
  c.world = WorldModelConfig::load(r.file_path("world"));
  c.actions = ActionConfig::load(r.file_path("actions"));
  c.player = PlayerConfig::load(r.file_path("player"));
  c.adp = AdpConfig::load(r.file_path("adp"));
  c.camera = CameraConfig::load(r.file_path("camera"));
  c.safety = load_safety(r.at("safety"));
  JsonConfig::Node p = r.at("planning");
  c.planning.sweeps_per_cycle = p.integer("sweeps_per_cycle", 0, 1000000);
  c.planning.converge_at_decision = p.boolean("converge_at_decision");
  c.log_observations = r.boolean("log_observations");
  c.log_queue = r.integer("log_queue", 1, 1 << 20);
  JsonConfig::Node rt = r.at("realtime");
  c.realtime.priority = rt.integer("priority", 1, 99);
  c.realtime.cpu = rt.integer("cpu", -1, 1023);
  doc.finish();
  c.drives = DrivesConfig::load(hardware_json);
  if (std::abs(c.drives.sync_period - c.period) > 1e-9)
    r.fail("period", "must equal drives.sync_period (" + std::to_string(c.drives.sync_period) +
                         " s): one SYNC per control cycle");
  return c;
}

}  // namespace kicker
