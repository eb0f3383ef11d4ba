#include "kicker/agents/calibration/latency_fit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <numbers>

#include <Eigen/Dense>

#include "kicker/agents/calibration/wall_fit.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {

// the distance from point p to the segment from the origin to q
double segment_distance(double px, double pz, double qx, double qz) {
  const double s = std::clamp((px * qx + pz * qz) / (qx * qx + qz * qz), 0.0, 1.0);
  return std::hypot(px - s * qx, pz - s * qz);
}

// the angle of a cubic Hermite between two samples at fraction u
double hermite(double u, double h, double a0, double v0, double a1, double v1) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a0 + (u3 - 2 * u2 + u) * h * v0 + (-2 * u3 + 3 * u2) * a1 + (u3 - u2) * h * v1;
}

}  // namespace

double kick_contact_angle(const TableConfig& t, double dx) {
  // in the plane of the swing the figure is the segment from the axis to the
  // foot centre thickened by the foot's radius (as env/actions' contact_angle);
  // swinging forward from behind, the first angle within a ball radius plus a foot radius
  const double px = dx, pz = t.ball.radius - t.rod.axis_height;  // the ball's centre from the axis
  const double reach = t.ball.radius + t.foot_radius(), l = t.foot_centre();
  for (double a = -0.5 * std::numbers::pi; a < 0.5 * std::numbers::pi; a += 1e-4)
    if (segment_distance(px, pz, l * std::sin(a), -l * std::cos(a)) <= reach) return a;
  return std::nan("");
}

std::vector<KickTiming> kick_timings(const Recording& rec, const TableConfig& table,
                                     const CalibrationConfig::Latency& c) {
  std::vector<KickTiming> out;
  const std::vector<BallFrame> track = camera_track(rec);
  const RodRole role = static_cast<RodRole>(c.rod);
  const double x_rod = rod_x(table, Team::Robot, role);
  const double gap = 1.5 * rec.period;
  const std::size_t rest = static_cast<std::size_t>(c.rest_frames), kick = static_cast<std::size_t>(c.kick_frames);
  for (std::size_t i = rest; i + kick < track.size(); ++i) {
    // consecutive frames: `rest` lying still, then `kick` moving
    bool consecutive = true;
    for (std::size_t j = i + 1 - rest; j <= i + kick; ++j) consecutive = consecutive && track[j].t - track[j - 1].t <= gap;
    if (!consecutive) continue;
    double px = 0, py = 0;
    for (std::size_t j = i + 1 - rest; j <= i; ++j) px += track[j].x, py += track[j].y;
    px /= static_cast<double>(rest);
    py /= static_cast<double>(rest);
    bool still = true;
    for (std::size_t j = i + 1 - rest; j <= i; ++j) still = still && std::hypot(track[j].x - px, track[j].y - py) <= c.rest_tolerance;
    const double dx = px - x_rod;
    if (!still || dx < c.box[0] || dx > c.box[1]) continue;
    if (std::hypot(track[i + 1].x - px, track[i + 1].y - py) <= 2 * c.rest_tolerance) continue;
    // the struck ball's straight track, run back to where it lay
    Eigen::MatrixXd a(kick, 2);
    Eigen::MatrixXd b(kick, 2);
    for (std::size_t j = 0; j < kick; ++j) {
      a.row(static_cast<Eigen::Index>(j)) << 1.0, track[i + 1 + j].t - track[i + 1].t;
      b.row(static_cast<Eigen::Index>(j)) << track[i + 1 + j].x - px, track[i + 1 + j].y - py;
    }
    const Eigen::MatrixXd line = a.colPivHouseholderQr().solve(b);
    const Eigen::Vector2d p0 = line.row(0).transpose(), v = line.row(1).transpose();
    const double speed = v.norm();
    if (speed < c.min_kick_speed) continue;
    KickTiming k;
    k.dx = dx;
    k.camera_start = track[i + 1].t - p0.dot(v / speed) / speed;
    // the leg at the ball: the rod's angle at each SYNC (the record's is
    // carried forward a period with its velocity), interpolated
    const double contact = kick_contact_angle(table, dx);
    if (std::isnan(contact)) continue;
    bool found = false;
    for (std::size_t r = 1; r < rec.cycles.size(); ++r) {
      const CycleRecord& r0 = rec.cycles[r - 1];
      const CycleRecord& r1 = rec.cycles[r];
      const double t0 = r0.time - rec.period, t1 = r1.time - rec.period;
      if (t1 < k.camera_start - c.max_latency) continue;
      if (t0 > k.camera_start) break;
      const double w0 = r0.rods[c.rod][3], w1 = r1.rods[c.rod][3];
      const double a0 = r0.rods[c.rod][1] - w0 * rec.period, a1 = r1.rods[c.rod][1] - w1 * rec.period;
      if (!(a1 > a0)) continue;
      // the contact angle in this turn of the rod
      const double target = contact + 2 * std::numbers::pi * std::floor((a1 - contact) / (2 * std::numbers::pi));
      if (!(a0 < target && target <= a1)) continue;
      double lo = 0, hi = 1;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (hermite(mid, t1 - t0, a0, w0, a1, w1) < target ? lo : hi) = mid;
      }
      const double t = t0 + 0.5 * (lo + hi) * (t1 - t0);
      if (t > k.camera_start) continue;
      k.encoder_contact = t;  // the latest crossing before the start
      found = true;
    }
    if (found) out.push_back(k);
    i += kick;
  }
  return out;
}

LatencyFit fit_latency(const std::vector<KickTiming>& kicks, double period, const CalibrationConfig::Latency& c) {
  LatencyFit fit;
  fit.kicks = static_cast<int>(kicks.size());
  if (fit.kicks < c.min_kicks) return fit;
  double mean = 0;
  for (const KickTiming& k : kicks) mean += k.camera_start - k.encoder_contact;
  mean /= fit.kicks;
  double ss = 0;
  for (const KickTiming& k : kicks) ss += std::pow(k.camera_start - k.encoder_contact - mean, 2);
  const double sem = std::sqrt(ss / (fit.kicks - 1) / fit.kicks);
  const std::string data = std::to_string(fit.kicks) + " kicks of a still ball";
  fit.seconds = {mean, sem, fit.kicks, data};
  fit.cycles = {std::round(mean / period), sem / period, fit.kicks, data};
  return fit;
}

}  // namespace kicker
