// The pretraining curve: one pretraining run on from point to point, each
// point's table evaluated without learning on the same games, the
// baselines beside them, and 95 % intervals that hold the estimate.
#include "kicker/agents/training/curve.h"

#include <gtest/gtest.h>

#include "../../world/world_test_util.h"
#include "kicker/agents/training/intervals.h"

namespace kicker {
namespace {

MdpEnvConfig env_config() {
  MdpEnvConfig c = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  c.opponent = "blocked";
  c.episode_seconds = 30;  // short games
  return c;
}

CurveOptions small_curve() {
  CurveOptions o;
  o.hours = {0, 0.02, 0.04};
  o.train.envs = 2;
  o.train.threads = 2;
  o.train.round_seconds = 36;  // 0.02 h a round on two envs
  o.eval.games = 3;
  o.eval.seed = 5;
  return o;
}

TEST(Intervals, WilsonHoldsTheShareAndStaysInsideZeroAndOne) {
  const Interval i = wilson_interval(60, 100);
  EXPECT_LT(i.lo, 0.6);
  EXPECT_GT(i.hi, 0.6);
  EXPECT_NEAR(i.lo, 0.502, 0.002);  // the textbook values for 60 of 100
  EXPECT_NEAR(i.hi, 0.691, 0.002);
  EXPECT_EQ(wilson_interval(0, 10).lo, 0.0);
  EXPECT_NEAR(wilson_interval(10, 10).hi, 1.0, 1e-12);
  EXPECT_EQ(wilson_interval(0, 0).hi, 1.0);
}

TEST(Intervals, APoissonRateIntervalHoldsTheRateAndNarrowsWithMoreEvents) {
  const Interval few = poisson_rate_interval(10, 1.0), many = poisson_rate_interval(1000, 100.0);
  EXPECT_LT(few.lo, 10.0);
  EXPECT_GT(few.hi, 10.0);
  EXPECT_NEAR(few.lo, 4.80, 0.05);  // exact (Garwood) 4.80 – 18.39
  EXPECT_NEAR(few.hi, 18.39, 0.1);
  EXPECT_LT(many.hi - many.lo, few.hi - few.lo);
  EXPECT_EQ(poisson_rate_interval(0, 1.0).lo, 0.0);
  EXPECT_GT(poisson_rate_interval(0, 1.0).hi, 3.0);  // no goal in an hour: up to about 3.7
}

TEST(Curve, EveryPointIsEvaluatedOnTheSameGamesAfterMorePretraining) {
  CurveOptions o = small_curve();
  o.baselines = false;
  const CurveResult r = run_curve(env_config(), AdpConfig::load(test::config_path("adp.json")), o);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[0].hours, 0.0);
  EXPECT_EQ(r.points[0].transitions, 0);
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    EXPECT_GE(r.points[i].hours, o.hours[i] - 1e-12);
    EXPECT_GT(r.points[i].transitions, r.points[i - 1].transitions);
  }
  for (const CurveResult::Point& p : r.points) EXPECT_EQ(p.stats.games, 3);
  EXPECT_FALSE(r.untrained.has_value());
  // the table kept is the longest pretraining's: two rounds of 0.02 h
  EXPECT_EQ(r.table.info.at("trainer.rounds"), "2");
}

TEST(Curve, TheLongerRunContinuesTheShorterOneBitForBit) {
  CurveOptions a = small_curve(), b = small_curve();
  a.baselines = b.baselines = false;
  b.hours = {0.04};
  const AdpConfig adp = AdpConfig::load(test::config_path("adp.json"));
  const CurveResult ra = run_curve(env_config(), adp, a), rb = run_curve(env_config(), adp, b);
  EXPECT_EQ(ra.points.back().transitions, rb.points.back().transitions);
  EXPECT_EQ(ra.points.back().stats.to_json(), rb.points.back().stats.to_json());
}

TEST(Curve, TheJsonGivesEachPointItsShareAndIntervalsAndTheBaselines) {
  CurveOptions o = small_curve();
  o.hours = {0};
  o.eval.games = 2;
  const CurveResult r = run_curve(env_config(), AdpConfig::load(test::config_path("adp.json")), o);
  ASSERT_TRUE(r.untrained.has_value());
  ASSERT_TRUE(r.decision_tree.has_value());
  const nlohmann::json j = curve_json(r);
  ASSERT_EQ(j["points"].size(), 1u);
  for (const nlohmann::json& p : {j["points"][0], j["untrained"], j["decision_tree"]}) {
    const double share = p["goal_share"], lo = p["goal_share_ci95"][0], hi = p["goal_share_ci95"][1];
    EXPECT_LE(lo, share);
    EXPECT_GE(hi, share);
    EXPECT_LE(p["goals_for_per_hour_ci95"][0].get<double>(), p["goals_for_per_hour"].get<double>());
    EXPECT_GE(p["goals_for_per_hour_ci95"][1].get<double>(), p["goals_for_per_hour"].get<double>());
  }
  EXPECT_EQ(j["decision_tree"]["label"], "decision tree");
  // the chart: the table with its whiskers, each baseline, and the 50 % line
  const LineChart c = curve_chart(r, "t");
  ASSERT_EQ(c.series.size(), 4u);
  EXPECT_EQ(c.series[0].lo.size(), 1u);
  EXPECT_EQ(c.x_ticks.size(), 1u);
}

TEST(Curve, HoursThatDoNotIncreaseAreRejected) {
  CurveOptions o = small_curve();
  o.hours = {1, 0.5};
  EXPECT_THROW(run_curve(env_config(), AdpConfig::load(test::config_path("adp.json")), o), std::invalid_argument);
}

}  // namespace
}  // namespace kicker
