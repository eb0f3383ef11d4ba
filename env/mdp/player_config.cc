#include "kicker/env/mdp/player_config.h"

namespace kicker {

PlayerConfig PlayerConfig::read(const JsonConfig::Node& n) {
  PlayerConfig c;
  c.settle_cycles = n.integer("settle_cycles", 1, 50);
  c.kick_timeout = n.positive("kick_timeout");
  c.dribble_timeout = n.positive("dribble_timeout");
  c.module_timeout = n.positive("module_timeout");
  c.pass_timeout = n.positive("pass_timeout");
  // tables saved before the key existed retried until dribble_timeout
  c.dribble_retries = n.has("dribble_retries") ? n.integer("dribble_retries", 0, 1000) : 1000;
  JsonConfig::Node t = n.at("transient");
  c.transient.soft_block_fast = t.boolean("soft_block_fast");
  c.transient.lock_fast_medium = t.boolean("lock_fast_medium");
  c.transient.lock_slow_slow = t.boolean("lock_slow_slow");
  c.transient.clear_ahead = t.boolean("clear_ahead");
  c.transient.tap_dead_balls = t.boolean("tap_dead_balls");
  // tables saved before the key existed: the rules of the game as they are
  if (n.has("possession")) c.possession = PossessionRule::read(n.at("possession"));
  return c;
}

PlayerConfig PlayerConfig::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  PlayerConfig c = read(doc.root());
  doc.finish();
  return c;
}

nlohmann::json PlayerConfig::to_json() const {
  return {{"settle_cycles", settle_cycles},
          {"kick_timeout", kick_timeout},
          {"dribble_timeout", dribble_timeout},
          {"module_timeout", module_timeout},
          {"pass_timeout", pass_timeout},
          {"dribble_retries", dribble_retries},
          {"transient",
           {{"soft_block_fast", transient.soft_block_fast},
            {"lock_fast_medium", transient.lock_fast_medium},
            {"lock_slow_slow", transient.lock_slow_slow},
            {"clear_ahead", transient.clear_ahead},
            {"tap_dead_balls", transient.tap_dead_balls}}},
          {"possession", possession.to_json()}};
}

}  // namespace kicker
