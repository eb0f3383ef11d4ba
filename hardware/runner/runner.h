// Runner: the hardware runner's 50 Hz loop, ros2_control's
// read → update → write at a fixed, measured period:
//   read    HardwareBody::read(): the camera's newest ball, the drives' encoders
//   update  the Player (env/mdp, the same control program as in the
//           simulator) with its Selector — a pretrained AdpAgent, learning on
//           if asked, or a baseline — then the SafetySupervisor
//   write   HardwareBody::write(): setpoints, limits and SYNC to the drives
// The Runner owns none of the hardware; it is handed the drive master, the
// camera and a clock, so the same loop runs on the robot (SocketCAN, V4L2,
// SteadyClock) and on the virtual table (in-process bus, rendered frames,
// ManualClock). A goal ends the Player's episode; the next starts when the
// ball is back. Planning is Dyna-style: a bounded number of sweeps after
// each cycle's work, to convergence at a decision point if configured.
//
//   Runner runner(config, model, master, camera, clock, selector, &agent, &log);
//   runner.start();                      // boot and enable the drives
//   every period: runner.cycle();        // or runner.run(stop, seconds)
#pragma once

#include <atomic>
#include <functional>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kicker/agents/adp/adp_agent.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/player.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/hardware/drives/drive_master.h"
#include "kicker/hardware/runner/ball_sensor.h"
#include "kicker/hardware/runner/cycle_recording.h"
#include "kicker/hardware/runner/hardware_body.h"
#include "kicker/hardware/runner/run_log.h"
#include "kicker/hardware/runner/runner_config.h"
#include "kicker/hardware/runner/safety_supervisor.h"

namespace kicker {

// what the loop counted since start()
struct RunnerStats {
  std::int64_t cycles = 0;          // cycles played (after the boot)
  std::int64_t boot_cycles = 0;
  std::int64_t decisions = 0;
  std::int64_t transitions = 0;
  std::int64_t goals_for = 0, goals_against = 0;  // as the Player saw them (goal states entered)
  std::int64_t kicks = 0;
  std::int64_t player_errors = 0;   // cycles whose update threw (no fresh command)
  std::int64_t safety_events = 0;   // supervisor state changes
  std::int64_t policy_changes = 0;  // states whose policy action changed after planning
  std::int64_t overruns = 0;        // run(): cycles that took longer than the period
  double played_seconds = 0;
  std::vector<double> cycle_seconds;   // run(): each cycle's work (s)
  std::vector<double> period_seconds;  // run() on a real-time clock: start to start of cycles (s)
};

// what the loop runs in the Player's place while it is set (the action
// games): it sees the cycle's observation and writes the rods' commands, as
// a ros2_control controller sees state and command handles only; the
// SafetySupervisor still stands between it and the drives
class RunnerController {
 public:
  virtual ~RunnerController() = default;
  // false: no fresh command this cycle (the supervisor holds, then stops)
  virtual bool update(const Observation& obs, RodCommands& commands) = 0;
};

class Runner {
 public:
  // `agent` (may be null) is the selector when it is an AdpAgent: it then
  // learns if set_learning(true) and plans; `log` may be null
  Runner(const RunnerConfig& config, const MdpModel& model, DriveMaster& master, BallSensor& camera,
         const Clock& clock, Selector& selector, AdpAgent* agent = nullptr, RunLog* log = nullptr);

  // starts the drives' boot; cycle() enables them once they are
  // operational and plays after that
  void start();
  // one cycle: read → update → write. Throws std::runtime_error when the
  // drives fail to boot (naming why) or take longer than boot_cycles.
  void cycle();
  // cycles at the configured period on a real-time clock until `stop` is
  // set or `seconds` of play have passed (< 0: no limit); on a clock that
  // does not pass by itself, `between` is called after each cycle to move
  // the world (the virtual table's advance())
  void run(const std::atomic<bool>& stop, double seconds, const std::function<void()>& between = {});
  // the rods stopped: a quick stop, then the drives disabled (SIGINT, the
  // end of a run); runs cycles until the drives report it or `max_cycles`
  void stop_rods(int max_cycles = 50, const std::function<void()>& between = {});

  // `controller` plays instead of the Player from the next cycle on; null:
  // the Player again, from a new episode
  void set_controller(RunnerController* controller);
  RunnerController* controller() const { return controller_; }
  // another MDP model (another Dribble form) with its selector's agent (may
  // be null): a new Player from the next cycle on. `model` outlives the
  // runner; the Selector given at construction forwards to the new one.
  void switch_model(const MdpModel& model, AdpAgent* agent);
  const MdpModel& model() const { return *model_; }

  // every played cycle is also given to `recorder` (may be null), for kicker fit
  void set_recorder(CycleRecorder* recorder) { recorder_ = recorder; }

  bool playing() const { return playing_; }
  const RunnerStats& stats() const { return stats_; }
  const SafetySupervisor& supervisor() const { return supervisor_; }
  SafetySupervisor& supervisor() { return supervisor_; }
  const Player& player() const { return *player_; }
  const SafetyDecision& last_decision() const { return last_decision_; }
  HardwareBody& body() { return body_; }
  const RunnerConfig& config() const { return config_; }

 private:
  SafetyInputs inputs(const Observation& obs) const;
  bool update(const Observation& obs);  // the Player's cycle; false when it threw
  void plan();
  void log_observation(const Observation& obs);
  void record(const Observation& obs);
  bool all_disabled() const;  // every drive reports a state without power to the motor

  RunnerConfig config_;
  const MdpModel* model_;
  DriveMaster& master_;
  const Clock& clock_;
  HardwareBody body_;
  std::unique_ptr<Player> player_;
  Selector& selector_;
  AdpAgent* agent_;
  RunLog* log_;
  CycleRecorder* recorder_ = nullptr;
  RunnerController* controller_ = nullptr;
  SafetySupervisor supervisor_;
  SafetyDecision last_decision_{};
  RodCommands commands_{};
  bool playing_ = false;
  bool ball_unknown_ = true;
  std::int64_t kicks_done_ = 0;
  std::uint64_t send_failures_ = 0;  // the master's count at the last cycle  // kicks of the Player's finished episodes
  std::vector<std::optional<MdpAction>> policy_;  // the policy last logged, by state id
  RunnerStats stats_;
};

}  // namespace kicker
