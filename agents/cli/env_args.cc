#include "env_args.h"

#include "kicker/env/world/paths.h"

namespace kicker::cli {

MdpEnvConfig mdp_env_from_args(const CliArgs& args, const std::string& command, bool has_seconds) {
  MdpEnvConfig env = MdpEnvConfig::load(data_path(args.str("config")));
  env.opponent = args.str("opponent");
  std::optional<DribbleForm> form = dribble_form_from_name(args.str("dribble"));
  if (!form) throw UsageError("kicker " + command + ": --dribble must be combined, single or targetlist");
  env.dribble = *form;
  if (has_seconds && args.has("seconds") && !args.str("seconds").empty()) env.episode_seconds = args.number("seconds");
  return env;
}

}  // namespace kicker::cli
