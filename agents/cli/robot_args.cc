#include "robot_args.h"

#include <csignal>
#include <ostream>
#include <stdexcept>

#include "kicker/agents/baselines/calibration_routine.h"
#include "kicker/agents/baselines/clear_model.h"
#include "kicker/agents/baselines/decision_tree.h"
#include "console_args.h"
#include "kicker/agents/planning/planner_setup.h"
#include "kicker/env/world/paths.h"
#include "planner_args.h"

namespace kicker::cli {

namespace {
std::atomic<bool> g_stop{false};

// the calibration routine in the runner's controller slot
class RoutineController final : public RunnerController {
 public:
  explicit RoutineController(const CalibrationRoutine& routine) : routine_(routine) {}
  bool update(const Observation& obs, RodCommands& commands) override {
    routine_.update(obs, commands);
    return true;
  }

 private:
  CalibrationRoutine routine_;
};
void on_signal(int) { g_stop = true; }
}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
const std::atomic<bool>& StopOnSignal::flag() const { return g_stop; }
void StopOnSignal::request() { g_stop = true; }

std::vector<CliArgs::Option> robot_options(std::vector<CliArgs::Option> own) {
  std::vector<CliArgs::Option> shared = {{"table", "FILE", "a pretrained table (kicker train); it plays its converged policy", ""},
          {"selector", "decision-tree|clear-model|random|planner|calibration",
           "a baseline instead of a table; calibration: the recording routine of docs/calibration.md\n"
           "(configs/calibration_routine.json) in place of the Player", ""},
          {"learn", "blocked|dynamic", "the table goes on learning with this opponent weighting; saved at the end", ""},
          {"save", "FILE", "where a learning table is saved (default: the --table file itself)", ""},
          {"log", "FILE", "the run log, one JSON object per line (appended)", ""},
          {"record", "DIR", "keep every cycle's camera, encoders and commands and the configs used, for kicker fit", ""},
          {"seed", "S", "random seed (exploration, the virtual table)", "1"},
          console_option()};
  own.insert(own.end(), shared.begin(), shared.end());
  for (CliArgs::Option& o : planner_options()) own.push_back(o);
  return own;
}

RobotPlayer robot_player_from_args(const CliArgs& args, RunnerConfig& config, const std::string& command) {
  const std::string table = args.optional_str("table"), selector = args.optional_str("selector");
  if (table.empty() == selector.empty()) throw UsageError("kicker " + command + ": give either --table FILE or --selector NAME");
  const std::string learn = args.optional_str("learn");
  if (!learn.empty() && table.empty()) throw UsageError("kicker " + command + ": --learn needs --table");
  RobotPlayer p;
  const std::uint64_t seed = args.seed("seed");
  p.seed = seed;
  if (!table.empty()) {
    p.data = load_table(table);
    p.model = std::make_unique<MdpModel>(p.data->form);
    AdpConfig adp = p.data->config;
    if (!learn.empty()) {
      std::optional<Weighting> w = weighting_from_name(learn);
      if (!w) throw UsageError("kicker " + command + ": --learn must be blocked or dynamic");
      adp.weighting = *w;
    }
    p.agent = std::make_unique<AdpAgent>(*p.model, adp, p.data->rewards, seed);
    p.data->apply_to(*p.agent);
    p.agent->iterate_offline();
    p.agent->set_learning(!learn.empty());
    config.player = p.data->player;  // the transient rules saved with the table
    config.adp = adp;
    p.what = table;
    if (!learn.empty()) p.save_to = args.optional_str("save").empty() ? table : args.str("save");
  } else {
    p.model = std::make_unique<MdpModel>(DribbleForm::Combined);
    if (selector == "decision-tree") p.baseline = std::make_unique<DecisionTreeSelector>(*p.model);
    else if (selector == "clear-model") p.baseline = std::make_unique<ClearModelSelector>(*p.model);
    else if (selector == "random") p.baseline = std::make_unique<RandomSelector>(seed);
    else if (selector == "calibration") {
      // the routine drives the rods itself; the Player (and its selector) rests
      p.controller = std::make_unique<RoutineController>(CalibrationRoutine(
          config.table, CalibrationRoutineConfig::load(data_path("configs/calibration_routine.json"))));
      p.baseline = std::make_unique<RandomSelector>(seed);
    }
    else if (selector == "planner") {
      // the planner's simulator from its config; the robot's own world
      // model, actions and transient rules from the runner's
      const PlannerConfig pc = planner_config_from_args(args, command);
      MdpEnvConfig env = MdpEnvConfig::load(pc.simulator);
      env.world = config.world;
      env.actions = config.actions;
      env.player = config.player;
      p.baseline = make_planning_tree(planner_setup(pc, env, planner_scratch_dir()), *p.model);
    } else throw UsageError("kicker " + command + ": --selector must be decision-tree, clear-model, random, planner or calibration");
    p.what = selector;
  }
  return p;
}

FormPlayer form_player(RobotPlayer& p, DribbleForm form) {
  if (form == p.model->form()) return {*p.model, p.selector(), p.agent.get()};
  RobotPlayer::Form& f = p.forms[static_cast<std::size_t>(form)];
  if (!f.model) {
    auto model = std::make_unique<MdpModel>(form);
    if (p.agent) {
      f.agent = std::make_unique<AdpAgent>(*model, p.agent->config(), p.agent->rewards(), p.seed);
      f.agent->iterate_offline();
      f.agent->set_learning(!p.save_to.empty());
    } else if (p.what == "decision-tree") {
      f.baseline = std::make_unique<DecisionTreeSelector>(*model);
    } else if (p.what == "clear-model") {
      f.baseline = std::make_unique<ClearModelSelector>(*model);
    } else if (p.what == "random") {
      f.baseline = std::make_unique<RandomSelector>(p.seed);
    } else {
      throw std::logic_error("the " + p.what + " baseline plays the " + dribble_form_name(p.model->form()) +
                             " form only");
    }
    f.model = std::move(model);
  }
  return {*f.model, f.agent ? static_cast<Selector&>(*f.agent) : *f.baseline, f.agent.get()};
}

std::unique_ptr<CycleRecorder> recorder_from_args(const CliArgs& args, const RunnerConfig& config) {
  const std::string dir = args.optional_str("record");
  if (dir.empty()) return nullptr;
  return std::make_unique<CycleRecorder>(dir, config.period, config.camera_latency);
}

void save_learned(const RobotPlayer& p, std::ostream& out) {
  if (!p.agent || p.save_to.empty()) return;
  TableData data = TableData::from_agent(*p.agent, p.data->player, p.data->info);
  save_table(p.save_to, data, p.agent.get());
  out << "saved the learned table to " << p.save_to.string() << "\n";
}

}  // namespace kicker::cli
