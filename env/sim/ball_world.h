// BallWorld: the table without its rods (field, raised border, walls,
// goals and the ball with its contact pairs) as a model of its own, for
// SimTable's free steps: in a step in which no figure can reach the ball,
// the ball's motion is its own, and this model steps it at a fraction of
// the whole table's cost (one body of 6 degrees of freedom and the world's
// pairs, a dense Jacobian); FreeAxes steps the rods meanwhile.
//
// It is generated from the TableConfig (table_mjcf's BallWorld part) and
// checked against the table's model: every geom it has, every pair, the
// ball's body and the physics options must be the table model's, or the
// constructor names what differs (a table.xml not regenerated after
// configs/table.json changed).
#pragma once

#include <string>

#include "kicker/env/world/table_config.h"

struct mjModel_;
struct mjData_;

namespace kicker {

class BallWorld {
 public:
  // `table`: the table's model, loaded from `file`
  BallWorld(const TableConfig& t, const mjModel_* table, const std::string& file);
  ~BallWorld();
  BallWorld(const BallWorld&) = delete;
  BallWorld& operator=(const BallWorld&) = delete;

  // one step of dt of the ball in `d`, the table's data, whose ball free
  // joint starts at qpos `ball_qpos` and dof `ball_dof`: its qpos, qvel,
  // qacc and qacc_warmstart as the step leaves them (time is the caller's)
  void step(mjData_* d, int ball_qpos, int ball_dof, double dt);

 private:
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  int qpos_ = 0, dof_ = 0;
};

}  // namespace kicker
