// kicker mjcf: writes the MJCF generated from the table config.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

int cmd_mjcf(int argc, char** argv) {
  CliArgs args("mjcf", "Generate the MuJoCo model of the table from its config (the one source of truth).",
               {{"table", "FILE", "table config", "configs/table.json"},
                {"out", "FILE", "MJCF to write ('-' for stdout; default: assets/table.xml of the data directory)", ""}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  std::string xml = table_mjcf(TableConfig::load(data_path(args.str("table"))));
  std::string out = args.flag("out") ? args.str("out") : (data_dir() / "assets/table.xml").string();
  if (out == "-") {
    std::cout << xml;
    return 0;
  }
  std::filesystem::path file = out;
  write_file_atomic(file, xml);
  std::cout << "wrote " << file.string() << "\n";
  return 0;
}

}  // namespace kicker::cli
