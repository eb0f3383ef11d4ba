#include "kicker/env/sim/sim_config.h"

#include <cmath>
#include <functional>

#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

std::filesystem::path generated_model_file(const TableConfig& table) {
  const std::string xml = table_mjcf(table);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "kicker-mjcf";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / ("table-" + std::to_string(std::hash<std::string>{}(xml)) + ".xml");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) write_file_atomic(file, xml);
  return file;
}

int SimConfig::substeps() const {
  return static_cast<int>(std::lround(control_period / table.physics.timestep));
}

SimConfig SimConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  SimConfig c;
  c.table = TableConfig::load(root.file_path("table"));
  c.model_file = root.file_path("model");
  // an overlay that changes the table (contacts, drives, ...) changes its
  // model too: the MJCF is generated from the overlaid table into a file
  // named by its content, beside the other generated models
  bool changed = false;
  for (const ConfigOverlay& o : active_overlays()) changed = changed || o.entry_for(root.file_path("table"));
  if (changed) c.model_file = generated_model_file(c.table);
  c.control_period = root.number("control_period", 1e-3, 1.0);
  double ratio = c.control_period / c.table.physics.timestep;
  if (std::abs(ratio - std::round(ratio)) > 1e-6)
    root.fail("control_period", "must be an integer multiple of the table's physics.timestep");

  JsonConfig::Node cam = root.at("camera");
  c.camera.noise_sigma = cam.number("noise_sigma", 0.0, 0.1);
  c.camera.latency_cycles = cam.integer("latency_cycles", 0, 50);
  c.camera.drop_probability = cam.number("drop_probability", 0.0, 1.0);

  JsonConfig::Node enc = root.at("encoders");
  c.encoders.slide_noise = enc.number("slide_noise", 0.0, 0.1);
  c.encoders.angle_noise = enc.number("angle_noise", 0.0, 1.0);

  JsonConfig::Node out = root.at("out_of_play");
  c.out_of_play.margin = out.number("margin", 0.0, 1.0);
  c.out_of_play.min_z = out.number("min_z", -1.0, 0.0);
  c.out_of_play.max_z = out.number("max_z", 0.05, 5.0);
  doc.finish();
  return c;
}

}  // namespace kicker
