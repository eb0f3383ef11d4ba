// KickActions (thesis §3.2, Fig. 3.6): Kick{Fast,Slow}{Forward,Left,Right}.
// Speed is the rotary speed and torque limit of the swing; Left/Right put
// the kicking figure ±side_offset beside the ball's y. A kick expresses an
// intention in any situation: a far ball → Block; a controlled ball that is
// not kick-able (negative lock band) → wound up, waiting; a miss → wound up
// again at once by turning on over the top (any angle from 90° to 360°).
#pragma once

#include "kicker/env/actions/action_config.h"
#include "kicker/env/actions/atomic_action.h"
#include "kicker/env/actions/block_actions.h"
#include "kicker/env/actions/rod_motion.h"

namespace kicker {

enum class KickSpeed { Fast, Slow };
enum class KickDirection { Forward, Left, Right };

class Kick final : public AtomicAction {
 public:
  Kick(RodRole rod, const ActionConfig& config, KickSpeed speed, KickDirection direction);
  const char* name() const override { return name_; }
  void reset() override;
  // also swing at a ball ahead of the lock bands but within the feet's
  // reach (a dead ball between rods: a tap forwards puts it back in play)
  void set_reach_beyond_bands(bool on) { beyond_bands_ = on; }
  ActionStatus tick(const WorldModel& world, RodCommands& commands) override;

 private:
  enum class Phase { Ready, Swing };
  const ActionConfig config_;  // the rod's parameters (ActionConfig::for_rod)
  KickSpeed speed_;
  KickDirection direction_;
  const char* name_;
  Phase phase_ = Phase::Ready;
  Block block_;  // what the kick does while the ball is far
  SafeTurn turn_;
  double wound_ = 0;   // unwrapped wound-up angle of the current attempt
  bool wound_set_ = false;
  bool beyond_bands_ = false;
};

}  // namespace kicker
