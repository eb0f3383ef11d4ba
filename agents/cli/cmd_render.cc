// kicker render: one picture of the table from a camera.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/gym/rod_env.h"
#include "kicker/env/sim/renderer.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_render(int argc, char** argv) {
  CliArgs args("render",
               "Render the table at the start of an episode (ball served with --seed) into a PNG.\n"
               "'below' is the robot's under-table camera (384x288 by default), 'top' a view for people.",
               {{"camera", "below|top", "which camera", "top"},
                {"out", "FILE", "PNG to write", "out/table.png"},
                {"seed", "N", "random seed of the serve", "1"},
                {"width", "W", "image width (default: the camera's)", ""},
                {"height", "H", "image height (default: the camera's)", ""},
                {"config", "FILE", "RodEnv config", "configs/rod_env.json"}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  std::string camera = args.str("camera");
  if (camera != "below" && camera != "top") throw UsageError("kicker render: --camera must be below or top");
  RodEnvConfig config = RodEnvConfig::load(data_path(args.str("config")));
  const TableConfig& t = config.sim.table;
  int w = camera == "below" ? t.cameras.below_width : config.render.width;
  int h = camera == "below" ? t.cameras.below_height : config.render.height;
  if (args.flag("width")) w = static_cast<int>(args.integer("width"));
  if (args.flag("height")) h = static_cast<int>(args.integer("height"));
  RodEnv env(config);
  env.reset(args.seed("seed"));
  Renderer renderer(env.sim().model(), w, h);
  std::filesystem::path out = args.str("out");
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  write_png(renderer.render(env.sim().data(), camera), out);
  std::cout << "wrote " << out.string() << " (" << w << "x" << h << ", camera " << camera << ")\n";
  return 0;
}

}  // namespace kicker::cli
