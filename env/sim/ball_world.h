// BallWorld: the table without its rods (field, raised border, walls,
// goals and the ball with its contact pairs), or with some of them, as a
// model of its own, for SimTable's free and partial steps: in a step in
// which no figure can reach the ball, the ball's motion is its own, and in
// one in which only some rods' figures can, the ball's and those rods'
// are; the rods no figure of which can reach the ball move by their drives
// alone (FreeAxes steps them meanwhile). Bodies that cannot touch each
// other do not interact (each hangs from the world; their mass matrix is
// block diagonal), so the smaller model steps its bodies as the whole
// table would, at a fraction of its cost (fewer bodies and degrees of
// freedom, a dense Jacobian).
//
// It is generated from the TableConfig (table_mjcf's BallWorld part; each
// distinct model compiled once per process, each BallWorld a copy) and
// checked against the table's model: every body, joint, actuator, geom and
// pair it has and the physics options must be the table model's, or the
// constructor names what differs (a table.xml not regenerated after
// configs/table.json changed). The one exception: the ball alone is solved
// by physics.free_solver (the same contact problem, another method), and
// with physics.near_pairs each step tests only the ball's pairs with the
// world's geoms near it (env/sim/near_pairs.h; the same step bit for bit).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kicker/env/world/table_config.h"

struct mjModel_;
struct mjData_;

namespace kicker {

class NearPairs;

class BallWorld {
 public:
  // `table`: the table's model, loaded from `file`, with all its pairs;
  // `rods`: the rods the world holds besides the ball (bit k: robot rod k,
  // opponent rod k − 4, RodRole order; none by default); `with_ball`
  // false: a rod world, the rods alone (MjcfPart::RodWorld), for a rod at a
  // travel limit (a constraint FreeAxes leaves to MuJoCo) whose figures
  // cannot reach the ball
  BallWorld(const TableConfig& t, const mjModel_* table, const std::string& file, std::uint32_t rods = 0,
            bool with_ball = true);
  ~BallWorld();
  BallWorld(const BallWorld&) = delete;
  BallWorld& operator=(const BallWorld&) = delete;

  // one step of dt of the ball (if any) and the world's rods in `d`, the table's
  // data (d->ctrl holds this step's commands): their qpos, qvel, qacc and
  // qacc_warmstart as the step leaves them (time is the caller's)
  void step(mjData_* d, double dt);
  std::uint32_t rods() const { return rods_; }

 private:
  // a joint of this world and the same joint's addresses in the table
  struct Joint {
    int qpos, dof, nq, nv, table_qpos, table_dof;
  };
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::uint32_t rods_ = 0;
  std::vector<Joint> joints_;
  std::vector<int> table_actuator_;  // this world's actuator a is the table's table_actuator_[a]
  std::vector<int> moving_geoms_;    // the geoms on the ball and the rods
  std::unique_ptr<NearPairs> near_;  // physics.near_pairs (null: every pair each step)
  int ball_qpos_ = 0, ball_dof_ = 0;  // the ball's position and velocity in the table's qpos, qvel
  bool cg_ = false;                   // physics.free_solver CG
  double newton_below_ = 0, radius_ = 0;
};

}  // namespace kicker
