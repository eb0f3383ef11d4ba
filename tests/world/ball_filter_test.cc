// BallFilter (SPEC §3): the constant-velocity Kalman filter over the camera's
// ball positions. The camera is simulated as SPEC §3 describes it: 50 Hz,
// σ = 3 mm per axis, frames carrying the time they were taken, some dropped.
// Random tests use a seeded std::mt19937, so every run sees the same noise.
#include "kicker/env/world/ball_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <new>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "world_test_util.h"

// ---- allocation counter ------------------------------------------------------
// Global replacements of operator new/delete: they count allocations while
// `g_counting` is set, so a test can check that update() never allocates.

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load()) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC sees free() of memory from operator new once these are inlined; here
// that pairing is the point
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace kicker {
namespace {

using test::config_error_of;
using test::key_of;

constexpr double kDt = 0.02;      // camera period (s), 50 Hz
constexpr double kNoise = 0.003;  // camera position noise per axis (m)

// the SPEC §3 camera: Gaussian noise on each axis, optional frame drops
class Camera {
 public:
  explicit Camera(unsigned seed) : rng_(seed), noise_(0.0, kNoise) {}
  Vec2 see(Vec2 p) { return {p.x + noise_(rng_), p.y + noise_(rng_)}; }
  bool dropped(double probability) { return std::bernoulli_distribution(probability)(rng_); }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
};

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// frame k is taken at k·kDt
double frame_time(int k) { return k * kDt; }

// feeds frames first..last (inclusive) of a trajectory, seen by `cam`
void feed(BallFilter& f, Camera& cam, const std::function<Vec2(double)>& truth, int first, int last) {
  for (int k = first; k <= last; ++k) f.update(frame_time(k), cam.see(truth(frame_time(k))));
}

// ---- initialisation ----------------------------------------------------------

TEST(BallFilter, IsNotValidBeforeTheFirstMeasurement) {
  BallFilter f;
  EXPECT_FALSE(f.valid());
  f.update(0.0, std::nullopt);
  f.update(kDt, std::nullopt);
  EXPECT_FALSE(f.valid());
  EXPECT_EQ(f.frames_missed(), 2);
  EXPECT_FALSE(f.time_to_x(0.0).has_value());
}

TEST(BallFilter, FirstMeasurementSetsPositionWithZeroVelocity) {
  BallFilterConfig c;
  BallFilter f(c);
  f.update(1.5, Vec2{0.12, -0.07});
  EXPECT_TRUE(f.valid());
  EXPECT_TRUE(f.reinitialized());
  EXPECT_DOUBLE_EQ(f.time(), 1.5);
  EXPECT_DOUBLE_EQ(f.position().x, 0.12);
  EXPECT_DOUBLE_EQ(f.position().y, -0.07);
  EXPECT_DOUBLE_EQ(f.velocity().x, 0.0);
  EXPECT_DOUBLE_EQ(f.velocity().y, 0.0);
  EXPECT_DOUBLE_EQ(f.speed(), 0.0);
  EXPECT_NEAR(f.position_sigma(), c.measurement_sigma, 1e-15);
}

TEST(BallFilter, SecondMeasurementGivesTheVelocityOfAFastBall) {
  // 3 m/s: the second frame lies 60 mm from the first (beyond jump_distance);
  // the two frames still give the velocity at once
  auto truth = [](double t) { return Vec2{-0.4 + 3.0 * t, 0.1 - 0.5 * t}; };
  Camera cam(11);
  BallFilter f;
  feed(f, cam, truth, 0, 1);
  EXPECT_TRUE(f.valid());
  EXPECT_NEAR(f.velocity().x, 3.0, 0.5);
  EXPECT_NEAR(f.velocity().y, -0.5, 0.5);
  feed(f, cam, truth, 2, 9);
  EXPECT_FALSE(f.reinitialized());
  EXPECT_NEAR(f.velocity().x, 3.0, 0.1);
  EXPECT_NEAR(f.velocity().y, -0.5, 0.1);
}

TEST(BallFilter, ResetForgetsEverything) {
  Camera cam(12);
  BallFilter f;
  feed(f, cam, [](double) { return Vec2{0.1, 0.1}; }, 0, 20);
  f.update(frame_time(21), std::nullopt);
  f.reset();
  EXPECT_FALSE(f.valid());
  EXPECT_EQ(f.frames_missed(), 0);
  EXPECT_FALSE(f.reinitialized());
  // a measurement at any time, even earlier than before, starts afresh
  f.update(0.0, Vec2{-0.2, 0.0});
  EXPECT_TRUE(f.valid());
  EXPECT_TRUE(f.reinitialized());
  EXPECT_DOUBLE_EQ(f.position().x, -0.2);
}

// ---- a still ball ------------------------------------------------------------

TEST(BallFilter, StillBallIsEstimatedWellBelowCameraNoiseAndStaysStill) {
  // 3000 cycles (60 s) of a still ball, 1% of the frames dropped; after 25
  // frames the position error is well below the camera's 3 mm and the speed
  // below the still class (0.03 m/s) in at least 99% of the cycles
  const Vec2 ball{0.13, -0.21};
  const int cycles = 3000, settle = 25;
  Camera cam(1);
  BallFilter f;
  double sum_sq = 0;
  int counted = 0, slow = 0, reinits = 0;
  std::vector<double> speeds;
  for (int k = 0; k < cycles; ++k) {
    bool drop = k > 0 && cam.dropped(0.01);
    f.update(frame_time(k), drop ? std::nullopt : std::optional<Vec2>(cam.see(ball)));
    if (k > 0 && f.reinitialized()) ++reinits;
    ASSERT_TRUE(f.valid()) << "cycle " << k;
    if (k < settle) continue;
    double e = distance(f.position(), ball);
    sum_sq += e * e;
    ++counted;
    if (f.speed() < 0.03) ++slow;
    speeds.push_back(f.speed());
  }
  // per-axis error σ from the 2-D mean square
  double sigma = std::sqrt(sum_sq / (2.0 * counted));
  std::sort(speeds.begin(), speeds.end());
  double p99 = speeds[static_cast<std::size_t>(0.99 * static_cast<double>(speeds.size()))];
  std::printf("[ figures  ] still ball: position error sigma %.2f mm, speed p99 %.4f m/s, "
              "still %.2f%%, reinit %d\n",
              1e3 * sigma, p99, 100.0 * slow / counted, reinits);
  EXPECT_LT(sigma, 0.0015);
  EXPECT_GE(slow, 0.99 * counted);
  EXPECT_LT(reinits, 0.005 * cycles);
}

TEST(BallFilter, StillBallSpeedSettlesWithinTwentyFiveFrames) {
  // from the first frame on, the velocity estimate is the difference of
  // noisy positions; averaged over 25 frames it is below the still class
  int still = 0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    Camera cam(100 + static_cast<unsigned>(trial));
    BallFilter f;
    feed(f, cam, [](double) { return Vec2{0.0, 0.0}; }, 0, 24);
    if (f.speed() < 0.03) ++still;
  }
  EXPECT_GE(still, 0.9 * trials);
}

// ---- a rolling ball ----------------------------------------------------------

TEST(BallFilter, RollingBallVelocityIsWithinFivePercentAfterTenFrames) {
  auto truth = [](double t) { return Vec2{-0.5 + 1.0 * t, 0.05}; };
  Camera cam(2);
  BallFilter f;
  feed(f, cam, truth, 0, 9);
  EXPECT_NEAR(f.velocity().x, 1.0, 0.05);
  EXPECT_NEAR(f.velocity().y, 0.0, 0.05);
  // and stays there
  for (int k = 10; k < 50; ++k) {
    feed(f, cam, truth, k, k);
    EXPECT_NEAR(f.velocity().x, 1.0, 0.05) << "frame " << k;
    EXPECT_FALSE(f.reinitialized()) << "frame " << k;
  }
}

TEST(BallFilter, RollingBallTimeToALineAheadIsWithinTwentyMilliseconds) {
  // several balls, each 10 frames into its track, asked when it reaches a
  // line 0.3 m ahead of where it truly is at the estimate's time
  for (unsigned seed = 20; seed < 30; ++seed) {
    auto truth = [](double t) { return Vec2{-0.5 + 1.0 * t, -0.1 + 0.2 * t}; };
    Camera cam(seed);
    BallFilter f;
    feed(f, cam, truth, 0, 9);
    double line = truth(f.time()).x + 0.3;
    std::optional<double> t = f.time_to_x(line);
    ASSERT_TRUE(t.has_value()) << "seed " << seed;
    EXPECT_NEAR(*t, 0.3, 0.02) << "seed " << seed;
  }
}

TEST(BallFilter, IrregularFrameTimesDoNotSpoilTheVelocity) {
  // frame times jitter by up to ±4 ms around the 50 Hz grid
  auto truth = [](double t) { return Vec2{0.4 - 0.8 * t, 0.2 * t}; };
  Camera cam(3);
  std::uniform_real_distribution<double> jitter(-0.004, 0.004);
  BallFilter f;
  for (int k = 0; k < 30; ++k) {
    double t = frame_time(k) + jitter(cam.rng());
    f.update(t, cam.see(truth(t)));
    if (k > 0) {
      EXPECT_FALSE(f.reinitialized()) << "frame " << k;
    }
  }
  EXPECT_NEAR(f.velocity().x, -0.8, 0.04);
  EXPECT_NEAR(f.velocity().y, 0.2, 0.04);
  EXPECT_LT(distance(f.position(), truth(f.time())), 0.003);
}

TEST(BallFilter, DeceleratingBallIsTrackedWithoutReinitialising) {
  // rolling friction slows the ball by ≈ 0.12 m/s² (table.json); over 5 s
  // from 1.5 m/s the constant-velocity filter lags by little and never
  // mistakes the slow change for an impact
  const double v0 = 1.5, a = 0.12;
  auto truth = [&](double t) { return Vec2{-0.5 + v0 * t - 0.5 * a * t * t, 0.0}; };
  Camera cam(4);
  BallFilter f;
  int reinits = 0;
  double worst_v = 0;
  for (int k = 0; k < 250; ++k) {
    feed(f, cam, truth, k, k);
    if (k > 0 && f.reinitialized()) ++reinits;
    if (k >= 25) worst_v = std::max(worst_v, std::abs(f.velocity().x - (v0 - a * f.time())));
  }
  EXPECT_EQ(reinits, 0);
  EXPECT_LT(worst_v, 0.06);
}

// ---- dropped frames ----------------------------------------------------------

TEST(BallFilter, OneFrameInThreeDroppedKeepsTheEstimateValidAndAccurate) {
  // with every third frame missing the estimate stays valid at every frame
  // and, once settled, beats a single camera frame (σ = 3 mm)
  auto truth = [](double t) { return Vec2{-0.5 + 1.0 * t, 0.1}; };
  Camera cam(5);
  BallFilter f;
  double sum_sq = 0;
  int counted = 0;
  for (int k = 0; k < 90; ++k) {
    double t = frame_time(k);
    bool drop = k % 3 == 2;
    f.update(t, drop ? std::nullopt : std::optional<Vec2>(cam.see(truth(t))));
    ASSERT_TRUE(f.valid()) << "frame " << k;
    EXPECT_EQ(f.frames_missed(), drop ? 1 : 0);
    EXPECT_DOUBLE_EQ(f.time(), t);  // a dropped frame still advances the estimate
    if (k > 0) {
      EXPECT_FALSE(f.reinitialized()) << "frame " << k;
    }
    if (k < 15) continue;
    double e = distance(f.position(), truth(t));
    EXPECT_LT(e, 0.006) << "frame " << k;
    EXPECT_NEAR(f.velocity().x, 1.0, 0.05) << "frame " << k;
    sum_sq += e * e;
    ++counted;
  }
  EXPECT_LT(std::sqrt(sum_sq / (2.0 * counted)), 0.002);
}

TEST(BallFilter, ARunOfFiveMissingFramesIsCoastedThrough) {
  auto truth = [](double t) { return Vec2{-0.5 + 1.0 * t, 0.1 - 0.3 * t}; };
  Camera cam(6);
  BallFilter f;
  feed(f, cam, truth, 0, 29);
  double sigma_before = f.position_sigma();
  for (int k = 30; k < 35; ++k) {
    f.update(frame_time(k), std::nullopt);
    EXPECT_TRUE(f.valid());
    EXPECT_EQ(f.frames_missed(), k - 29);
    EXPECT_LT(distance(f.position(), truth(frame_time(k))), 0.004) << "frame " << k;
  }
  // coasting makes the estimate less certain
  EXPECT_GT(f.position_sigma(), sigma_before);
  feed(f, cam, truth, 35, 35);
  EXPECT_FALSE(f.reinitialized());
  EXPECT_EQ(f.frames_missed(), 0);
  EXPECT_LT(distance(f.position(), truth(frame_time(35))), 0.004);
}

TEST(BallFilter, WithoutFramesForLongerThanMaxCoastTheEstimateIsLost) {
  BallFilterConfig c;
  auto truth = [](double t) { return Vec2{-0.5 + 0.5 * t, 0.0}; };
  Camera cam(7);
  BallFilter f(c);
  feed(f, cam, truth, 0, 19);
  const double last_seen = frame_time(19);
  int k = 20;
  for (; f.valid(); ++k) {
    ASSERT_LT(k, 100) << "never lost";
    f.update(frame_time(k), std::nullopt);
    EXPECT_EQ(f.valid(), frame_time(k) - last_seen <= c.max_coast) << "frame " << k;
  }
  // lost after 10 or 11 missed frames: 0.2 s of 50 Hz frames
  EXPECT_GE(f.frames_missed(), 10);
  EXPECT_LE(f.frames_missed(), 11);
  EXPECT_FALSE(f.time_to_x(1.0).has_value());
  // the ball reappears elsewhere: the next measurement starts afresh
  f.update(frame_time(k), Vec2{0.3, 0.2});
  EXPECT_TRUE(f.valid());
  EXPECT_TRUE(f.reinitialized());
  EXPECT_EQ(f.frames_missed(), 0);
  EXPECT_DOUBLE_EQ(f.position().x, 0.3);
  EXPECT_DOUBLE_EQ(f.position().y, 0.2);
  EXPECT_DOUBLE_EQ(f.speed(), 0.0);
}

// ---- frame times -------------------------------------------------------------

TEST(BallFilter, RepeatedOrOlderFramesAreNotFused) {
  Camera cam(8);
  BallFilter f;
  feed(f, cam, [](double) { return Vec2{0.0, 0.0}; }, 0, 20);
  const double t = f.time();
  const Vec2 p = f.position(), v = f.velocity();
  f.update(t, Vec2{0.01, 0.01});           // the same frame time again
  f.update(t - kDt, Vec2{-0.01, 0.02});    // an older frame
  f.update(t - 1.0, Vec2{0.5, 0.5});       // much older, far away
  EXPECT_FALSE(f.reinitialized());
  EXPECT_DOUBLE_EQ(f.time(), t);
  EXPECT_DOUBLE_EQ(f.position().x, p.x);
  EXPECT_DOUBLE_EQ(f.position().y, p.y);
  EXPECT_DOUBLE_EQ(f.velocity().x, v.x);
  EXPECT_DOUBLE_EQ(f.velocity().y, v.y);
  EXPECT_EQ(f.frames_missed(), 0);
}

TEST(BallFilter, AMissAtTheSameTimeIsJustAMiss) {
  Camera cam(9);
  BallFilter f;
  feed(f, cam, [](double t) { return Vec2{0.2 * t, 0.0}; }, 0, 20);
  const double t = f.time();
  const Vec2 p = f.position();
  f.update(t, std::nullopt);
  EXPECT_EQ(f.frames_missed(), 1);
  EXPECT_DOUBLE_EQ(f.time(), t);
  EXPECT_DOUBLE_EQ(f.position().x, p.x);
  f.update(t + kDt, std::nullopt);
  EXPECT_EQ(f.frames_missed(), 2);
  EXPECT_DOUBLE_EQ(f.time(), t + kDt);
  EXPECT_TRUE(f.valid());
}

// ---- surprises, kicks and bounces --------------------------------------------

TEST(BallFilter, ASingleOutlierIsNotFused) {
  // 20 mm off: ≈ 6σ of the innovation, but below jump_distance
  const Vec2 ball{0.05, 0.05};
  Camera cam(10);
  BallFilter f;
  feed(f, cam, [&](double) { return ball; }, 0, 40);
  f.update(frame_time(41), Vec2{ball.x + 0.02, ball.y});
  EXPECT_FALSE(f.reinitialized());
  EXPECT_TRUE(f.valid());
  EXPECT_DOUBLE_EQ(f.time(), frame_time(41));
  EXPECT_LT(distance(f.position(), ball), 0.002);
  EXPECT_LT(f.speed(), 0.03);
  // the next ordinary frame is fused again
  feed(f, cam, [&](double) { return ball; }, 42, 42);
  EXPECT_FALSE(f.reinitialized());
  EXPECT_LT(distance(f.position(), ball), 0.002);
}

TEST(BallFilter, AJumpBeyondJumpDistanceReinitialisesAtOnce) {
  BallFilterConfig c;
  Camera cam(13);
  BallFilter f(c);
  feed(f, cam, [](double) { return Vec2{0.0, 0.0}; }, 0, 40);
  const Vec2 there{0.0, 2 * c.jump_distance};
  f.update(frame_time(41), there);
  EXPECT_TRUE(f.reinitialized());
  EXPECT_DOUBLE_EQ(f.position().x, there.x);
  EXPECT_DOUBLE_EQ(f.position().y, there.y);
  // the frame before agreed with the old track: the velocity is unknown
  EXPECT_DOUBLE_EQ(f.speed(), 0.0);
  // the ball is really there: the following frames are fused
  feed(f, cam, [&](double) { return there; }, 42, 50);
  EXPECT_FALSE(f.reinitialized());
  EXPECT_LT(distance(f.position(), there), 0.003);
}

// what happened after an impact at time t_impact that changed vx from v0 to v1
struct ImpactResult {
  int reinit_frame = -1;  // first frame after the impact (1 = the first) that re-initialised
  double vx_error_6 = 0;  // |vx − v1| 6 frames after the impact
  double vx_error_10 = 0; // and 10 frames after
};

ImpactResult run_impact(Camera& cam, double v0, double v1, double t_impact) {
  const Vec2 p_impact{0.3, -0.1};
  auto truth = [&](double t) {
    double dt = t - t_impact;
    return Vec2{p_impact.x + (dt < 0 ? v0 : v1) * dt, p_impact.y};
  };
  BallFilter f;
  ImpactResult r;
  int k = 0;
  for (; frame_time(k) <= t_impact; ++k) feed(f, cam, truth, k, k);
  for (int after = 1; after <= 10; ++after, ++k) {
    feed(f, cam, truth, k, k);
    if (f.reinitialized() && r.reinit_frame < 0) r.reinit_frame = after;
    if (after == 6) r.vx_error_6 = std::abs(f.velocity().x - v1);
  }
  r.vx_error_10 = std::abs(f.velocity().x - v1);
  return r;
}

// 100 impacts, each at a random phase within a camera period after
// `t_before` of tracking: every one re-initialises within 3 frames; 6 frames
// after, vx is within 0.1 m/s of v1 in at least 95 of them (the camera noise
// leaves σ ≈ 0.05 m/s after 4–6 frames), 10 frames after in all of them
void expect_impacts_recovered(double v0, double v1, double t_before, unsigned seed) {
  Camera cam(seed);
  std::uniform_real_distribution<double> phase(0.0, kDt);
  const int impacts = 100;
  int close_6 = 0;
  double worst_6 = 0, worst_10 = 0;
  for (int i = 0; i < impacts; ++i) {
    ImpactResult r = run_impact(cam, v0, v1, t_before + phase(cam.rng()));
    EXPECT_GE(r.reinit_frame, 1) << "impact " << i;
    EXPECT_LE(r.reinit_frame, 3) << "impact " << i;
    EXPECT_LT(r.vx_error_10, 0.1) << "impact " << i;
    if (r.vx_error_6 < 0.1) ++close_6;
    worst_6 = std::max(worst_6, r.vx_error_6);
    worst_10 = std::max(worst_10, r.vx_error_10);
  }
  std::printf("[ figures  ] impact %.1f -> %.1f m/s: |vx error| < 0.1 m/s 6 frames after in %d%%, "
              "worst %.3f m/s; 10 frames after worst %.3f m/s\n",
              v0, v1, 100 * close_6 / impacts, worst_6, worst_10);
  EXPECT_GE(close_6, 95);
}

TEST(BallFilter, ABounceOffAWallReinitialisesWithinThreeFramesAndFindsTheNewVelocity) {
  // 1 m/s into a wall, back at −0.6 m/s
  expect_impacts_recovered(1.0, -0.6, 0.5, 200);
}

TEST(BallFilter, AKickOfAStillBallReinitialisesWithinThreeFramesAndFindsTheNewVelocity) {
  // a still ball, suddenly at 3 m/s
  expect_impacts_recovered(0.0, 3.0, 1.0, 300);
}

// ---- prediction --------------------------------------------------------------

TEST(BallFilter, PredictExtrapolatesAtConstantVelocityBothWays) {
  Camera cam(14);
  BallFilter f;
  feed(f, cam, [](double t) { return Vec2{-0.3 + 0.8 * t, 0.1 - 0.4 * t}; }, 0, 20);
  const Vec2 p = f.position(), v = f.velocity();
  for (double dt : {-0.1, 0.0, 0.05, 0.5}) {
    Vec2 q = f.predict(f.time() + dt);
    EXPECT_NEAR(q.x, p.x + v.x * dt, 1e-12);
    EXPECT_NEAR(q.y, p.y + v.y * dt, 1e-12);
  }
}

TEST(BallFilter, TimeToXIsTheTimeUntilTheBallReachesTheLine) {
  Camera cam(15);
  BallFilter f;
  feed(f, cam, [](double t) { return Vec2{0.2 - 1.0 * t, 0.0}; }, 0, 20);
  const double c = -0.4;
  std::optional<double> t = f.time_to_x(c);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(f.predict(f.time() + *t).x, c, 1e-12);
  // a line behind the ball: it moves away from it
  EXPECT_FALSE(f.time_to_x(f.position().x + 0.1).has_value());
  // a ball on the line reaches it now
  std::optional<double> now = f.time_to_x(f.position().x);
  ASSERT_TRUE(now.has_value());
  EXPECT_DOUBLE_EQ(*now, 0.0);
}

TEST(BallFilter, AStillBallNeverReachesALine) {
  // noise-free frames of a still ball: vx is exactly 0
  BallFilter f;
  for (int k = 0; k < 10; ++k) f.update(frame_time(k), Vec2{0.1, 0.0});
  ASSERT_TRUE(f.valid());
  EXPECT_FALSE(f.time_to_x(0.2).has_value());
  EXPECT_FALSE(f.time_to_x(0.0).has_value());
  // unless it is on it
  std::optional<double> now = f.time_to_x(0.1);
  ASSERT_TRUE(now.has_value());
  EXPECT_DOUBLE_EQ(*now, 0.0);
}

TEST(BallFilter, BelowTheMinimumCrossingSpeedALineIsNeverReached) {
  BallFilterConfig c;
  c.min_crossing_speed = 0.05;
  BallFilter f(c);
  // noise-free frames of a ball creeping at 0.02 m/s towards x = 0.2
  for (int k = 0; k < 100; ++k) f.update(frame_time(k), Vec2{0.1 + 0.02 * frame_time(k), 0.0});
  ASSERT_NEAR(f.velocity().x, 0.02, 1e-3);
  EXPECT_FALSE(f.time_to_x(0.2).has_value());
  c.min_crossing_speed = 0.01;
  BallFilter g(c);
  for (int k = 0; k < 100; ++k) g.update(frame_time(k), Vec2{0.1 + 0.02 * frame_time(k), 0.0});
  EXPECT_TRUE(g.time_to_x(0.2).has_value());
}

// ---- allocation --------------------------------------------------------------

TEST(BallFilter, UpdateDoesNotAllocate) {
  // frames, misses, surprises, jumps, losses and stale frames
  Camera cam(16);
  std::vector<std::optional<Vec2>> frames;
  for (int k = 0; k < 200; ++k) {
    if (k % 7 == 3 || (k >= 120 && k < 140)) {
      frames.emplace_back(std::nullopt);
    } else if (k == 60) {
      frames.emplace_back(Vec2{0.5, 0.5});
    } else if (k == 80) {
      frames.emplace_back(Vec2{0.02, 0.0});
    } else {
      frames.emplace_back(cam.see({0.0, 0.0}));
    }
  }
  BallFilter f;
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 200; ++k) {
    f.update(frame_time(k), frames[static_cast<std::size_t>(k)]);
    f.update(frame_time(k) - kDt, frames[static_cast<std::size_t>(k)]);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// ---- configuration -----------------------------------------------------------

const char* const kGoodFilter = R"({
  "filter": {
    "measurement_sigma": 0.004,
    "accel_sigma": 0.5,
    "initial_speed_sigma": 2.0,
    "gate_sigma": 5.0,
    "surprises_to_reinit": 3,
    "jump_distance": 0.08,
    "max_coast": 0.3,
    "min_crossing_speed": 0.002
  }
})";

