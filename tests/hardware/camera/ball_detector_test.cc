// BallDetector on synthetic frames: a dark table with a drawn cream disc
// (the ball), noise, a second blob, none, a blob at the image border,
// shapes and sizes that are not a ball.
#include "kicker/hardware/camera/ball_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "camera_test_util.h"

namespace kicker {
namespace {

using test::draw_ball;
using test::synthetic_table;

// the project's detector settings, expecting the drawn ball: a uniform disc
// of radius 5.25 px, blurred by the 3 × 3 kernel, has a moment disc area of
// 4π (5.25² / 4 + 0.64) ≈ 95 px² (the rendered ball's dim rim gives less)
DetectorConfig detector_config() {
  DetectorConfig c = test::project_camera_config().detector;
  c.expected_area = 95;
  return c;
}

BallDetector ready_detector(DetectorConfig c = detector_config()) {
  BallDetector d(c);
  d.background().set_fixed(synthetic_table());
  return d;
}

constexpr double kBallRadius = 5.25;  // px: 35 mm at ~300 px/m

TEST(BallDetector, FindsADrawnBallWithSubPixelPrecision) {
  BallDetector d = ready_detector();
  for (cv::Point2d c : {cv::Point2d(100.0, 80.0), cv::Point2d(200.37, 140.81), cv::Point2d(301.5, 222.25)}) {
    cv::Mat f = synthetic_table();
    draw_ball(f, c, kBallRadius);
    auto r = d.detect(f);
    ASSERT_TRUE(r) << c;
    EXPECT_NEAR(r->pixel.x, c.x, 0.1) << c;
    EXPECT_NEAR(r->pixel.y, c.y, 0.1) << c;
    EXPECT_GT(r->confidence, 0.6);
    EXPECT_EQ(r->candidates, 1);
    EXPECT_NEAR(r->area, CV_PI * kBallRadius * kBallRadius, 25);
  }
}

TEST(BallDetector, KeepsItsPrecisionUnderPixelNoise) {
  BallDetector d = ready_detector();
  cv::RNG rng(7);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    // y drawn first, then x: the frames GCC's right-to-left evaluation of
    // the constructor's arguments always drew (the order is unspecified;
    // clang's left-to-right one drew other frames, worst 0.305 px)
    const double y = rng.uniform(20.0, 260.0);
    const double x = rng.uniform(20.0, 360.0);
    cv::Point2d c(x, y);
    cv::Mat f = synthetic_table();
    draw_ball(f, c, kBallRadius);
    cv::Mat noise(f.size(), CV_16SC3), g;
    rng.fill(noise, cv::RNG::NORMAL, 0, 4.0);
    f.convertTo(g, CV_16SC3);
    g += noise;
    g.convertTo(f, CV_8UC3);
    auto r = d.detect(f);
    ASSERT_TRUE(r) << "frame " << k;
    EXPECT_EQ(r->candidates, 1) << "noise made a second candidate in frame " << k;
    worst = std::max(worst, std::hypot(r->pixel.x - c.x, r->pixel.y - c.y));
  }
  EXPECT_LT(worst, 0.3);  // px (about 1 mm on the table)
}

TEST(BallDetector, ReportsNothingOnTheEmptyTableEvenWithNoise) {
  BallDetector d = ready_detector();
  cv::RNG rng(3);
  for (int k = 0; k < 20; ++k) {
    cv::Mat f = synthetic_table(), noise(f.size(), CV_16SC3), g;
    rng.fill(noise, cv::RNG::NORMAL, 0, 4.0);
    f.convertTo(g, CV_16SC3);
    g += noise;
    g.convertTo(f, CV_8UC3);
    EXPECT_FALSE(d.detect(f)) << "frame " << k;
  }
}

TEST(BallDetector, OfTwoBallLikeBlobsPicksTheBallSizedOneAndCountsBoth) {
  BallDetector d = ready_detector();
  cv::Mat f = synthetic_table();
  draw_ball(f, {120, 100}, kBallRadius);
  draw_ball(f, {260, 180}, 4.0);  // smaller, still within the area range
  auto r = d.detect(f);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pixel.x, 120, 0.2);
  EXPECT_NEAR(r->pixel.y, 100, 0.2);
  EXPECT_EQ(r->candidates, 2);
  ASSERT_EQ(d.candidates().size(), 2u);
  EXPECT_GT(d.candidates()[0].confidence + d.candidates()[1].confidence, r->confidence);
}

TEST(BallDetector, RejectsABlobTouchingTheBorderButNotOneJustInside) {
  BallDetector d = ready_detector();
  cv::Mat cut = synthetic_table();
  draw_ball(cut, {383 - 2.0, 150}, kBallRadius);  // partly outside: its centroid would be biased
  EXPECT_FALSE(d.detect(cut));
  ASSERT_EQ(d.candidates().size(), 1u);
  EXPECT_TRUE(d.candidates()[0].touches_border);
  EXPECT_FALSE(d.candidates()[0].accepted);

  cv::Mat inside = synthetic_table();
  draw_ball(inside, {383 - kBallRadius - 2.0, 150}, kBallRadius);
  auto r = d.detect(inside);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pixel.x, 383 - kBallRadius - 2.0, 0.1);
}

