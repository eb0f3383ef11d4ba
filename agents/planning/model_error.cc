#include "kicker/agents/planning/model_error.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/atomic_file.h"

namespace kicker {
namespace {
void perturb(TableConfig::Contact& c, double e) {
  c.friction[0] *= 1 + e;
  c.friction[2] *= 1 + e;
  c.solref[1] *= 1 - e;
}
}  // namespace

SimConfig mismatched_model(const SimConfig& sim, double e, const std::filesystem::path& dir) {
  if (!(e >= 0 && e < 0.9)) throw std::invalid_argument("mismatched_model: the mismatch must be in [0, 0.9)");
  if (e == 0) return sim;
  SimConfig m = sim;
  TableConfig& t = m.table;
  perturb(t.contacts.ball_field, e);
  perturb(t.contacts.ball_figure, e);
  perturb(t.contacts.ball_wall, e);
  for (RodTypeConfig& r : t.rods) {
    r.slide_speed *= 1 - e;
    r.slide_accel *= 1 - e;
  }
  t.rotary.speed *= 1 - e;
  t.rotary.accel *= 1 - e;
  m.camera.noise_sigma *= 1 + e;
  // one file per mismatch, the same text for the same config
  char name[64];
  std::snprintf(name, sizeof name, "planning_model_%.4f.xml", e);
  std::filesystem::create_directories(dir);
  m.model_file = dir / name;
  write_file_atomic(m.model_file, table_mjcf(t));
  return m;
}

}  // namespace kicker