const std::vector<std::string> kKeys = {"measurement_sigma", "accel_sigma",   "initial_speed_sigma",
                                        "gate_sigma",        "surprises_to_reinit", "jump_distance",
                                        "max_coast",         "min_crossing_speed"};

// the error of reading `filter` after `edit` changed the good document
std::string read_error(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(kGoodFilter);
  edit(j["filter"]);
  return config_error_of([&] {
    JsonConfig doc = JsonConfig::parse(j.dump(), "x.json");
    BallFilterConfig::read(doc.root().at("filter"));
  });
}

TEST(BallFilterConfig, ReadsEveryKey) {
  JsonConfig doc = JsonConfig::parse(kGoodFilter, "x.json");
  BallFilterConfig c = BallFilterConfig::read(doc.root().at("filter"));
  EXPECT_NO_THROW(doc.finish());  // every key was read
  EXPECT_DOUBLE_EQ(c.measurement_sigma, 0.004);
  EXPECT_DOUBLE_EQ(c.accel_sigma, 0.5);
  EXPECT_DOUBLE_EQ(c.initial_speed_sigma, 2.0);
  EXPECT_DOUBLE_EQ(c.gate_sigma, 5.0);
  EXPECT_EQ(c.surprises_to_reinit, 3);
  EXPECT_DOUBLE_EQ(c.jump_distance, 0.08);
  EXPECT_DOUBLE_EQ(c.max_coast, 0.3);
  EXPECT_DOUBLE_EQ(c.min_crossing_speed, 0.002);
}