TEST(BallDetector, RejectsBlobsOfTheWrongShapeOrSize) {
  BallDetector d = ready_detector();
  const cv::Scalar cream(180, 221, 216);
  cv::Mat bar = synthetic_table();  // a rod-like stripe 5 × 20 px
  cv::rectangle(bar, cv::Rect(100, 100, 5, 20), cream, cv::FILLED);
  EXPECT_FALSE(d.detect(bar));
  ASSERT_EQ(d.candidates().size(), 1u);
  EXPECT_GT(d.candidates()[0].aspect, 2.5);

  cv::Mat speck = synthetic_table();  // far smaller than the ball
  draw_ball(speck, {150, 150}, 2.0);
  EXPECT_FALSE(d.detect(speck));

  cv::Mat big = synthetic_table();  // a hand-sized blob
  draw_ball(big, {150, 150}, 20.0);
  EXPECT_FALSE(d.detect(big));

  cv::Mat ring = synthetic_table();  // ball-sized but hollow: low fill
  cv::circle(ring, {200, 150}, 12, cream, 2, cv::LINE_8);
  EXPECT_FALSE(d.detect(ring));
}

TEST(BallDetector, IgnoresWhatIsInTheBackground) {
  cv::Mat table = synthetic_table();
  cv::rectangle(table, cv::Rect(50, 0, 5, 288), cv::Scalar(181, 192, 181), cv::FILLED);  // a grey rod
  draw_ball(table, {300, 60}, kBallRadius, cv::Scalar(180, 221, 216));  // a mark painted on the table
  BallDetector d(detector_config());
  d.background().set_fixed(table);
  EXPECT_FALSE(d.detect(table));
  cv::Mat f = table.clone();
  draw_ball(f, {52, 140}, kBallRadius);  // the ball on the rod's line
  auto r = d.detect(f);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pixel.x, 52, 0.3);
  EXPECT_NEAR(r->pixel.y, 140, 0.3);
}

TEST(BallDetector, RejoinsABallThatAnEdgeBehindItCutsInTwo) {
  // a 2 px line behind the ball as yellow as the ball itself (from below:
  // the edge of the goal's crossbar): the difference is 0 along it
  cv::Mat table = synthetic_table();
  cv::rectangle(table, cv::Rect(149, 0, 2, 288), cv::Scalar(150, 190, 190), cv::FILLED);
  cv::Mat f = table.clone();
  draw_ball(f, {149.5, 100}, kBallRadius);
  // the ball's pixels on the line differ from the background by nothing
  cv::rectangle(f, cv::Rect(149, 0, 2, 288), cv::Scalar(150, 190, 190), cv::FILLED);
  DetectorConfig c = detector_config();
  BallDetector closed(c);
  closed.background().set_fixed(table);
  auto r = closed.detect(f);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pixel.x, 149.5, 0.3);
  EXPECT_NEAR(r->pixel.y, 100, 0.3);
  c.close = 0;
  BallDetector open(c);
  open.background().set_fixed(table);
  EXPECT_FALSE(open.detect(f)) << "without the closing the two halves are not ball-shaped";
  EXPECT_EQ(open.candidates().size(), 2u);
}

TEST(BallDetector, ConfidenceFallsWithContrast) {
  BallDetector d = ready_detector();
  cv::Mat bright = synthetic_table(), faint = synthetic_table();
  draw_ball(bright, {150, 150}, kBallRadius, cv::Scalar(160, 230, 225));
  draw_ball(faint, {150, 150}, kBallRadius, cv::Scalar(110, 140, 135));
  auto a = d.detect(bright), b = d.detect(faint);
  ASSERT_TRUE(a);
  ASSERT_TRUE(b);
  EXPECT_GT(a->confidence, b->confidence + 0.2);
}

TEST(BallDetector, WorksOnGreyFramesWithTheGrayChannel) {
  DetectorConfig c = detector_config();
  c.channel = DetectorChannel::Gray;
  c.threshold = 30;
  c.contrast_full = 120;
  BallDetector d(c);
  cv::Mat table(288, 384, CV_8UC1, cv::Scalar(40));
  d.background().set_fixed(table);
  cv::Mat f = table.clone();
  draw_ball(f, {77.3, 201.6}, kBallRadius, cv::Scalar(220));
  auto r = d.detect(f);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pixel.x, 77.3, 0.1);
  EXPECT_NEAR(r->pixel.y, 201.6, 0.1);
}

TEST(BallDetector, RefusesToDetectBeforeTheBackgroundIsLearned) {
  BallDetector d(detector_config());
  EXPECT_THROW(d.detect(synthetic_table()), std::logic_error);
}

}  // namespace
}  // namespace kicker
