#include "kicker/hardware/camera/calibration.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {

std::vector<cv::Point2d> undistort(const std::vector<cv::Point2d>& pixels, const IntrinsicsConfig& in) {
  if (!in.enabled || pixels.empty()) return pixels;
  const auto& k = in.camera_matrix;
  cv::Matx33d K(k[0], 0, k[2], 0, k[1], k[3], 0, 0, 1);
  cv::Mat dist(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = in.distortion[static_cast<std::size_t>(i)];
  std::vector<cv::Point2d> out;
  // P = K: the result stays in pixels of the ideal camera
  cv::undistortPoints(pixels, out, K, dist, cv::noArray(), K);
  return out;
}

Vec2 apply(const cv::Matx33d& h, const cv::Point2d& p) {
  cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

// smallest over largest spread of a point set (0 when collinear)
double spread_ratio(const std::vector<cv::Point2d>& pts) {
  cv::Point2d m(0, 0);
  for (const auto& p : pts) m += p;
  m *= 1.0 / static_cast<double>(pts.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : pts) {
    cv::Point2d d = p - m;
    sxx += d.x * d.x, syy += d.y * d.y, sxy += d.x * d.y;
  }
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double l1 = tr / 2 + disc, l2 = std::max(0.0, tr / 2 - disc);
  return l1 > 0 ? std::sqrt(l2 / l1) : 0;
}

// at least four marks of which no three lie on one line is what a
// homography needs; this checks for four in general position
bool has_four_in_general_position(const std::vector<cv::Point2d>& pts, double tol) {
  auto area = [](cv::Point2d a, cv::Point2d b, cv::Point2d c) {
    return std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
  };
  const std::size_t n = pts.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        if (area(pts[a], pts[b], pts[c]) <= tol) continue;
        for (std::size_t d = c + 1; d < n; ++d)
          if (area(pts[a], pts[b], pts[d]) > tol && area(pts[a], pts[c], pts[d]) > tol &&
              area(pts[b], pts[c], pts[d]) > tol)
            return true;
      }
  return false;
}

}  // namespace

Vec2 Calibration::to_table(const cv::Point2d& pixel) const {
  return apply(homography, undistort({pixel}, intrinsics)[0]);
}

std::vector<Vec2> Calibration::to_table(const std::vector<cv::Point2d>& pixels) const {
  std::vector<Vec2> out;
  for (const cv::Point2d& p : undistort(pixels, intrinsics)) out.push_back(apply(homography, p));
  return out;
}

cv::Point2d Calibration::to_undistorted_pixel(const Vec2& table) const {
  cv::Vec3d q = homography.inv() * cv::Vec3d(table.x, table.y, 1);
  return {q[0] / q[2], q[1] / q[2]};
}

Calibration compute_calibration(const std::vector<MarkObservation>& marks, const IntrinsicsConfig& intrinsics,
                                int width, int height, double max_rms) {
  if (marks.size() < 4)
    throw CalibrationError("calibration: " + std::to_string(marks.size()) +
                           " marks seen; a homography needs at least 4");
  std::vector<cv::Point2d> pixels, table;
  for (const MarkObservation& m : marks) {
    pixels.push_back(m.pixel);
    table.push_back({m.table.x, m.table.y});
  }
  for (std::size_t i = 0; i < marks.size(); ++i)
    for (std::size_t j = i + 1; j < marks.size(); ++j) {
      if (cv::norm(table[i] - table[j]) < 1e-6)
        throw CalibrationError("calibration: marks " + marks[i].name + " and " + marks[j].name +
                               " are at the same table position");
      if (cv::norm(pixels[i] - pixels[j]) < 0.5)
        throw CalibrationError("calibration: marks " + marks[i].name + " and " + marks[j].name +
                               " were seen at the same pixel");
    }
  // collinear marks (in the table or in the image) leave the homography
  // undetermined: 1 mm² and 1 px² triangles are the tolerances
  if (!has_four_in_general_position(table, 1e-6) || spread_ratio(table) < 1e-3)
    throw CalibrationError("calibration: the marks are degenerate (collinear on the table): "
                           "at least 4 marks with no 3 on one line are needed");
  std::vector<cv::Point2d> ideal = undistort(pixels, intrinsics);
  if (!has_four_in_general_position(ideal, 1.0) || spread_ratio(ideal) < 1e-3)
    throw CalibrationError("calibration: the marks are degenerate (collinear in the image): "
                           "at least 4 marks with no 3 on one line are needed");

  cv::Mat h = cv::findHomography(ideal, table, 0);
  if (h.empty() || !cv::checkRange(h) || std::abs(cv::determinant(h)) < 1e-18)
    throw CalibrationError("calibration: cv::findHomography found no homography for these marks");

  Calibration c;
  c.homography = cv::Matx33d(h);
  c.intrinsics = intrinsics;
  c.width = width;
  c.height = height;
  c.marks = marks;
  double sum = 0;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    Vec2 p = apply(c.homography, ideal[i]);
    double e = std::hypot(p.x - table[i].x, p.y - table[i].y);
    sum += e * e;
    c.max_error = std::max(c.max_error, e);
  }
  c.rms = std::sqrt(sum / static_cast<double>(marks.size()));
  if (c.rms > max_rms) {
    std::ostringstream s;
    s << "calibration: residual " << c.rms * 1000 << " mm rms exceeds the accepted " << max_rms * 1000
      << " mm (a mark seen in the wrong place?)";
    throw CalibrationError(s.str());
  }
  return c;
}

