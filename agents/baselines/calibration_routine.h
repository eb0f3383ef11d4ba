// CalibrationRoutine: the recording routine of `kicker run --selector
// calibration` (docs/calibration.md), a controller in ros2_control's sense
// (the runner plays it in its controller slot, in the Player's place):
// phases that excite what `kicker fit` needs, repeated until the run ends —
//   slides  every figure horizontal (the ball passes under them and rolls
//           freely: a person rolls it by hand across the field meanwhile)
//           and each rod driven from one end of its travel to the other at
//           full speed, resting a moment at each end: long speed-ups and
//           cruises of the slide drives;
//   turns   the slides held, each rotary drive turning full turns forward
//           and back at full speed: the rotary drives' top speed;
//   kicks   the kicking rod wound up behind its figures, the others up; a
//           ball laid still in front of it (by the person) is aimed at and
//           kicked at full speed: the kick's moment on the encoder against
//           the ball's start on the camera gives the camera's latency.
// It sees only the observation and writes commands with unlimited speed
// and acceleration (the supervisor clips them to the drives' limits), so
// it runs on the robot as on the virtual table. Numbers:
// configs/calibration_routine.json.
#pragma once

#include <array>
#include <filesystem>

#include "kicker/env/world/geometry.h"
#include "kicker/env/world/observation.h"
#include "kicker/env/world/rod_command.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

struct CalibrationRoutineConfig {
  double up_angle = 1.5708;  // rad: figures horizontal
  struct Slides {
    double seconds = 20, end_margin = 0.003, dwell = 0.3, arrive_tolerance = 0.004;  // s, m, s, m
  } slides;
  struct Turns {
    double seconds = 6, dwell = 0.2, arrive_tolerance = 0.05;  // s, s, rad
    int turns = 4;
  } turns;
  struct Kicks {
    double seconds = 12;                    // s (0: no kicks)
    RodRole rod = RodRole::Goalkeeper;      // the kicking rod
    double wind_angle = 1.2, follow_angle = 1.2;  // rad behind and ahead of the vertical
    std::array<double, 2> box{0.02, 0.07};  // m: the ball's x ahead of the rod's axis
    double still_tolerance = 0.004;         // m the ball may move over still_cycles
    int still_cycles = 10;
    double aim_tolerance = 0.003, dwell = 0.2, arrive_tolerance = 0.05;  // m, s, rad
  } kicks;

  // ConfigError naming the file and key
  static CalibrationRoutineConfig load(const std::filesystem::path& file);
};

class CalibrationRoutine {
 public:
  enum class Phase { Slides, Turns, Kicks };

  // `table`: the rods' travel and geometry
  CalibrationRoutine(const TableConfig& table, const CalibrationRoutineConfig& config);

  // the next update() starts from the first phase
  void reset();
  // one control cycle: the commands for the state `obs`
  void update(const Observation& obs, RodCommands& commands);

  Phase phase() const { return phase_; }
  int kicks() const { return kicks_; }

 private:
  struct Rod {
    double slide_target = 0, angle_target = 0;
    double angle_base = 0;     // the turns' resting angle (figures up)
    double rest_since = -1;    // s: arrived at the current target (−1: not yet)
  };
  void begin(Phase p, const Observation& obs);
  void kick(const Observation& obs, Rod& r);  // the kicking rod's cycle
  bool ball_still_in_box(const Observation& obs) const;
  // arrived within `tolerance` and rested `dwell`: true once per target
  static bool rested(Rod& r, double error, double tolerance, double dwell, double now);

  TableConfig table_;
  CalibrationRoutineConfig config_;
  Phase phase_ = Phase::Slides;
  double phase_start_ = 0;
  bool started_ = false;
  std::array<Rod, kRodsPerTeam> rods_{};
  enum class Kick { Wind, Aim, Swing } kick_ = Kick::Wind;
  int kicks_ = 0;
  // the ball's last still_cycles positions (a ring; NaN x: unseen)
  std::array<Vec2, 64> seen_{};
  int seen_count_ = 0, seen_next_ = 0;
};

}  // namespace kicker