TEST(BallFilterConfig, TheDefaultsAreInRange) {
  BallFilterConfig d;
  nlohmann::json j = {{"measurement_sigma", d.measurement_sigma}, {"accel_sigma", d.accel_sigma},
                      {"initial_speed_sigma", d.initial_speed_sigma}, {"gate_sigma", d.gate_sigma},
                      {"surprises_to_reinit", d.surprises_to_reinit}, {"jump_distance", d.jump_distance},
                      {"max_coast", d.max_coast}, {"min_crossing_speed", d.min_crossing_speed}};
  JsonConfig doc = JsonConfig::parse(j.dump(), "x.json");
  BallFilterConfig c = BallFilterConfig::read(doc.root());
  EXPECT_DOUBLE_EQ(c.accel_sigma, d.accel_sigma);
  EXPECT_EQ(c.surprises_to_reinit, d.surprises_to_reinit);
}

TEST(BallFilterConfig, EveryKeyIsRequired) {
  for (const std::string& key : kKeys) {
    std::string msg = read_error([&](nlohmann::json& f) { f.erase(key); });
    EXPECT_CONTAINS(msg, "x.json");
    EXPECT_CONTAINS(msg, key_of("filter." + key));
    EXPECT_CONTAINS(msg, "missing");
  }
}

TEST(BallFilterConfig, OutOfRangeValuesAreRejectedNamingTheKey) {
  struct Bad {
    std::string key;
    nlohmann::json value;
  };
  const std::vector<Bad> bad = {
      {"measurement_sigma", 0.0},  {"measurement_sigma", 1.0}, {"accel_sigma", -0.1},
      {"initial_speed_sigma", 0.0}, {"gate_sigma", 0.5},        {"surprises_to_reinit", 0},
      {"surprises_to_reinit", 2.5}, {"jump_distance", 0.0},     {"max_coast", -0.2},
      {"min_crossing_speed", 0.0},  {"gate_sigma", "four"},
  };
  for (const Bad& b : bad) {
    std::string msg = read_error([&](nlohmann::json& f) { f[b.key] = b.value; });
    EXPECT_CONTAINS(msg, "x.json");
    EXPECT_CONTAINS(msg, key_of("filter." + b.key));
  }
}

}  // namespace
}  // namespace kicker
