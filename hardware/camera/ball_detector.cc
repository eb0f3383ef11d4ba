#include "kicker/hardware/camera/ball_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace kicker {

BallDetector::BallDetector(const DetectorConfig& config)
    : config_(config), background_(config.channel, config.background.mode, config.background.frames) {}

namespace {

// the area of the disc with the same second moments: 4π √det(C) (a uniform
// disc of radius R gives πR²); a pixel is a unit square (+1/12 per axis)
double disc_area(double cxx, double cyy, double cxy) {
  cxx += 1.0 / 12, cyy += 1.0 / 12;
  return 4 * CV_PI * std::sqrt(std::max(0.0, cxx * cyy - cxy * cxy));
}

// moments of one component inside its bounding box: binary (shape) and
// weighted by the difference image (position, size)
BallCandidate measure(const cv::Mat& labels, const cv::Mat& diff, int label, const cv::Rect& box) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  double w = 0, wx = 0, wy = 0, wxx = 0, wyy = 0, wxy = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const int* l = labels.ptr<int>(y);
    const std::uint8_t* d = diff.ptr<std::uint8_t>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      if (l[x] != label) continue;
      const double dx = x - box.x, dy = y - box.y;  // local, for precision
      n += 1;
      sx += dx, sy += dy;
      sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
      const double v = d[x];
      w += v, wx += v * dx, wy += v * dy;
      wxx += v * dx * dx, wyy += v * dy * dy, wxy += v * dx * dy;
    }
  }
  BallCandidate c;
  c.area = n;
  c.mean_contrast = w / n;
  const double mx = wx / w, my = wy / w;
  c.pixel = {box.x + mx, box.y + my};
  c.disc_area = disc_area(wxx / w - mx * mx, wyy / w - my * my, wxy / w - mx * my);
  // shape from the binary blob
  const double bx = sx / n, by = sy / n;
  const double cxx = sxx / n - bx * bx + 1.0 / 12, cyy = syy / n - by * by + 1.0 / 12, cxy = sxy / n - bx * by;
  const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double l1 = tr / 2 + disc, l2 = std::max(1e-12, tr / 2 - disc);
  c.aspect = std::sqrt(l1 / l2);
  c.fill = n / (4 * CV_PI * std::sqrt(l1 * l2));
  return c;
}

}  // namespace

std::optional<BallDetection> BallDetector::detect(const cv::Mat& frame) {
  if (!background_.ready()) throw std::logic_error("BallDetector: the background is not learned yet");
  cv::Mat c = detector_channel(frame, config_.channel);
  const cv::Mat& bg = background_.image();
  if (c.size() != bg.size()) throw std::invalid_argument("BallDetector: frame size differs from the background's");

  // brighter than the background (saturating subtraction), smoothed
  cv::subtract(c, bg, diff_);
  if (config_.blur > 0) cv::GaussianBlur(diff_, diff_, cv::Size(config_.blur, config_.blur), 0);
  cv::threshold(diff_, mask_, config_.threshold, 255, cv::THRESH_BINARY);
  if (config_.close > 0)
    cv::morphologyEx(mask_, mask_, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(config_.close, config_.close)));
  const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);

  candidates_.clear();
  const DetectorConfig& k = config_;
  for (int i = 1; i < n; ++i) {
    const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
    cv::Rect box(stats_.at<int>(i, cv::CC_STAT_LEFT), stats_.at<int>(i, cv::CC_STAT_TOP),
                 stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
    // specks far below the ball's size are noise, not candidates worth listing
    if (area < k.min_area / 4) continue;
    BallCandidate cand;
    if (area <= 4 * k.max_area) {
      cand = measure(labels_, diff_, i, box);
    } else {
      cand.area = cand.disc_area = area;  // too large to be the ball: not measured
      cand.pixel = {centroids_.at<double>(i, 0), centroids_.at<double>(i, 1)};
    }
    cand.touches_border = box.x == 0 || box.y == 0 || box.x + box.width == c.cols || box.y + box.height == c.rows;
    cand.accepted = cand.disc_area >= k.min_area && cand.disc_area <= k.max_area && cand.aspect <= k.max_aspect &&
                    cand.fill >= k.min_fill && !(k.reject_border && cand.touches_border);
    if (cand.accepted) {
      const double contrast = std::min(1.0, cand.mean_contrast / k.contrast_full);
      const double size = std::min(cand.disc_area, k.expected_area) / std::max(cand.disc_area, k.expected_area);
      const double shape = std::min(1.0, cand.fill) / cand.aspect;
      cand.confidence = contrast * size * shape;
    }
    candidates_.push_back(cand);
  }

  const BallCandidate* best = nullptr;
  int accepted = 0;
  for (const BallCandidate& cand : candidates_) {
    if (!cand.accepted || cand.confidence < k.min_confidence) continue;
    ++accepted;
    if (!best || cand.confidence > best->confidence) best = &cand;
  }
  if (!best) return std::nullopt;
  return BallDetection{best->pixel, best->confidence, best->disc_area, accepted};
}

}  // namespace kicker