void Calibration::save(const std::filesystem::path& file) const {
  nlohmann::ordered_json j;
  j["_comment"] = "camera-to-table calibration written by kicker calibrate: undistorted pixel -> table (m)";
  j["width"] = width;
  j["height"] = height;
  std::vector<double> h;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) h.push_back(homography(r, k));
  j["homography"] = h;
  j["intrinsics"] = {{"enabled", intrinsics.enabled},
                     {"camera_matrix", intrinsics.camera_matrix},
                     {"distortion", intrinsics.distortion}};
  j["rms"] = rms;
  j["max_error"] = max_error;
  nlohmann::ordered_json m = nlohmann::ordered_json::object();
  // keyed 1, 2, ... in order; the mark's own name inside
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const MarkObservation& o = marks[i];
    m[std::to_string(i + 1)] = {
        {"name", o.name}, {"table", {o.table.x, o.table.y}}, {"pixel", {o.pixel.x, o.pixel.y}}};
  }
  j["marks"] = m;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  write_file_atomic(file, j.dump(2) + "\n");
}

Calibration Calibration::load(const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::load(file);
  JsonConfig::Node root = doc.root();
  Calibration c;
  c.width = root.integer("width", 1, 100000);
  c.height = root.integer("height", 1, 100000);
  auto h = root.numbers<9>("homography", -1e12, 1e12);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.homography(r, k) = h[static_cast<std::size_t>(3 * r + k)];
  if (std::abs(cv::determinant(c.homography)) < 1e-18) root.fail("homography", "is singular");
  JsonConfig::Node in = root.at("intrinsics");
  c.intrinsics.enabled = in.boolean("enabled");
  c.intrinsics.camera_matrix = in.numbers<4>("camera_matrix", -1e6, 1e6);
  c.intrinsics.distortion = in.numbers<5>("distortion", -100, 100);
  if (c.intrinsics.enabled && !(c.intrinsics.camera_matrix[0] > 0 && c.intrinsics.camera_matrix[1] > 0))
    in.fail("camera_matrix", "focal lengths fx, fy must be positive");
  c.rms = root.number("rms", 0, 1);
  c.max_error = root.number("max_error", 0, 1);
  JsonConfig::Node marks = root.at("marks");
  for (int i = 1; marks.has(std::to_string(i)); ++i) {
    JsonConfig::Node m = marks.at(std::to_string(i));
    auto t = m.numbers<2>("table", -10, 10);
    auto p = m.numbers<2>("pixel", -1e5, 1e5);
    c.marks.push_back({m.string("name"), {t[0], t[1]}, {p[0], p[1]}});
  }
  if (c.marks.size() < 4) marks.fail("", "at least 4 marks are needed, found " + std::to_string(c.marks.size()));
  // the homography must still map the marks where they are (a damaged or
  // hand-edited file does not)
  for (std::size_t i = 0; i < c.marks.size(); ++i) {
    Vec2 p = c.to_table(c.marks[i].pixel);
    double e = std::hypot(p.x - c.marks[i].table.x, p.y - c.marks[i].table.y);
    if (!(e <= c.max_error + 1e-4)) {
      std::ostringstream s;
      s << "mark " << c.marks[i].name << " maps " << e * 1000 << " mm from its table position, more than max_error";
      marks.fail(std::to_string(i + 1), s.str());
    }
  }
  doc.finish();
  return c;
}

}  // namespace kicker
