// kicker virtual-table: the hardware runner, unchanged, playing through the
// virtual table: the simulated table renders the under-table
// camera and emulates the eight CiA 402 drives on an in-process CAN bus,
// the scripted opponent (Blocked by default) plays the other side. The
// runner calibrates the camera from rendered frames as `kicker calibrate`
// would, boots the drives over CAN and plays from frames and CAN frames.
// With --hand a simulated person stands beside the table for the
// calibration routine: the opponent's figures lifted, the ball rolled by
// hand across the field whenever the robot's figures are up.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_args.h"
#include "commands.h"
#include "progress.h"
#include "robot_args.h"
#include "robot_console.h"
#include "robot_games.h"
#include "game_report.h"
#include "run_report.h"
#include "top_video.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/ball_locator.h"
#include "kicker/env/opponents/registry.h"
#include "kicker/hardware/runner/runner.h"
#include "kicker/hardware/virtual_table/hand.h"
#include "kicker/hardware/virtual_table/referee.h"
#include "kicker/hardware/virtual_table/virtual_table.h"
#include "kicker/env/games/game_table.h"

namespace kicker::cli {

int cmd_virtual_table(int argc, char** argv) {
  const std::vector<CliArgs::Option> options = robot_options({
      {"config", "FILE", "the hardware config (drives, camera, runner, virtual_table)", "configs/hardware.json"},
      {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent (default: virtual_table.opponent)", ""},
      {"minutes", "M", "simulated minutes of play", "2"},
      {"video", "FILE", "a video of the table from above (.mp4 or .avi), 25 frames/s", ""},
      {"world-overlay", "FILE", "changes to the simulated table only (a foreign table the robot's configs do not know)", ""},
      {"hand", "", "a simulated person for --selector calibration: the opponent's figures lifted, the ball\n"
                   "rolled by hand across the field whenever the robot's figures are up (configs/hand.json)", ""},
      {"json", "", "print the report as JSON (with --game: the game's, as kicker game prints it)", ""}});
  std::vector<CliArgs::Option> all = options;
  for (CliArgs::Option& o : game_options()) all.push_back(o);
  CliArgs args("virtual-table",
               "Play the hardware runner through the simulated table: rendered camera frames in, CAN frames\n"
               "to emulated CiA 402 drives out, against a scripted opponent; or an action game (--game).",
               all);
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::filesystem::path config_file = data_path(args.str("config"));
  RunnerConfig config = RunnerConfig::load(config_file);
  RobotPlayer player = robot_player_from_args(args, config, "virtual-table");
  // the virtual camera's latency is what the robot's sim.json says: its
  // frames show the table latency_cycles periods before they arrive (on a
  // foreign table the world's own latency may differ)
  config.camera_latency = VirtualTableConfig::load(config_file).env.sim.camera.latency_cycles * config.period;
  // the recording keeps the configs read so far: the robot's side only
  std::unique_ptr<CycleRecorder> recorder = recorder_from_args(args, config);
  std::optional<HandConfig> hand_config;
  VirtualTableConfig table_config = [&] {
    const std::string world = args.optional_str("world-overlay");
    std::vector<ConfigOverlay> overlays = active_overlays();
    if (!world.empty()) overlays.push_back(ConfigOverlay::load(world));
    ScopedOverlays scope(std::move(overlays));
    if (args.flag("hand")) hand_config = HandConfig::load(data_path("configs/hand.json"));
    return VirtualTableConfig::load(config_file);
  }();
  if (std::string o = args.optional_str("opponent"); !o.empty()) table_config.env.opponent = o;
  const std::optional<GameOptions> game = game_from_args(args, "virtual-table");
  const GameConfig games = game_config_from_args(args);
  const double minutes = args.number("minutes");
  if (!(minutes > 0)) throw UsageError("kicker virtual-table: --minutes must be positive");

  // the world: one clock for the bus, the drives, the camera and the runner
  ManualClock clock;
  InProcessBus bus(clock);
  VirtualTable table(table_config, bus, clock);
  table.reset(args.seed("seed"));
  std::fprintf(stderr, "calibrating the camera on the virtual table ...\n");
  Calibration calibration = table.calibrate();
  std::fprintf(stderr, "calibration: rms %.2f mm over %zu marks\n", 1e3 * calibration.rms, calibration.marks.size());
  std::unique_ptr<Hand> hand;
  if (hand_config) {
    hand = std::make_unique<Hand>(*hand_config, args.seed("seed"));
    table.sim().set_opponent(std::make_shared<LiftedOpponent>());
  }

  // the runner, as on the robot
  std::unique_ptr<CanTransport> port = bus.attach("master");
  DriveMaster master(config.drives, *port);
  BallLocator locator(config.camera.detector, calibration);
  PolledBallSensor sensor(table.camera(), locator, clock);
  std::unique_ptr<RunLog> log;
  if (std::string f = args.optional_str("log"); !f.empty()) 
    log = std::make_unique<RunLog>(f, static_cast<std::size_t>(config.log_queue));
  RobotConsole console(args, config, player, "virtual-table", {"pause", "resume", "opponent"}, true);
  Runner runner(config, *player.model, master, sensor, clock, console.selector(), player.agent.get(), log.get());
  if (console.active()) {
    ConsoleHooks hooks;
    const auto& names = opponent_names();
    hooks.opponent = static_cast<int>(std::find(names.begin(), names.end(), table_config.env.opponent) - names.begin());
    hooks.can_pause = true;  // the simulated world waits with the loop
    std::uint64_t reseed = args.seed("seed");
    hooks.set_opponent = [&table, reseed](const std::string& name) mutable { table.set_opponent(name, ++reseed); };
    hooks.truth = [&table](ConsoleSnapshot& s) {
      const BallState b = table.sim().ball();
      s.has_truth = true;
      s.true_ball_x = b.position.x;
      s.true_ball_y = b.position.y;
      s.opponent_rods = table.sim().rods(Team::Opponent);
      s.referee_for = table.stats().goals_for;
      s.referee_against = table.stats().goals_against;
    };
    console.attach(runner, std::move(hooks));
  }
  runner.set_recorder(recorder.get());
  if (player.controller) runner.set_controller(player.controller.get());  // --selector calibration

  std::unique_ptr<TopVideo> video;
  if (std::string v = args.optional_str("video"); !v.empty()) {
    video = std::make_unique<TopVideo>(table.sim(), v);
    table.set_frame_callback([&](const SimTable& sim) { video->cycle(sim); });
  }

  StopOnSignal stop;
  Progress progress("virtual table", minutes * 60, "s");
  runner.start();
  // an action game: the referee and the scripted opponent make way (figures
  // up), the game puts each trial's ball on the table itself
  std::uint64_t game_seed = args.seed("seed");
  auto play_one = [&](const GameOptions& o) {
    const std::string opponent = table.opponent();
    table.set_refereeing(false);
    table.set_opponent("clear", ++game_seed);
    GameStage stage;
    stage.place_ball = [&table](Vec2 p, Vec2 v) { place_rolling_ball(table.sim(), p, v); };
    stage.park_ball = [&table] { table.sim().place_ball(Referee::out_of_view()); };
    stage.truth = [&table] {
      const BallState b = table.sim().ball();
      return FieldBall{{b.position.x, b.position.y}, b.position.z, {b.velocity.x, b.velocity.y}};
    };
    stage.goal = [&table] { return table.sim().goal() != GoalEvent::None; };
    stage.out_of_play = [&table] { return table.sim().ball_out_of_play(); };
    stage.between = [&] {
      table.advance();
      console.after_cycle();
    };
    GameResult r = play_on_runner(runner, config, games, clock, std::move(stage), stop.flag(), o, console);
    table.set_opponent(opponent, ++game_seed);
    table.set_refereeing(true);
    return r;
  };
  if (game) {
    const GameResult r = play_one(*game);
    runner.stop_rods(50, [&] { table.advance(); });
    save_learned(player, std::cerr);
    if (recorder) recorder->close();
    if (args.flag("json")) std::cout << r.to_json().dump(2) << "\n";
    else print_game_result(r, false);
    return 0;
  }
  // play; a game the console asks for is played between two runs of the loop
  std::atomic<bool> leave{false};
  const auto between = [&] {
    table.advance();
    if (hand) hand->after_period(table.sim());
    const VirtualTableStats& s = table.stats();
    progress.set_note("goals " + std::to_string(s.goals_for) + ":" + std::to_string(s.goals_against) + " " +
                      safety_state_name(runner.supervisor().state()) + " " + table.opponent());
    progress.update(runner.stats().played_seconds);
    console.after_cycle();
    leave = stop.flag().load() || console.game_asked();
  };
  while (!stop.flag().load() && runner.stats().played_seconds < minutes * 60 - 1e-9) {
    runner.run(leave, minutes * 60 - runner.stats().played_seconds, between);
    const std::optional<RobotConsole::GameAsk> ask = console.take_game();
    if (!ask) break;
    leave = false;
    const GameResult r = play_one(ask->options(++game_seed));
    std::fprintf(stderr, "game: %s\n", r.to_json().dump().c_str());
  }
  progress.finish();
  runner.stop_rods(50, [&] { table.advance(); });
  save_learned(player, std::cerr);
  if (recorder) {
    recorder->close();
    std::fprintf(stderr, "recorded %lld cycles to %s\n", static_cast<long long>(recorder->recorded()),
                 recorder->dir().c_str());
  }
  if (video) {
    video->close();
    std::fprintf(stderr, "wrote %s\n", args.str("video").c_str());
  }

  nlohmann::ordered_json report = run_report(runner);
  const VirtualTableStats& s = table.stats();
  report["referee"] = {{"goals_for", s.goals_for}, {"goals_against", s.goals_against}, {"serves", s.serves},
                       {"stalls", s.stalls}, {"sim_seconds", s.sim_seconds}};
  report["camera_frames"] = runner.body().camera().frames;
  report["opponent"] = table.opponent();
  report["player"] = player.what;
  if (hand) report["hand_rolls"] = hand->rolls();
  if (args.flag("json")) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::printf("%s vs %s on the virtual table\n", player.what.c_str(), table.opponent().c_str());
    print_run_report(report);
    std::printf("referee: goals %d : %d, %d serves (%d after a stalled ball), %.1f s simulated\n", s.goals_for,
                s.goals_against, s.serves, s.stalls, s.sim_seconds);
  }
  return 0;
}

}  // namespace kicker::cli
