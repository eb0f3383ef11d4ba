#include "planner_args.h"

#include <filesystem>
#include <unistd.h>

#include "kicker/env/world/paths.h"

namespace kicker::cli {

std::vector<CliArgs::Option> planner_options() {
  return {{"planner", "FILE", "the planning tree's config (--selector planner)", "configs/planner.json"},
          {"depth", "N", "--selector planner: layers of robot decisions (overrides the config)", ""},
          {"deadline", "S", "--selector planner: wall-clock budget of a decision in s, 0 none (overrides the config)", ""},
          {"model-error", "E", "--selector planner: the planning simulator's mismatch, a fraction in [0, 0.9)", ""},
          {"leaf-table", "FILE", "--selector planner: value leaves by this table's utilities", ""}};
}

PlannerConfig planner_config_from_args(const CliArgs& args, const std::string& command) {
  PlannerConfig c = PlannerConfig::load(data_path(args.str("planner")));
  if (args.has("depth")) {
    const std::int64_t d = args.integer("depth");
    if (d < 1 || d > kMaxPlanningDepth)
      throw UsageError("kicker " + command + ": --depth must be in [1, " + std::to_string(kMaxPlanningDepth) + "]");
    c.depth = static_cast<int>(d);
  }
  if (args.has("deadline")) {
    const double s = args.number("deadline");
    if (!(s >= 0 && s <= 10)) throw UsageError("kicker " + command + ": --deadline must be in [0, 10] s");
    c.deadline = s;
  }
  if (args.has("model-error")) {
    const double e = args.number("model-error");
    if (!(e >= 0 && e < 0.9)) throw UsageError("kicker " + command + ": --model-error must be in [0, 0.9)");
    c.model_error = e;
  }
  if (args.has("leaf-table")) {
    c.leaf = LeafHeuristic::Table;
    c.table = data_path(args.str("leaf-table"));
  }
  return c;
}

std::string planner_scratch_dir() {
  return (std::filesystem::temp_directory_path() / ("kicker-planner-" + std::to_string(::getpid()))).string();
}

}  // namespace kicker::cli
