#include "kicker/hardware/drives/drive_config.h"

#include <cmath>
#include <set>

#include "kicker/hardware/can/config_section.h"

namespace kicker {

namespace {

struct KindScaling {
  double counts_per_unit, force_per_amp, rated_current, peak_current;
};

KindScaling read_kind(const JsonConfig::Node& n) {
  KindScaling k;
  k.counts_per_unit = n.number("counts_per_unit", 1.0, 1e9);
  k.force_per_amp = n.positive("force_per_amp");
  k.rated_current = n.number("rated_current", 0.001, 1000.0);
  k.peak_current = n.number("peak_current", 0.001, 1000.0);
  if (k.peak_current < k.rated_current) n.fail("peak_current", "is below rated_current");
  return k;
}

int read_direction(const JsonConfig::Node& n, const char* key) {
  int d = n.integer(key, -1, 1);
  if (d == 0) n.fail(key, "must be +1 or -1");
  return d;
}

}  // namespace

DrivesConfig DrivesConfig::from(const JsonConfig::Node& d, const TableConfig& table) {
  DrivesConfig c;
  std::string mode = d.string("mode");
  if (mode == "csp") {
    c.mode = Mode::CyclicSynchronousPosition;
  } else if (mode == "pp") {
    c.mode = Mode::ProfilePosition;
  } else {
    d.fail("mode", "expected \"csp\" (cyclic synchronous position) or \"pp\" (profile position), got \"" + mode + "\"");
  }
  c.sync_period = d.number("sync_period", 0.001, 0.255);
  c.master_node_id = static_cast<std::uint8_t>(d.integer("master_node_id", 1, 127));
  JsonConfig::Node hb = d.at("heartbeat");
  c.master_heartbeat_period = hb.number("master_period", 0.001, 65.535);
  c.drive_heartbeat_period = hb.number("drive_period", 0.001, 65.535);
  c.drive_consumer_timeout = hb.number("drive_consumer_timeout", 0.001, 65.535);
  c.heartbeat_timeout_cycles = hb.integer("master_timeout_cycles", 1, 1000);
  if (c.drive_consumer_timeout <= c.master_heartbeat_period)
    hb.fail("drive_consumer_timeout", "must exceed master_period, or the drives abort at once");
  if (c.drive_heartbeat_period >= c.heartbeat_timeout_cycles * c.sync_period)
    hb.fail("master_timeout_cycles", "the master would miss drive heartbeats sent every drive_period");
  JsonConfig::Node sdo = d.at("sdo");
  c.sdo_timeout = sdo.number("timeout", 0.001, 10.0);
  c.sdo_retries = sdo.integer("retries", 0, 10);
  c.boot_timeout = d.number("boot_timeout", 0.01, 60.0);
  // 0 (no action) would leave a drive running on after its master died
  c.abort_connection_option = d.integer("abort_connection_option", 1, 3);

  const KindScaling kinds[2] = {read_kind(d.at("slide")), read_kind(d.at("turn"))};
  JsonConfig::Node rods = d.at("rods");
  std::set<int> nodes{c.master_node_id};
  for (int r = 0; r < kRodsPerTeam; ++r) {
    const RodRole role = static_cast<RodRole>(r);
    JsonConfig::Node n = rods.at(rod_role_name(role));
    const RodTypeConfig& rt = table.rod_type(role);
    for (int k = 0; k < 2; ++k) {
      const AxisKind kind = static_cast<AxisKind>(k);
      const std::string prefix = k == 0 ? "slide" : "turn";
      AxisConfig& a = c.axes[axis_index(role, kind)];
      a.name = std::string(rod_role_name(role)) + "." + prefix;
      a.rod = role;
      a.kind = kind;
      const int node = n.integer(prefix + "_node", 1, 127);
      if (!nodes.insert(node).second) n.fail(prefix + "_node", "node id " + std::to_string(node) + " is used twice");
      a.node_id = static_cast<std::uint8_t>(node);
      a.direction = read_direction(n, (prefix + "_direction").c_str());
      a.offset_counts = n.integer(prefix + "_offset_counts", -1000000000, 1000000000);
      a.counts_per_unit = kinds[k].counts_per_unit;
      a.force_per_amp = kinds[k].force_per_amp;
      a.rated_current = kinds[k].rated_current;
      a.peak_current = kinds[k].peak_current;
      a.max_force = k == 0 ? rt.slide_force_max : rt.torque_max;
      a.max_speed = k == 0 ? rt.slide_speed : table.rotary.speed;
      a.max_accel = k == 0 ? rt.slide_accel : table.rotary.accel;
      a.position_limited = k == 0;
      a.min_position = -rt.travel;
      a.max_position = rt.travel;
      // the table's force limit must be reachable within the drive's current
      const double amps = a.max_force / a.force_per_amp;
      if (amps > a.peak_current * (1 + 1e-9))
        d.at(prefix).fail("peak_current", a.name + " needs " + std::to_string(amps) + " A for the table's limit of " +
                                             std::to_string(a.max_force) + (k == 0 ? " N" : " N m"));
      if (amps / a.rated_current * 1000.0 > 65535.0) d.at(prefix).fail("rated_current", "too small for 0x6073 (per mille, u16)");
      // every CANopen quantity must fit its 32-bit object
      if (a.max_speed * a.counts_per_unit > 2.0e9 || a.max_accel * a.counts_per_unit > 4.0e9 ||
          a.max_position * a.counts_per_unit + std::abs(double(a.offset_counts)) > 2.0e9)
        d.at(prefix).fail("counts_per_unit", a.name + ": speed, acceleration or travel overflow 32-bit counts");
    }
  }
  return c;
}

DrivesConfig DrivesConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = load_config_section(file, "drives");
  JsonConfig::Node d = doc.root().at("drives");
  TableConfig table = TableConfig::load(d.file_path("table"));
  DrivesConfig c = from(d, table);
  doc.finish();
  return c;
}

}  // namespace kicker
