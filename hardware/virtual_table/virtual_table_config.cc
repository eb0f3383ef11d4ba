#include "kicker/hardware/virtual_table/virtual_table.h"

#include <cmath>
#include <string>

#include "kicker/env/opponents/registry.h"
#include "kicker/hardware/can/config_section.h"

namespace kicker {

VirtualTableConfig VirtualTableConfig::load(const std::filesystem::path& hardware_json) {
  JsonConfig doc = load_config_section(hardware_json, "virtual_table");
  JsonConfig::Node n = doc.root().at("virtual_table");
  VirtualTableConfig c;
  const std::filesystem::path env = n.file_path("env");
  const std::string opponent = n.string("opponent");
  bool known = false;
  for (const std::string& name : opponent_names()) known = known || name == opponent;
  if (!known) n.fail("opponent", "'" + opponent + "' is no opponent of env/opponents/registry.h");
  const std::filesystem::path camera = n.file_path("camera");
  c.pixel_noise = n.number("pixel_noise", 0.0, 100.0);
  c.render_samples = n.integer("render_samples", -1, 16);
  c.drive_step = n.number("drive_step", 1e-4, 0.02);
  c.serve_delay = n.number("serve_delay", 0.0, 60.0);
  c.startup_seconds = n.number("startup_seconds", 0.0, 60.0);
  doc.finish();
  c.env = MdpEnvConfig::load(env);
  c.env.opponent = opponent;
  c.camera = CameraConfig::load(camera);
  c.drives = DrivesConfig::load(hardware_json);
  const double period = c.env.sim.control_period;
  const double steps = period / c.drive_step;
  if (std::abs(steps - std::round(steps)) > 1e-6)
    n.fail("drive_step", "must divide the control period (" + std::to_string(period) + " s) into whole steps");
  if (std::abs(c.drives.sync_period - period) > 1e-9)
    doc.root().at("virtual_table").fail("env", "its control period differs from drives.sync_period");
  const auto& below = c.env.sim.table.cameras;
  if (c.camera.source.width != below.below_width || c.camera.source.height != below.below_height)
    n.fail("camera", "its image size differs from the table's below camera (the calibration is rendered at that size)");
  return c;
}

}  // namespace kicker
