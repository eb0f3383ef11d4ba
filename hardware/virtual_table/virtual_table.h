// VirtualTable: the simulated table as the robot's world, for the hardware
// runner. It renders the under-table camera (OSMesa, the
// camera.json image size) into a FrameSource and emulates the robot's eight
// CiA 402 drives (FakeCia402Drive) on a user-space CAN transport; the
// simulated rods move as the drives command them, the opponent (Blocked by
// default) plays the other side, and a referee serves the ball, counts
// goals and serves again after a goal, a stalled or an out-of-play ball, by
// MdpEnv's rules and numbers. The runner, unchanged, plays through it: it
// sees only frames and CAN frames.
//
// Time is one ManualClock shared with the bus and the runner: advance()
// moves the world and the clock by one control period, so a run is
// deterministic and as fast as the machine allows.
//
//   ManualClock clock; InProcessBus bus(clock);
//   VirtualTable table(VirtualTableConfig::load("configs/hardware.json"), bus, clock);
//   table.reset(seed);
//   Calibration cal = table.calibrate();        // as `kicker calibrate` would
//   auto master_port = bus.attach("master");    // the runner's CAN
//   every cycle: runner.cycle(); table.advance();
//
// The drives are on ports "drive.<axis name>" ("drive.goalkeeper.slide",
// ...), node ids from hardware.json; the master may attach under any
// other name. Timing (csp, one SYNC per period): a setpoint sent at cycle k
// is reached by the rod at the end of period k (trailing by up to ~v·T/2
// while it speeds up: axis_motion.h) and reported in the TPDO of
// SYNC k + 1, which the master reads at cycle k + 2; the master's feedback
// at cycle k is the rod at the SYNC of cycle k − 1. A frame next() gives
// at cycle k shows the table latency_cycles periods before (sim.json).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "kicker/env/gym/mdp_env.h"
#include "kicker/env/sim/sim_table.h"
#include "kicker/hardware/camera/calibration.h"
#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/frame_source.h"
#include "kicker/hardware/can/clock.h"
#include "kicker/hardware/can/in_process_bus.h"
#include "kicker/hardware/drives/drive_config.h"
#include "kicker/hardware/drives/fake_cia402_drive.h"

namespace kicker {

// the "virtual_table" section of configs/hardware.json, plus the files it names
struct VirtualTableConfig {
  MdpEnvConfig env;        // the simulated table, serve and stall rules (mdp_env.json), with
                           // the section's "opponent" in place of the file's
  DrivesConfig drives;     // the drives emulated (hardware.json's "drives")
  CameraConfig camera;     // image size, calibration marks (camera.json)
  double pixel_noise = 0;  // Gaussian σ, grey levels per channel, added to rendered frames
  int render_samples = -1; // the camera renderer's multisampling (−1: the model's offsamples)
  double drive_step = 0.001;     // s: the drives are polled this often within a period
  double serve_delay = 1.0;      // s from a goal until the ball is served again
  double startup_seconds = 0.5;  // s after reset() with the ball out of view (the
                                 // runner learns its background), then the first serve

  static VirtualTableConfig load(const std::filesystem::path& hardware_json);
};

// what the referee counted since reset()
struct VirtualTableStats {
  int goals_for = 0;      // the robot scored
  int goals_against = 0;  // the opponent scored
  int serves = 0;
  int stalls = 0;         // serves after a stalled or out-of-play ball
  double sim_seconds = 0;
};

class VirtualTable {
 public:
  VirtualTable(const VirtualTableConfig& config, InProcessBus& bus, ManualClock& clock);
  ~VirtualTable();
  VirtualTable(const VirtualTable&) = delete;
  VirtualTable& operator=(const VirtualTable&) = delete;

  // a new game: the sim reset from `seed`, the ball out of the camera's view
  // for startup_seconds, the drives powered on (they send boot-up at the
  // next advance(), so start the master after it). The constructor does reset(0).
  void reset(std::uint64_t seed);
  // the calibration run of `kicker calibrate` on this table (every rod up,
  // empty-table frames, the ball on each mark), computed from rendered
  // frames; the sim's state is restored afterwards
  Calibration calibrate();
  // one control period: the clock and the drives advance in drive_step
  // steps, the simulated rods follow the drives' setpoints and limits, the
  // opponent plays, the referee acts, and the frame of the period's end is
  // rendered for camera()
  void advance();

  // frames rendered by advance(): next() gives the newest frame not yet
  // taken, or nullopt (a timeout) when there is none
  FrameSource& camera();
  const VirtualTableStats& stats() const { return stats_; }
  SimTable& sim();
  FakeCia402Drive& drive(int axis);  // by axis_index(rod, kind)
  const VirtualTableConfig& config() const { return config_; }
  // another scripted opponent (a name of opponent_names()) from the next
  // period on, seeded from `seed`; throws std::invalid_argument for an unknown name
  void set_opponent(const std::string& name, std::uint64_t seed);
  const std::string& opponent() const { return config_.env.opponent; }
  // called after every period with the simulated table (videos)
  void set_frame_callback(std::function<void(const SimTable&)> f);
  // the referee serves, counts and serves again only while this is on
  // (default); off, the ball stays where it is put (the action games set
  // their trials up themselves)
  void set_refereeing(bool on);
  // frames are rendered only while this is on (default); off, camera()
  // gives nothing and a period costs the physics only (runs and tests that
  // do not read the camera)
  void set_rendering(bool on);
  double period() const;  // s, the control period (sim.json)
  // frames are stamped with the sim time they show; this is that moment on
  // the shared clock (the two run in step from reset())
  double to_clock_time(double sim_time) const;
  // the load moved by each drive: kg (slide: rod, figures, armature) or
  // kg m² (turn: about the rod axis), from the table config as the MJCF has it
  static double axis_inertia(const TableConfig& table, const AxisConfig& axis);

 private:
  struct Impl;
  VirtualTableConfig config_;
  VirtualTableStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicker
