// kicker run: the hardware runner on the real table: the
// camera (V4L2) and the drives (CAN) of configs/hardware.json, the
// calibration `kicker calibrate` saved, and a pretrained table (or a
// baseline). Ctrl-C or SIGTERM stops the rods and saves a learning table.
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_args.h"
#include "commands.h"
#include "robot_args.h"
#include "robot_console.h"
#include "robot_games.h"
#include "game_report.h"
#include "run_report.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/ball_locator.h"
#include "kicker/hardware/camera/open_frame_source.h"
#include "kicker/hardware/can/can_config.h"
#include "kicker/hardware/runner/realtime.h"
#include "kicker/hardware/runner/runner.h"

namespace kicker::cli {

int cmd_run(int argc, char** argv) {
  const std::vector<CliArgs::Option> options = robot_options({
      {"config", "FILE", "the hardware config (CAN, drives, camera, runner)", "configs/hardware.json"},
      {"seconds", "T", "stop after T s of play (default: until Ctrl-C)", ""},
      {"can", "socketcan|udp", "the CAN transport (default: can.transport; udp talks to kicker drives-emulator)", ""},
      {"frames", "PATH", "camera frames from an image folder or pattern instead of the device", ""},
      {"video", "FILE", "camera frames from a video file instead of the device", ""},
      {"calibration", "FILE", "the camera calibration (default: camera.json's calibration.file)", ""},
      {"realtime", "", "run the loop with SCHED_FIFO at runner.realtime.priority, memory locked and pinned to\n"
                       "runner.realtime.cpu; says what it could not get", ""},
      {"json", "", "print the report as JSON (with --game: the game's, as kicker game prints it)", ""}});
  std::vector<CliArgs::Option> all = options;
  for (CliArgs::Option& o : game_options()) all.push_back(o);
  CliArgs args("run",
               "Play on the real table: camera in, CAN out, the same world model, Player and actions as in\n"
               "simulation, with the SafetySupervisor between the Player and the drives. With --game, an\n"
               "action game: the operator passes or places the ball when asked.",
               all);
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::filesystem::path config_file = data_path(args.str("config"));
  RunnerConfig config = RunnerConfig::load(config_file);
  RobotPlayer player = robot_player_from_args(args, config, "run");
  const std::optional<GameOptions> game = game_from_args(args, "run");
  const GameConfig games = game_config_from_args(args);

  // the hardware: CAN first (it says clearly when this machine has none),
  // then the camera and its calibration
  SteadyClock clock;
  CanConfig can_config = CanConfig::load(config_file);
  if (std::string c = args.optional_str("can"); !c.empty()) {
    if (c == "udp") can_config.transport = CanConfig::Transport::Udp;
    else if (c == "socketcan") can_config.transport = CanConfig::Transport::SocketCan;
    else throw UsageError("kicker run: --can must be socketcan or udp");
  }
  std::unique_ptr<CanTransport> can = open_can_transport(can_config, clock);
  if (std::string f = args.optional_str("frames"); !f.empty()) {
    config.camera.source.kind = SourceKind::Images;
    config.camera.source.path = f;
  } else if (std::string v = args.optional_str("video"); !v.empty()) {
    config.camera.source.kind = SourceKind::Video;
    config.camera.source.path = v;
  }
  const std::filesystem::path calibration_file =
      args.optional_str("calibration").empty() ? config.camera.calibration.file : std::filesystem::path(args.str("calibration"));
  if (!std::filesystem::exists(calibration_file))
    throw std::runtime_error(calibration_file.string() + ": no camera calibration; run kicker calibrate first");
  BallLocator locator(config.camera.detector, Calibration::load(calibration_file));
  std::unique_ptr<FrameSource> camera = open_frame_source(config.camera.source);
  CameraThread sensor(*camera, locator, clock);
  DriveMaster master(config.drives, *can);

  std::unique_ptr<RunLog> log;
  if (std::string f = args.optional_str("log"); !f.empty()) 
    log = std::make_unique<RunLog>(f, static_cast<std::size_t>(config.log_queue));
  RobotConsole console(args, config, player, "run", {}, false);
  Runner runner(config, *player.model, master, sensor, clock, console.selector(), player.agent.get(), log.get());
  console.attach(runner, {});
  std::unique_ptr<CycleRecorder> recorder = recorder_from_args(args, config);
  runner.set_recorder(recorder.get());
  if (player.controller) runner.set_controller(player.controller.get());  // --selector calibration
  StopOnSignal stop;
  runner.start();
  std::cerr << "kicker run: " << player.what << " on the table; Ctrl-C stops\n";
  if (args.flag("realtime")) {
    const RealtimeResult rt = enter_realtime({config.realtime.priority, config.realtime.cpu});
    std::cerr << "kicker run --realtime:\n" << rt.report;
    if (!rt.all()) std::cerr << "kicker run --realtime: the loop runs without what it could not get\n";
  }
  const double seconds = args.optional_str("seconds").empty() ? -1 : args.number("seconds");
  // an action game: the operator sets each trial's ball up when asked; the
  // referee is the robot's own world model
  auto play_one = [&](const GameOptions& o) {
    GameStage stage;
    stage.between = [&] { console.after_cycle(); };
    return play_on_runner(runner, config, games, clock, std::move(stage), stop.flag(), o, console);
  };
  std::atomic<bool> leave{false};
  const auto between = [&] {
    console.after_cycle();
    leave = stop.flag().load() || console.game_asked();
  };
  std::optional<GameResult> played;
  try {
    if (game) {
      played = play_one(*game);
    } else {
      // play; a game the console asks for is played between two runs of the loop
      while (!stop.flag().load() && (seconds < 0 || runner.stats().played_seconds < seconds - 1e-9)) {
        runner.run(leave, seconds < 0 ? -1 : seconds - runner.stats().played_seconds, between);
        const std::optional<RobotConsole::GameAsk> ask = console.take_game();
        if (!ask) break;
        leave = false;
        std::fprintf(stderr, "game: %s\n", play_one(ask->options(args.seed("seed"))).to_json().dump().c_str());
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "kicker run: " << e.what() << "\n";
    runner.stop_rods();
    save_learned(player, std::cerr);
    if (recorder) recorder->close();
    return 1;
  }
  if (played) {
    runner.stop_rods();
    save_learned(player, std::cerr);
    if (recorder) recorder->close();
    if (args.flag("json")) std::cout << played->to_json().dump(2) << "\n";
    else print_game_result(*played, false);
    return 0;
  }
  runner.stop_rods();
  save_learned(player, std::cerr);
  if (recorder) {
    recorder->close();
    std::cerr << "recorded " << recorder->recorded() << " cycles to " << recorder->dir().string() << "\n";
  }
  nlohmann::ordered_json report = run_report(runner);
  if (args.flag("json")) std::cout << report.dump(2) << "\n";
  else print_run_report(report);
  return 0;
}

}  // namespace kicker::cli
