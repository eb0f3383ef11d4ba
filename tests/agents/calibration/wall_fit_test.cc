// The wall fit: a bounce in a camera track gives its restitution back; a
// simulated bounce is the less lively the higher the walls' damping ratio,
// and the damping ratio found for simulated bounces' restitution is the
// ratio they were simulated with, within 10 %; a reference bounce that
// one phase of the camera's frames does not cut cleanly is still measured
// at every damping ratio the fit tries.
#include "kicker/agents/calibration/wall_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "kicker/agents/calibration/wall_reference.h"
#include "kicker/env/world/paths.h"

namespace kicker {
namespace {

// a ball at `vn` towards the +y wall and `vt` along it, bouncing with restitution `e`
std::vector<BallFrame> synthetic_bounce(const TableConfig& t, double vn, double vt, double e) {
  const double contact = 0.5 * t.field.width - t.ball.radius, t_hit = 0.2 + 0.007;
  std::vector<BallFrame> track;
  for (int i = 0; i < 25; ++i) {
    const double s = 0.02 * i, y = s < t_hit ? contact - vn * (t_hit - s) : contact - e * vn * (s - t_hit);
    track.push_back({s, vt * s, y});
  }
  return track;
}

TEST(WallFit, ABounceInACameraTrackGivesItsRestitution) {
  const SimConfig sim = SimConfig::load(data_path("configs/sim.json"));
  const CalibrationConfig cal = CalibrationConfig::load(data_path("configs/calibration.json"));
  const std::vector<Bounce> b = side_wall_bounces(synthetic_bounce(sim.table, 0.9, 0.2, 0.45), sim.table, cal.wall, 0.02);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].normal_in, 0.9, 1e-6);
  EXPECT_NEAR(b[0].normal_out / b[0].normal_in, 0.45, 1e-6);
  EXPECT_NEAR(b[0].tangent, 0.2, 1e-6);
}

TEST(WallReference, AHigherDampingRatioBouncesLessAndIsFoundAgain) {
  const SimConfig sim = SimConfig::load(data_path("configs/sim.json"));
  const CalibrationConfig cal = CalibrationConfig::load(data_path("configs/calibration.json"));
  const double e20 = simulated_wall_restitution(with_wall_damping(sim, 0.2), cal, 0.9, 0.2);
  const double e30 = simulated_wall_restitution(with_wall_damping(sim, 0.3), cal, 0.9, 0.2);
  std::printf("restitution at damping ratio 0.2: %.4f, 0.3: %.4f\n", e20, e30);
  EXPECT_GT(e20, e30 + 0.02);
  // two bounces measured on a table of damping ratio 0.3, at two speeds
  const double e30_fast = simulated_wall_restitution(with_wall_damping(sim, 0.3), cal, 1.2, 0.3);
  WallFit fit;
  fit.used = {{0, 0.9, e30 * 0.9, 0.2, 0}, {1, 1.2, e30_fast * 1.2, 0.3, 0}};
  fit.restitution = {0.5 * (e30 + e30_fast), 0.01, 2, "two simulated bounces"};
  const Estimate zeta = wall_damping_ratio(sim, cal, fit);
  ASSERT_TRUE(zeta.ok());
  // within the target's 10 %: one bounce's restitution is jagged in the
  // ratio by about ±0.02 (the impact spans a few physics steps), so two
  // bounces pin it no closer; many bounces smooth it
  EXPECT_NEAR(zeta.value, 0.3, 0.03);
  EXPECT_GT(zeta.sigma, 0.0);
}

TEST(WallReference, ABounceOnePhaseOfTheFramesMissesIsMeasuredAtEveryDampingRatio) {
  // a bounce of the demo's foreign table (0.68 m/s in, 0.22 m/s along the
  // wall): from one start its frames cut no clean bounce once the damping
  // ratio passes about 0.34, and the fit's numeric derivative failed there
  const SimConfig sim = SimConfig::load(data_path("configs/sim.json"));
  CalibrationConfig cal = CalibrationConfig::load(data_path("configs/calibration.json"));
  ASSERT_GT(cal.wall_reference.phases, 1);
  for (double zeta = 0.2; zeta < 0.451; zeta += 0.05) {
    const double e = simulated_wall_restitution(with_wall_damping(sim, zeta), cal, 0.678046, 0.216025);
    EXPECT_TRUE(std::isfinite(e)) << "damping ratio " << zeta;
    EXPECT_GT(e, 0.1) << "damping ratio " << zeta;
    EXPECT_LT(e, 0.9) << "damping ratio " << zeta;
  }
  cal.wall_reference.phases = 1;
  EXPECT_FALSE(std::isfinite(simulated_wall_restitution(with_wall_damping(sim, 0.35), cal, 0.678046, 0.216025)));
}

}  // namespace
}  // namespace kicker
