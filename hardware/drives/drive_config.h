// DrivesConfig: the robot's eight CiA 402 drives (4 rods × slide + turn),
// from the "drives" section of configs/hardware.json plus the limits of
// configs/table.json (travel, speed, acceleration, force/torque), so that the
// simulator and the real table share one set of limits.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "kicker/env/world/json_config.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

enum class AxisKind { Slide = 0, Turn = 1 };  // slide: m, N; turn: rad, N·m
inline constexpr int kAxes = 2 * kRodsPerTeam;
inline int axis_index(RodRole rod, AxisKind kind) { return 2 * static_cast<int>(rod) + static_cast<int>(kind); }

struct AxisConfig {
  std::string name;                       // "defender.slide"
  RodRole rod = RodRole::Goalkeeper;
  AxisKind kind = AxisKind::Slide;
  std::uint8_t node_id = 0;               // CANopen node 1..127
  // encoder: counts = offset + direction · counts_per_unit · (m or rad)
  double counts_per_unit = 1;
  int direction = 1;                      // +1 or −1
  std::int32_t offset_counts = 0;
  // current: force (N) or torque (N·m) at the rod per motor ampere
  double force_per_amp = 1;
  double rated_current = 1;               // A, 0x6075
  double peak_current = 1;                // A, what the drive can deliver
  // hardware limits in SI (from table.json)
  double max_force = 0;                   // N or N·m → 0x6073
  double max_speed = 0;                   // m/s or rad/s → 0x607F
  double max_accel = 0;                   // m/s² or rad/s² → 0x60C5/0x60C6
  bool position_limited = false;          // slide: software limits 0x607D
  double min_position = 0, max_position = 0;  // m
};

struct DrivesConfig {
  enum class Mode { CyclicSynchronousPosition, ProfilePosition };
  Mode mode = Mode::CyclicSynchronousPosition;
  double sync_period = 0.02;               // s: one SYNC per control cycle
  std::uint8_t master_node_id = 1;         // the master's heartbeat id (0x700 + id)
  double master_heartbeat_period = 0.05;   // s, the master's producer heartbeat
  double drive_heartbeat_period = 0.02;    // s, written to the drives' 0x1017
  double drive_consumer_timeout = 0.15;    // s, written to the drives' 0x1016
  int heartbeat_timeout_cycles = 3;        // cycles without a heartbeat → lost
  double sdo_timeout = 0.05;               // s per SDO request
  int sdo_retries = 2;                     // repeats of a timed-out request
  double boot_timeout = 2.0;               // s from start() to Operational
  int abort_connection_option = 3;         // 0x6007: 1 fault, 2 disable voltage, 3 quick stop (0, none, is refused)
  std::array<AxisConfig, kAxes> axes{};    // by axis_index()

  const AxisConfig& axis(RodRole rod, AxisKind kind) const { return axes[axis_index(rod, kind)]; }

  // reads the "drives" section and the table it names; throws ConfigError
  // naming the file and key
  static DrivesConfig load(const std::filesystem::path& file);
  static DrivesConfig from(const JsonConfig::Node& drives, const TableConfig& table);
};

}  // namespace kicker
