#include "kicker/agents/calibration/ball_fit.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <ceres/ceres.h>

#include "kicker/agents/calibration/wall_fit.h"

namespace kicker {

namespace {

// one frame of one window: p0 + v0 τ − ½ d û τ² against the camera's (x, y)
struct RollResidual {
  double tau, x, y;
  template <typename T>
  bool operator()(const T* p, const T* v, const T* d, T* r) const {
    const T speed = ceres::sqrt(v[0] * v[0] + v[1] * v[1] + T(1e-12));
    const T half = T(0.5) * d[0] * T(tau * tau) / speed;
    r[0] = p[0] + v[0] * T(tau) - half * v[0] - T(x);
    r[1] = p[1] + v[1] * T(tau) - half * v[1] - T(y);
    return true;
  }
};

double mid_time(const RollWindow& w) { return 0.5 * (w.front().t + w.back().t); }

// each window's own quadratic per axis (linear least squares): rms residual,
// start position and velocity at the middle
struct WindowFit {
  double rms;
  Eigen::Vector2d p, v;
};
WindowFit quadratic_fit(const RollWindow& w) {
  const double tm = mid_time(w);
  Eigen::MatrixXd a(w.size(), 3);
  Eigen::MatrixXd b(w.size(), 2);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double tau = w[i].t - tm;
    a.row(static_cast<Eigen::Index>(i)) << 1.0, tau, tau * tau;
    b.row(static_cast<Eigen::Index>(i)) << w[i].x, w[i].y;
  }
  const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(b);
  const double ss = (a * c - b).squaredNorm();
  WindowFit f;
  f.rms = std::sqrt(ss / std::max<double>(1.0, 2.0 * static_cast<double>(w.size()) - 6.0));
  f.p = c.row(0).transpose();
  f.v = c.row(1).transpose();
  return f;
}

}  // namespace

std::vector<RollWindow> free_roll_windows(const Recording& rec, const TableConfig& table,
                                          const CalibrationConfig::Ball& config) {
  const double x_max = 0.5 * table.field.length - config.end_margin;
  const double y_max = 0.5 * table.field.width - config.wall_margin;
  const double max_gap = config.max_gap_factor * rec.period;
  std::vector<RollWindow> out;
  RollWindow run;
  auto flush = [&] {
    // cut the run of good frames into whole windows
    const std::size_t n = static_cast<std::size_t>(config.window_frames);
    for (std::size_t s = 0; s + n <= run.size(); s += n) {
      RollWindow w(run.begin() + static_cast<std::ptrdiff_t>(s), run.begin() + static_cast<std::ptrdiff_t>(s + n));
      const double dt = w.back().t - w.front().t;
      const double speed = std::hypot(w.back().x - w.front().x, w.back().y - w.front().y) / dt;
      if (speed >= config.min_speed && speed <= config.max_speed) out.push_back(std::move(w));
    }
    run.clear();
  };
  for (const CycleRecord& c : rec.cycles) {
    const bool seen = !std::isnan(c.frame_time) && !std::isnan(c.ball[0]) && !std::isnan(c.ball[1]);
    if (!seen) continue;  // no new frame this cycle: the next one may continue the run
    const bool inside = std::abs(c.ball[0]) < x_max && std::abs(c.ball[1]) < y_max && figures_up(c, config.up_tolerance);
    if (!inside || (!run.empty() && c.frame_time - run.back().t > max_gap)) flush();
    if (inside && (run.empty() || c.frame_time > run.back().t)) run.push_back({c.frame_time, c.ball[0], c.ball[1]});
  }
  flush();
  return out;
}

BallFit fit_ball_rolls(const std::vector<RollWindow>& windows, const CalibrationConfig::Ball& config) {
  BallFit fit;
  fit.candidates = static_cast<int>(windows.size());
  if (windows.empty()) return fit;

  // contacts: a window its own quadratic does not explain as well as most
  std::vector<WindowFit> own;
  std::vector<double> rms;
  for (const RollWindow& w : windows) {
    own.push_back(quadratic_fit(w));
    rms.push_back(own.back().rms);
  }
  std::vector<double> sorted = rms;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double limit = config.residual_factor * sorted[sorted.size() / 2];

  // the joint problem: per window p, v; one shared deceleration
  ceres::Problem problem;
  std::vector<std::array<double, 4>> params;
  params.reserve(windows.size());
  double d = 0.1;
  int frames = 0;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    if (!(rms[k] <= limit)) continue;
    params.push_back({own[k].p.x(), own[k].p.y(), own[k].v.x(), own[k].v.y()});
    double* pv = params.back().data();
    const double tm = mid_time(windows[k]);
    for (const BallFrame& f : windows[k]) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RollResidual, 2, 2, 2, 1>(
                                   new RollResidual{f.t - tm, f.x, f.y}),
                               nullptr, pv, pv + 2, &d);
      ++frames;
    }
  }
  fit.windows = static_cast<int>(params.size());
  if (params.empty()) return fit;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = 100;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  // noise from the residuals; the deceleration's σ from the covariance
  const int dof = 2 * frames - 4 * fit.windows - 1;
  const double sigma2 = dof > 0 ? 2.0 * summary.final_cost / dof : 0.0;
  double var_d = 0;
  ceres::Covariance::Options cov_options;
  cov_options.num_threads = 1;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{&d, &d}};
  if (covariance.Compute(blocks, &problem)) covariance.GetCovarianceBlock(&d, &d, &var_d);
  const std::string data = std::to_string(fit.windows) + " free-roll windows (of " + std::to_string(fit.candidates) +
                           " candidates), " + std::to_string(frames) + " frames";
  fit.deceleration = {d, std::sqrt(std::max(0.0, var_d * sigma2)), frames, data};
  const double noise = std::sqrt(sigma2);
  fit.noise = {noise, dof > 0 ? noise / std::sqrt(2.0 * dof) : 0.0, frames, data};
  return fit;
}

}  // namespace kicker
