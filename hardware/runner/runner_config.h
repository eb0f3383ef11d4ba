// RunnerConfig: the hardware runner, the "runner" section of
// configs/hardware.json plus the files it names: the table (geometry and
// motor limits), the world model, the actions, the Player's transient rules
// and the ADP agent's configuration — the same files the simulator uses, so
// what was pretrained is what plays. Errors name the file and the key.
#pragma once

#include <filesystem>

#include "kicker/agents/adp/adp_config.h"
#include "kicker/env/actions/action_config.h"
#include "kicker/env/mdp/player_config.h"
#include "kicker/env/world/table_config.h"
#include "kicker/env/world/world_model.h"
#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/drives/drive_config.h"

namespace kicker {

// the SafetySupervisor's numbers ("runner.safety")
struct SafetyConfig {
  int command_timeout_cycles = 2;  // cycles without a fresh Player command → hold
  int hold_cycles = 2;             // then this many cycles holding → quick stop
  int transmit_fail_cycles = 2;    // cycles in a row with frames refused by the transport → quick stop
  double camera_stale = 0.1;       // s without a camera frame → ball unknown, safe pose
  double stop_seconds = 0.5;       // s of quick stop before the drives are disabled
  double safe_slide = 0;           // m: the safe pose, every rod (figures hanging down)
  double safe_angle = 0;           // rad
  double safe_speed_fraction = 0.25;  // of the axis's speed and acceleration limit, towards the safe pose
};

// planning during play ("runner.planning"): Dyna-style, never blocking the cycle
struct RunnerPlanning {
  int sweeps_per_cycle = 20;        // evaluation sweeps of plan() after each cycle's work
  bool converge_at_decision = true; // to convergence before choosing at a decision point
};

struct RunnerConfig {
  double period = 0.02;              // s: the control cycle (50 Hz, the camera's rate)
  int boot_cycles = 250;             // cycles to wait for the drives' boot and enable
  double camera_latency = 0;         // s from a frame's exposure to its arrival
  double encoder_max_age = 0.04;     // s: encoders extrapolated to now by at most this
  TableConfig table;
  WorldModelConfig world;
  ActionConfig actions;
  PlayerConfig player;
  AdpConfig adp;
  DrivesConfig drives;
  CameraConfig camera;
  SafetyConfig safety;
  RunnerPlanning planning;
  bool log_observations = true;      // one "obs" line per cycle in the log
  int log_queue = 1024;              // lines the run log's queue holds (RunLog)
  struct Realtime {
    int priority = 80;               // SCHED_FIFO priority of the loop's thread, 1..99
    int cpu = 1;                     // the core the loop is pinned to; −1: not pinned
  } realtime;                        // kicker run --realtime (realtime.h)

  static RunnerConfig load(const std::filesystem::path& hardware_json);
};

}  // namespace kicker
