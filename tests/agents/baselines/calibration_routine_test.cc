// The calibration routine, as a controller of ideal rods (each at its
// commanded target one cycle later): the slides phase lifts every figure and
// drives each rod to the end of its travel further away, then, after the
// dwell there, to the other end; the turns phase holds the slides and turns
// each rod full turns forward and back; the kicks phase winds the kicking
// rod up, aims its figure at a ball lying still in front of it and swings
// through it.
#include "kicker/agents/baselines/calibration_routine.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

struct Bench {
  TableConfig table = TableConfig::load(data_path("configs/table.json"));
  CalibrationRoutineConfig config = CalibrationRoutineConfig::load(data_path("configs/calibration_routine.json"));
  Observation obs;
  RodCommands commands{};
  // one cycle of 20 ms: the rods reach what was commanded
  void cycle(CalibrationRoutine& routine) {
    routine.update(obs, commands);
    obs.time += 0.02;
    for (int i = 0; i < kRodsPerTeam; ++i) {
      obs.rods[i].slide = commands[i].slide;
      obs.rods[i].angle = commands[i].angle;
    }
  }
};

TEST(CalibrationRoutine, SlidesGoEndToEndWithTheFiguresUp) {
  Bench b;
  CalibrationRoutine routine(b.table, b.config);
  routine.reset();
  b.obs.rods[0].slide = 0.01;  // nearer the positive end: first to the negative one
  b.cycle(routine);
  const double end = b.table.rods[0].travel - b.config.slides.end_margin;
  EXPECT_EQ(routine.phase(), CalibrationRoutine::Phase::Slides);
  EXPECT_DOUBLE_EQ(b.commands[0].slide, -end);
  for (const RodCommand& c : b.commands) {
    EXPECT_NEAR(c.angle, b.config.up_angle, 1e-12);
    EXPECT_TRUE(std::isinf(c.slide_speed) && std::isinf(c.slide_accel));  // the drives' all
  }
  // at the end for the dwell: the other end
  const int dwell = static_cast<int>(std::ceil(b.config.slides.dwell / 0.02)) + 2;
  for (int k = 0; k < dwell; ++k) b.cycle(routine);
  EXPECT_DOUBLE_EQ(b.commands[0].slide, end);
}

TEST(CalibrationRoutine, TurnsHoldTheSlidesAndTurnFullTurnsForwardAndBack) {
  Bench b;
  b.config.turns.dwell = 0;
  CalibrationRoutine routine(b.table, b.config);
  routine.reset();
  double slide = 0;
  while (routine.phase() == CalibrationRoutine::Phase::Slides) {
    slide = b.obs.rods[1].slide;
    b.cycle(routine);
  }
  // the figures up at the start of the phase: turns out from there and back
  const double up = b.config.up_angle, out = up + 2 * std::numbers::pi * b.config.turns.turns;
  EXPECT_NEAR(b.commands[1].angle, out, 1e-9);
  EXPECT_DOUBLE_EQ(b.commands[1].slide, slide);
  b.cycle(routine);
  EXPECT_NEAR(b.commands[1].angle, up, 1e-9);
  b.cycle(routine);
  EXPECT_NEAR(b.commands[1].angle, out, 1e-9);
  EXPECT_DOUBLE_EQ(b.commands[1].slide, slide);
}

TEST(CalibrationRoutine, AKickAimsAtAStillBallAndSwingsThroughIt) {
  Bench b;
  b.config.slides.seconds = 0.1;
  b.config.turns.seconds = 0;
  CalibrationRoutine routine(b.table, b.config);
  routine.reset();
  while (routine.phase() != CalibrationRoutine::Phase::Kicks) b.cycle(routine);
  b.cycle(routine);
  const RodCommand& gk = b.commands[static_cast<int>(b.config.kicks.rod)];
  const double wound = gk.angle;
  EXPECT_NEAR(std::remainder(wound + b.config.kicks.wind_angle, 2 * std::numbers::pi), 0.0, 1e-9);
  // a ball laid still in front of the goalkeeper, off its centre
  b.obs.ball = Vec2{rod_x(b.table, Team::Robot, RodRole::Goalkeeper) + 0.04, 0.05};
  for (int k = 0; k < b.config.kicks.still_cycles + 2; ++k) b.cycle(routine);
  EXPECT_NEAR(figure_y(b.table, RodRole::Goalkeeper, 0, gk.slide), 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(gk.angle, wound);  // aimed, not yet swung
  const int dwell = static_cast<int>(std::ceil(b.config.kicks.dwell / 0.02)) + 2;
  for (int k = 0; k < dwell; ++k) b.cycle(routine);
  EXPECT_NEAR(gk.angle, wound + b.config.kicks.wind_angle + b.config.kicks.follow_angle, 1e-9);
  EXPECT_EQ(routine.kicks(), 1);
}

}  // namespace
}  // namespace kicker
