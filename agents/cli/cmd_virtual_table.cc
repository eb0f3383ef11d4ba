// kicker virtual-table: the hardware runner, unchanged, playing through the
// virtual table: the simulated table renders the under-table
// camera and emulates the eight CiA 402 drives on an in-process CAN bus,
// the scripted opponent (Blocked by default) plays the other side. The
// runner calibrates the camera from rendered frames as `kicker calibrate`
// would, boots the drives over CAN and plays from frames and CAN frames.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_args.h"
#include "commands.h"
#include "progress.h"
#include "robot_args.h"
#include "run_report.h"
#include "top_video.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/ball_locator.h"
#include "kicker/hardware/runner/runner.h"
#include "kicker/hardware/virtual_table/virtual_table.h"

namespace kicker::cli {

int cmd_virtual_table(int argc, char** argv) {
  const std::vector<CliArgs::Option> options = robot_options({
      {"config", "FILE", "the hardware config (drives, camera, runner, virtual_table)", "configs/hardware.json"},
      {"opponent", "clear|centered|blocked|dynamic", "the scripted opponent (default: virtual_table.opponent)", ""},
      {"minutes", "M", "simulated minutes of play", "2"},
      {"video", "FILE", "a video of the table from above (.mp4 or .avi), 25 frames/s", ""},
      {"json", "", "print the report as JSON", ""}});
  CliArgs args("virtual-table",
               "Play the hardware runner through the simulated table: rendered camera frames in, CAN frames\n"
               "to emulated CiA 402 drives out, against a scripted opponent.",
               options);
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::filesystem::path config_file = data_path(args.str("config"));
  RunnerConfig config = RunnerConfig::load(config_file);
  VirtualTableConfig table_config = VirtualTableConfig::load(config_file);
  if (std::string o = args.optional_str("opponent"); !o.empty()) table_config.env.opponent = o;
  RobotPlayer player = robot_player_from_args(args, config, "virtual-table");
  // the virtual camera's latency is known exactly: its frames show the
  // table latency_cycles periods before they arrive
  config.camera_latency = table_config.env.sim.camera.latency_cycles * config.period;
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

  // the runner, as on the robot
  std::unique_ptr<CanTransport> port = bus.attach("master");
  DriveMaster master(config.drives, *port);
  BallLocator locator(config.camera.detector, calibration);
  PolledBallSensor sensor(table.camera(), locator, clock);
  std::unique_ptr<RunLog> log;
  if (std::string f = args.optional_str("log"); !f.empty())
    log = std::make_unique<RunLog>(f, static_cast<std::size_t>(config.log_queue));
  Runner runner(config, *player.model, master, sensor, clock, player.selector(), player.agent.get(), log.get());

  std::unique_ptr<TopVideo> video;
  if (std::string v = args.optional_str("video"); !v.empty()) {
    video = std::make_unique<TopVideo>(table.sim(), v);
    table.set_frame_callback([&](const SimTable& sim) { video->cycle(sim); });
  }

  StopOnSignal stop;
  Progress progress("virtual table", minutes * 60, "s");
  runner.start();
  runner.run(stop.flag(), minutes * 60, [&] {
    table.advance();
    const VirtualTableStats& s = table.stats();
    progress.set_note("goals " + std::to_string(s.goals_for) + ":" + std::to_string(s.goals_against) + " " +
                      safety_state_name(runner.supervisor().state()));
    progress.update(runner.stats().played_seconds);
  });
  progress.finish();
  runner.stop_rods(50, [&] { table.advance(); });
  save_learned(player, std::cerr);
  if (video) {
    video->close();
    std::fprintf(stderr, "wrote %s\n", args.str("video").c_str());
  }

  nlohmann::ordered_json report = run_report(runner);
  const VirtualTableStats& s = table.stats();
  report["referee"] = {{"goals_for", s.goals_for}, {"goals_against", s.goals_against}, {"serves", s.serves},
                       {"stalls", s.stalls}, {"sim_seconds", s.sim_seconds}};
  report["camera_frames"] = runner.body().camera().frames;
  report["opponent"] = table_config.env.opponent;
  report["player"] = player.what;
  if (args.flag("json")) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::printf("%s vs %s on the virtual table\n", player.what.c_str(), table_config.env.opponent.c_str());
    print_run_report(report);
    std::printf("referee: goals %d : %d, %d serves (%d after a stalled ball), %.1f s simulated\n", s.goals_for,
                s.goals_against, s.serves, s.stalls, s.sim_seconds);
  }
  return 0;
}

}  // namespace kicker::cli
