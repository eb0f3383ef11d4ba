// kicker sim: a short simulated game, written as a video and PNGs.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/gym/rod_env.h"
#include "kicker/env/opponents/tracker.h"
#include "kicker/env/sim/renderer.h"
#include "kicker/env/sim/video_writer.h"
#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/paths.h"
#include "progress.h"

namespace kicker::cli {

int cmd_sim(int argc, char** argv) {
  CliArgs args("sim",
               "Play a short simulated game: the robot's rods scripted (a reactive tracker) or random, the\n"
               "opponent's rods scripted; the ball is served again after every goal or stalled ball.\n"
               "Writes DIR/game.mp4 (or .avi), DIR/table_top.png, DIR/table_below.png and DIR/summary.json.",
               {{"seconds", "S", "simulated seconds", "10"},
                {"seed", "N", "random seed", "1"},
                {"out", "DIR", "output directory", "out/sim"},
                {"robot", "tracker|random", "who plays the robot's rods", "tracker"},
                {"config", "FILE", "RodEnv config", "configs/rod_env.json"},
                {"video", "mp4|avi", "video container", "mp4"},
                {"fps", "F", "video frames per second (≤ 50)", "50"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  double seconds = args.number("seconds");
  double fps = args.number("fps");
  std::string robot = args.str("robot"), video_ext = args.str("video");
  if (!(seconds > 0)) throw UsageError("kicker sim: --seconds must be positive");
  if (!(fps > 0 && fps <= 50)) throw UsageError("kicker sim: --fps must be in (0, 50]");
  if (robot != "tracker" && robot != "random") throw UsageError("kicker sim: --robot must be tracker or random");
  if (video_ext != "mp4" && video_ext != "avi") throw UsageError("kicker sim: --video must be mp4 or avi");
  std::filesystem::path out = args.str("out");
  std::filesystem::create_directories(out);

  RodEnvConfig config = RodEnvConfig::load(data_path(args.str("config")));
  config.episode_seconds = seconds + 1;  // the game is cut by --seconds, not by the env
  RodEnv env(config);
  const TableConfig& table = config.sim.table;
  std::uint64_t seed = args.seed("seed");
  env.set_opponent(std::make_shared<Tracker>(table));
  Tracker robot_tracker(table);
  robot_tracker.reset(seed + 1);
  std::mt19937_64 rng(seed + 2);
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);

  Renderer renderer(env.sim().model(), config.render.width, config.render.height);
  VideoWriter video(out / ("game." + video_ext), fps, config.render.width, config.render.height);
  const double period = config.sim.control_period;
  const int every = std::max(1, static_cast<int>(std::lround(1.0 / (fps * period))));

  env.reset(seed);
  int robot_goals = 0, opponent_goals = 0, serves = 1;
  const auto cycles = static_cast<std::int64_t>(std::llround(seconds / period));
  Progress progress("sim", static_cast<double>(cycles), "cycles");
  RodCommands random_cmd{};
  for (std::int64_t k = 0; k < cycles; ++k) {
    RodCommands cmd{};
    if (robot == "tracker") {
      robot_tracker.act(env.sim().read(), cmd);
    } else {
      if (k % 10 == 0)
        for (int i = 0; i < kRodsPerTeam; ++i) {
          random_cmd[i] = RodCommand{};
          random_cmd[i].slide = u(rng) * table.rods[i].travel;
          random_cmd[i].angle = 1.2 * u(rng);
          random_cmd[i].slide_speed = u01(rng) * table.rods[i].slide_speed;
        }
      cmd = random_cmd;
    }
    StepResult r = env.step(cmd);
    if (k % every == 0) video.write(renderer.render(env.sim().data(), config.render.camera));
    if (r.info.goal == GoalEvent::RobotScored) ++robot_goals;
    if (r.info.goal == GoalEvent::OpponentScored) ++opponent_goals;
    if (r.terminated || r.truncated) {
      env.reset();
      ++serves;
    }
    progress.update(static_cast<double>(k + 1));
  }
  progress.finish();
  video.close();
  write_png(renderer.render(env.sim().data(), "top"), out / "table_top.png");
  {
    Renderer below(env.sim().model(), table.cameras.below_width, table.cameras.below_height);
    write_png(below.render(env.sim().data(), "below"), out / "table_below.png");
  }
  nlohmann::json summary = {{"seconds", seconds},          {"seed", seed},
                            {"robot", robot},              {"robot_goals", robot_goals},
                            {"opponent_goals", opponent_goals}, {"serves", serves},
                            {"video_frames", video.frames()}};
  write_file_atomic(out / "summary.json", summary.dump(2) + "\n");
  std::cout << summary.dump(2) << "\nwrote " << (out / ("game." + video_ext)).string() << ", "
            << (out / "table_top.png").string() << ", " << (out / "table_below.png").string() << "\n";
  return 0;
}

}  // namespace kicker::cli
