#include "kicker/agents/calibration/wall_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace kicker {

namespace {

// a parabola through frames, per axis: x(τ), y(τ) = c0 + c1 τ + c2 τ² with
// τ from the first frame; and its rms residual. A ball leaving a wall
// still spins towards it and slides, so its speed changes fast just after
// the impact: each side's speed is taken where its parabola meets the line
// at which the ball touches the wall
struct Parabola {
  double t0 = 0;
  double x[3] = {0, 0, 0}, y[3] = {0, 0, 0};
  double rms = 0;
  double vx(double t) const { return x[1] + 2 * x[2] * (t - t0); }
  double vy(double t) const { return y[1] + 2 * y[2] * (t - t0); }
  // the time nearest `near` at which y = level (`near` itself when it never is)
  double crossing(double level, double near) const {
    const double a = y[2], b = y[1], c = y[0] - level, tau = near - t0;
    if (std::abs(a) < 1e-12) return std::abs(b) > 1e-12 ? t0 - c / b : near;
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return near;
    const double r1 = (-b - std::sqrt(disc)) / (2 * a), r2 = (-b + std::sqrt(disc)) / (2 * a);
    return t0 + (std::abs(r1 - tau) < std::abs(r2 - tau) ? r1 : r2);
  }
};
Parabola parabola_fit(const std::vector<BallFrame>& f) {
  Eigen::MatrixXd a(f.size(), 3);
  Eigen::MatrixXd b(f.size(), 2);
  Parabola p;
  p.t0 = f.front().t;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double tau = f[i].t - p.t0;
    a.row(static_cast<Eigen::Index>(i)) << 1.0, tau, tau * tau;
    b.row(static_cast<Eigen::Index>(i)) << f[i].x, f[i].y;
  }
  const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(b);
  for (int k = 0; k < 3; ++k) {
    p.x[k] = c(k, 0);
    p.y[k] = c(k, 1);
  }
  p.rms = std::sqrt((a * c - b).squaredNorm() / std::max<double>(1.0, 2.0 * static_cast<double>(f.size()) - 6.0));
  return p;
}

}  // namespace

bool figures_up(const CycleRecord& r, double tolerance) {
  if (tolerance >= 0.5 * 3.141592653589793) return true;
  for (const auto& rod : r.rods)
    if (!(std::abs(std::cos(rod[1])) < std::sin(tolerance))) return false;
  return true;
}

std::vector<BallFrame> camera_track(const Recording& rec, double up_tolerance) {
  std::vector<BallFrame> out;
  for (const CycleRecord& c : rec.cycles) {
    if (std::isnan(c.frame_time) || std::isnan(c.ball[0]) || std::isnan(c.ball[1])) continue;
    if (!figures_up(c, up_tolerance)) continue;
    if (!out.empty() && c.frame_time <= out.back().t) continue;  // the same frame again
    out.push_back({c.frame_time, c.ball[0], c.ball[1]});
  }
  return out;
}

std::vector<Bounce> side_wall_bounces(const std::vector<BallFrame>& track, const TableConfig& table,
                                      const CalibrationConfig::Wall& config, double period) {
  const double contact = 0.5 * table.field.width - table.ball.radius;  // |y| of the ball touching a side wall
  const double clear = contact - config.impact_margin;
  const double x_max = 0.5 * table.field.length - config.end_margin;
  const double max_gap = config.max_gap_factor * period;
  const std::size_t n = static_cast<std::size_t>(config.frames);
  std::vector<Bounce> out;
  for (std::size_t i = 1; i + 1 < track.size(); ++i) {
    // the frame nearest a wall, between frames further from it
    const double ay = std::abs(track[i].y);
    if (ay < clear || ay < std::abs(track[i - 1].y) || ay < std::abs(track[i + 1].y)) continue;
    const double side = track[i].y > 0 ? 1.0 : -1.0;
    // `n` consecutive frames clear of the wall on each side
    auto gather = [&](int dir) {
      std::vector<BallFrame> f;
      std::size_t j = i;
      while (f.size() < n) {
        const std::size_t k = dir < 0 ? j - 1 : j + 1;
        if ((dir < 0 && j == 0) || k >= track.size() || std::abs(track[k].t - track[j].t) > max_gap) return std::vector<BallFrame>{};
        j = k;
        if (std::abs(track[j].x) > x_max) return std::vector<BallFrame>{};
        if (std::abs(track[j].y) < clear) f.push_back(track[j]);
        else if (!f.empty()) return std::vector<BallFrame>{};  // back at the wall: another bounce
      }
      if (dir < 0) std::reverse(f.begin(), f.end());
      return f;
    };
    const std::vector<BallFrame> before = gather(-1), after = gather(+1);
    if (before.size() != n || after.size() != n) continue;
    // each side's speed where it touches the wall (its parabola at the contact line)
    const Parabola in = parabola_fit(before), out_p = parabola_fit(after);
    const double t_in = in.crossing(side * contact, before.back().t), t_out = out_p.crossing(side * contact, after.front().t);
    Bounce b;
    b.t = track[i].t;
    b.normal_in = side * in.vy(t_in);
    b.normal_out = -side * out_p.vy(t_out);
    b.tangent = std::abs(in.vx(t_in));
    b.rms = std::max(in.rms, out_p.rms);
    // the ball touched the wall once, the two sides meeting at it (not a
    // ball picked up and rolled anew)
    if (b.normal_in < config.min_normal_speed || b.normal_out <= 0 || std::abs(t_out - t_in) > config.max_contact)
      continue;
    out.push_back(b);
  }
  return out;
}

WallFit fit_wall_bounces(const std::vector<Bounce>& bounces, const CalibrationConfig::Wall& config) {
  WallFit fit;
  fit.candidates = static_cast<int>(bounces.size());
  if (bounces.empty()) return fit;
  std::vector<double> rms;
  for (const Bounce& b : bounces) rms.push_back(b.rms);
  std::nth_element(rms.begin(), rms.begin() + static_cast<std::ptrdiff_t>(rms.size() / 2), rms.end());
  const double limit = config.residual_factor * rms[rms.size() / 2];
  std::vector<double> e;
  double vn = 0, vt = 0;
  for (const Bounce& b : bounces) {
    if (b.rms > limit) continue;
    e.push_back(b.normal_out / b.normal_in);
    fit.used.push_back(b);
    vn += b.normal_in;
    vt += b.tangent;
  }
  fit.bounces = static_cast<int>(e.size());
  if (fit.bounces < config.min_bounces || fit.bounces < 2) return fit;
  double mean = 0;
  for (double v : e) mean += v;
  mean /= static_cast<double>(e.size());
  double ss = 0;
  for (double v : e) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / static_cast<double>(e.size() - 1));
  fit.normal_speed = vn / fit.bounces;
  fit.tangent_speed = vt / fit.bounces;
  fit.restitution = {mean, sd / std::sqrt(static_cast<double>(e.size())), fit.bounces,
                     std::to_string(fit.bounces) + " side-wall bounces (of " + std::to_string(fit.candidates) +
                         " found), " + std::to_string(fit.bounces * 2 * config.frames) + " frames"};
  return fit;
}

}  // namespace kicker
