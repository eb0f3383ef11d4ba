// What `kicker run` and `kicker virtual-table` share: the selector that
// plays on the table (a pretrained table's AdpAgent, learning on with
// --learn, or a baseline), the run log, and saving a learned table
// atomically when the run ends (also on Ctrl-C / SIGTERM).
#pragma once

#include <array>
#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_args.h"
#include "kicker/agents/adp/adp_agent.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/env/mdp/mdp_model.h"
#include "kicker/env/mdp/selector.h"
#include "kicker/hardware/runner/runner.h"
#include "kicker/hardware/runner/cycle_recording.h"
#include "kicker/hardware/runner/runner_config.h"

namespace kicker::cli {

// the command's own options, then --table, --selector, --learn, --save, --log, --record, --seed, --console
std::vector<CliArgs::Option> robot_options(std::vector<CliArgs::Option> own);

struct RobotPlayer {
  std::unique_ptr<MdpModel> model;
  std::optional<TableData> data;     // the table loaded
  std::unique_ptr<AdpAgent> agent;   // with a table
  std::unique_ptr<Selector> baseline;  // without
  std::unique_ptr<RunnerController> controller;  // --selector calibration: plays in place of the Player
  std::string what;                  // the table's file or the baseline's name
  std::filesystem::path save_to;     // where a learning table is saved (empty: not learning)
  std::uint64_t seed = 1;

  // the other Dribble forms, made when the console switches to one: a
  // baseline on that form's model, or a table of that form learning from
  // nothing as the loaded one learns (a table holds one form's experience)
  struct Form {
    std::unique_ptr<MdpModel> model;
    std::unique_ptr<AdpAgent> agent;
    std::unique_ptr<Selector> baseline;
  };
  std::array<Form, kNumDribbleForms> forms;

  Selector& selector() { return agent ? static_cast<Selector&>(*agent) : *baseline; }
};

// what plays a Dribble form: the loaded table's own (or the baseline's first)
// form, else one made in `p.forms`; throws std::logic_error for a player
// that cannot play `form` (the planner)
struct FormPlayer {
  const MdpModel& model;
  Selector& selector;
  AdpAgent* agent;  // null: a baseline
};
FormPlayer form_player(RobotPlayer& p, DribbleForm form);

// builds the player from the options; a table's own transient rules
// replace config.player (what was pretrained is what plays)
RobotPlayer robot_player_from_args(const CliArgs& args, RunnerConfig& config, const std::string& command);
// the recorder of --record DIR (null without it), for kicker fit; call it
// after every config is loaded that the robot's side uses (it keeps them)
std::unique_ptr<CycleRecorder> recorder_from_args(const CliArgs& args, const RunnerConfig& config);
// saves the learning table (if any) and says so on `out`
void save_learned(const RobotPlayer& p, std::ostream& out);

// SIGINT and SIGTERM set the flag while an instance lives
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  const std::atomic<bool>& flag() const;
  // sets the flag as a signal would (the console's "stop")
  static void request();
};

}  // namespace kicker::cli
