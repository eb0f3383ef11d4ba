// Judging a fidelity target: met or missed exactly at the boundaries (which
// are inclusive), no data without a measurement, and no verdict without a
// target; and how targets print.
#include "kicker/agents/training/fidelity_targets.h"

#include <gtest/gtest.h>

namespace kicker {
namespace {

TEST(FidelityTargets, AtLeastIsMetAtItsBoundAndMissedJustBelow) {
  const Target t = Target::at_least(0.95);
  EXPECT_EQ(judge(t, 0.95), Verdict::Met);
  EXPECT_EQ(judge(t, 57.0 / 60.0), Verdict::Met);  // a rate that is 0.95 in decimal
  EXPECT_EQ(judge(t, 1.0), Verdict::Met);
  EXPECT_EQ(judge(t, 0.949), Verdict::Missed);
}

TEST(FidelityTargets, AtMostIsMetAtItsBoundAndMissedJustAbove) {
  const Target t = Target::at_most(0.2);
  EXPECT_EQ(judge(t, 0.2), Verdict::Met);
  EXPECT_EQ(judge(t, 0.0), Verdict::Met);
  EXPECT_EQ(judge(t, 0.201), Verdict::Missed);
}

TEST(FidelityTargets, WithinIsMetAtBothEdgesOfTheBand) {
  const Target t = Target::within(0.6, 0.1);
  EXPECT_EQ(judge(t, 0.5), Verdict::Met);
  EXPECT_EQ(judge(t, 0.7), Verdict::Met);
  EXPECT_EQ(judge(t, 0.6), Verdict::Met);
  EXPECT_EQ(judge(t, 0.499), Verdict::Missed);
  EXPECT_EQ(judge(t, 0.701), Verdict::Missed);
  EXPECT_EQ(judge(t, 1.0), Verdict::Missed);  // better than the real table is off too
}

TEST(FidelityTargets, WithinAFactorIsMetFromHalfToTwiceTheThesis) {
  const Target t = Target::within_factor(172, 2);
  EXPECT_EQ(judge(t, 86), Verdict::Met);
  EXPECT_EQ(judge(t, 344), Verdict::Met);
  EXPECT_EQ(judge(t, 85.9), Verdict::Missed);
  EXPECT_EQ(judge(t, 344.1), Verdict::Missed);
}

TEST(FidelityTargets, NoMeasurementIsNoDataAndNoTargetIsNoVerdict) {
  EXPECT_EQ(judge(Target::at_least(0.6), std::nullopt), Verdict::NoData);
  EXPECT_EQ(judge(Target::at_least(0.6), std::nan("")), Verdict::NoData);
  EXPECT_EQ(judge(Target::none(), 0.5), Verdict::NoTarget);
  EXPECT_STREQ(verdict_name(Verdict::Met), "met");
  EXPECT_STREQ(verdict_name(Verdict::Missed), "missed");
}

TEST(FidelityTargets, TargetsPrintInTheirUnits) {
  EXPECT_EQ(format_target(Target::at_least(0.95), Unit::Fraction), ">= 95%");
  EXPECT_EQ(format_target(Target::at_most(0.01), Unit::Fraction), "<= 1.0%");
  EXPECT_EQ(format_target(Target::within(0.9, 0.1), Unit::Fraction), "80-100%");
  EXPECT_EQ(format_target(Target::within(0.96, 0.1), Unit::Fraction), "86-100%");  // clipped at 100 %
  EXPECT_EQ(format_target(Target::within_factor(172, 2), Unit::Seconds), "86-344 s");
  EXPECT_EQ(format_target(Target::at_most(0.5), Unit::PerMinute), "<= 0.50/min");
  EXPECT_EQ(format_target(Target::none(), Unit::Count), "-");
}

TEST(FidelityTargets, ARowJudgesItselfAndSaysSoInJson) {
  FidelityRow r;
  r.key = "defender.passparallel.success";
  r.measured = 0.85;
  r.detail = "(17/20)";
  r.target = Target::within(0.9, 0.1);
  r.thesis = 0.9;
  EXPECT_EQ(r.judged().verdict, Verdict::Met);
  EXPECT_EQ(r.measured_text(), "85% (17/20)");
  const nlohmann::json j = r.to_json();
  EXPECT_EQ(j["verdict"], "met");
  EXPECT_EQ(j["met"], true);
  EXPECT_EQ(j["rule"], "within");
  EXPECT_DOUBLE_EQ(j["measured"].get<double>(), 0.85);
  r.measured.reset();
  EXPECT_EQ(r.judged().verdict, Verdict::NoData);
  EXPECT_TRUE(r.to_json()["measured"].is_null());
}

}  // namespace
}  // namespace kicker
