// Ball detection time per frame at 384 × 288 (SPEC §2: one frame every
// 20 ms), on a frame of the simulated under-table camera (rods turned, ball
// on the field, pixel noise) and on a synthetic frame; beside it the cost of
// rendering that frame (what the virtual table pays per cycle) and of
// mapping a detection to the table.
#include <benchmark/benchmark.h>

#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "kicker/hardware/camera/pixel_noise.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/ball_detector.h"
#include "kicker/hardware/camera/calibrate.h"
#include "kicker/hardware/camera/sim_frame_source.h"

namespace {

using namespace kicker;

CameraConfig camera_config() { return CameraConfig::load(data_path("configs/camera.json")); }

SimConfig sim_config() {
  SimConfig c = SimConfig::load(data_path("configs/sim.json"));
  c.camera.noise_sigma = 0;
  c.camera.drop_probability = 0;
  return c;
}


// the empty table and one frame of play, rendered once
struct RenderedFrames {
  cv::Mat background, play;
  RenderedFrames() {
    SimTable sim(sim_config());
    sim.reset(1);
    SimFrameSource camera(sim);
    sim.place_ball({0, 0, 10.0});
    background = camera.next()->image;
    for (int i = 0; i < kRodsPerTeam; ++i) {
      sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0.03, 0.5);
      sim.place_rod(Team::Opponent, static_cast<RodRole>(i), -0.02, -0.4);
    }
    sim.place_ball({-0.36, 0.12, sim.table().ball.radius});  // in the defender's band
    play = camera.next()->image;
    cv::RNG rng(1);
    add_pixel_noise(play, 3, rng);
  }
};

const RenderedFrames& rendered() {
  static RenderedFrames r;
  return r;
}

void BM_DetectRenderedFrame(benchmark::State& state) {
  BallDetector d(camera_config().detector);
  d.background().set_fixed(rendered().background);
  int found = 0;
  for (auto _ : state) {
    auto r = d.detect(rendered().play);
    found += r.has_value();
    benchmark::DoNotOptimize(r);
  }
  state.counters["found"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_DetectRenderedFrame)->Unit(benchmark::kMicrosecond);

void BM_DetectSyntheticFrame(benchmark::State& state) {
  BallDetector d(camera_config().detector);
  cv::Mat table(288, 384, CV_8UC3, cv::Scalar(40, 70, 30));
  d.background().set_fixed(table);
  cv::Mat f = table.clone();
  cv::circle(f, {200, 140}, 5, cv::Scalar(180, 221, 216), cv::FILLED, cv::LINE_AA);
  cv::RNG rng(2);
  add_pixel_noise(f, 3, rng);
  for (auto _ : state) benchmark::DoNotOptimize(d.detect(f));
}
BENCHMARK(BM_DetectSyntheticFrame)->Unit(benchmark::kMicrosecond);

void BM_PixelToTable(benchmark::State& state) {
  Calibration c;
  c.homography = cv::Matx33d(0.0033, 0, -0.64, 0, 0.0033, -0.48, 0, 0, 1);
  cv::Point2d p(201.3, 97.8);
  for (auto _ : state) benchmark::DoNotOptimize(c.to_table(p));
}
BENCHMARK(BM_PixelToTable)->Unit(benchmark::kNanosecond);

void BM_RenderBelowCamera(benchmark::State& state) {
  SimTable sim(sim_config());
  sim.reset(1);
  SimFrameSource camera(sim);
  for (auto _ : state) benchmark::DoNotOptimize(camera.next());
}
BENCHMARK(BM_RenderBelowCamera)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
