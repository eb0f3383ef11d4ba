// The detection experiment on the simulated table (SPEC §9): the
// ball is put at random known positions on the field, with the rods at
// random slides and angles, the under-table camera is rendered (with
// seeded Gaussian pixel noise), the ball is detected and mapped through the
// homography calibrated on the same table, and compared with MuJoCo's true
// ball position. A tenth of the frames have no ball on the table.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "camera_test_util.h"
#include "kicker/hardware/camera/ball_detector.h"
#include "kicker/hardware/camera/calibrate.h"
#include "kicker/hardware/camera/pixel_noise.h"
#include "kicker/hardware/camera/sim_frame_source.h"

namespace kicker::test {

struct SimDetectionStats {
  int frames_with_ball = 0, frames_without_ball = 0;
  int misses = 0;            // ball on the field, nothing detected
  int false_detections = 0;  // a detection with no ball, or farther than `wrong_distance` from it
  std::vector<double> errors;  // m, of the correct detections
  double confidence_sum = 0, area_sum = 0;  // of the correct detections
  double calibration_rms = 0;  // m
  std::vector<Vec2> missed, wrong;  // true ball positions of the misses and of the far-off detections

  double quantile(double q) const {
    if (errors.empty()) return NAN;
    std::vector<double> e = errors;
    std::sort(e.begin(), e.end());
    return e[static_cast<std::size_t>(q * static_cast<double>(e.size() - 1))];
  }
  double mean_confidence() const { return confidence_sum / static_cast<double>(std::max<std::size_t>(1, errors.size())); }
  double mean_area() const { return area_sum / static_cast<double>(std::max<std::size_t>(1, errors.size())); }
  double misses_per_1000() const { return 1000.0 * misses / std::max(1, frames_with_ball); }
  double false_per_1000() const { return 1000.0 * false_detections / std::max(1, frames_with_ball + frames_without_ball); }
};

inline SimConfig sim_detection_config() {
  SimConfig c = SimConfig::load(KICKER_SOURCE_DIR "/configs/sim.json");
  c.camera.noise_sigma = 0;
  c.camera.drop_probability = 0;
  return c;
}

// KICKER_CAMERA_DEBUG=DIR: frames whose detection was wrong are written
// there as PNGs, their candidates printed
inline void debug_frame(const cv::Mat& f, const BallDetector& detector, int k, bool ball, const Vec3& truth,
                        const std::optional<BallDetection>& d, const Calibration& cal) {
  const char* dir = std::getenv("KICKER_CAMERA_DEBUG");
  if (!dir) return;
  bool wrong = ball ? !d || std::hypot(cal.to_table(d->pixel).x - truth.x, cal.to_table(d->pixel).y - truth.y) > 0.004
                    : d.has_value();
  if (!wrong) return;
  cv::Point2d tp = cal.to_undistorted_pixel({truth.x, truth.y});
  std::printf("frame %d ball %d truth (%.3f, %.3f) px (%.1f, %.1f)\n", k, ball, truth.x, truth.y, tp.x, tp.y);
  for (const BallCandidate& c : detector.candidates())
    std::printf("  cand (%.1f, %.1f) area %.0f disc %.0f aspect %.2f fill %.2f contrast %.0f border %d acc %d conf %.2f\n",
                c.pixel.x, c.pixel.y, c.area, c.disc_area, c.aspect, c.fill, c.mean_contrast, c.touches_border, c.accepted,
                c.confidence);
  cv::imwrite(std::string(dir) + "/frame" + std::to_string(k) + ".png", f);
}

// `detector`: the detector of play (default: camera.json's; the calibration
// always uses camera.json's)
inline SimDetectionStats run_sim_detection(int frames, std::uint64_t seed, double pixel_noise,
                                           double wrong_distance = 0.02, const DetectorConfig* detector_config = nullptr) {
  const CameraConfig config = project_camera_config();
  SimTable sim(sim_detection_config());
  sim.reset(seed);
  const TableConfig& t = sim.table();
  cv::RNG noise_rng(seed);
  std::mt19937_64 rng(seed);

  // calibrate on the simulated table, as on the real one
  std::vector<cv::Mat> run = render_calibration_frames(sim, config, config.detector.background.frames);
  for (cv::Mat& f : run) add_pixel_noise(f, pixel_noise, noise_rng);
  if (const char* dir = std::getenv("KICKER_CAMERA_DEBUG"))
    for (std::size_t i = 0; i < run.size(); ++i) cv::imwrite(std::string(dir) + "/cal" + std::to_string(i) + ".png", run[i]);
  MatSource calibration_frames(run);
  Calibration cal = calibrate_from_frames(calibration_frames, config);
  SimDetectionStats s;
  s.calibration_rms = cal.rms;

  // the background of play: rods centred and vertical, no ball
  SimFrameSource camera(sim);
  BallDetector detector(detector_config ? *detector_config : config.detector);
  for (int i = 0; i < kRodsPerTeam; ++i) {
    sim.place_rod(Team::Robot, static_cast<RodRole>(i), 0, 0);
    sim.place_rod(Team::Opponent, static_cast<RodRole>(i), 0, 0);
  }
  sim.place_ball({0, 0, 10.0});
  while (!detector.background().ready()) {
    cv::Mat f = camera.next()->image;
    add_pixel_noise(f, pixel_noise, noise_rng);
    detector.background().learn(f);
  }

  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> p01(0, 1);
  const double hx = t.field.length / 2 - t.ball.radius, hy = t.field.width / 2 - t.ball.radius;
  for (int k = 0; k < frames; ++k) {
    // rods anywhere in their travel, turned up to ±60°
    for (int team = 0; team < 2; ++team)
      for (int i = 0; i < kRodsPerTeam; ++i) {
        const RodRole role = static_cast<RodRole>(i);
        // the angle drawn first, then the slide (a call's arguments have no
        // order: GCC's right-to-left one, which these frames always had)
        const double angle = u(rng) * std::numbers::pi / 3;
        const double slide = u(rng) * t.rod_type(role).travel;
        sim.place_rod(static_cast<Team>(team), role, slide, angle);
      }
    const bool ball = p01(rng) >= 0.1;
    Vec3 truth{u(rng) * hx, u(rng) * hy, t.ball.radius};
    sim.place_ball(ball ? truth : Vec3{0, 0, 10.0});
    truth = sim.ball().position;
    cv::Mat f = camera.next()->image;
    add_pixel_noise(f, pixel_noise, noise_rng);
    std::optional<BallDetection> d = detector.detect(f);
    debug_frame(f, detector, k, ball, truth, d, cal);
    if (!ball) {
      ++s.frames_without_ball;
      if (d) ++s.false_detections;
      continue;
    }
    ++s.frames_with_ball;
    if (!d) {
      ++s.misses;
      s.missed.push_back({truth.x, truth.y});
      continue;
    }
    Vec2 p = cal.to_table(d->pixel);
    double e = std::hypot(p.x - truth.x, p.y - truth.y);
    if (e > wrong_distance) {
      ++s.false_detections;
      s.wrong.push_back({truth.x, truth.y});
    }
    else {
      s.errors.push_back(e);
      s.confidence_sum += d->confidence;
      s.area_sum += d->area;
    }
  }
  return s;
}

}  // namespace kicker::test
