#include "kicker/agents/calibration/drive_fit.h"

#include <cmath>
#include <memory>
#include <vector>

#include <ceres/ceres.h>

namespace kicker {

namespace {

struct Sample {
  double t, speed;  // s, |v|
};
using Run = std::vector<Sample>;

// |v| = min(v0 + δ + a (t − t0), v_max)
struct SpeedUpResidual {
  double dt, v0, speed;
  template <typename T>
  bool operator()(const T* a, const T* vmax, const T* delta, T* r) const {
    const T ramp = T(v0) + delta[0] + a[0] * T(dt);
    r[0] = (ramp < vmax[0] ? ramp : vmax[0]) - T(speed);
    return true;
  }
};

// the runs of cycles in which one axis was asked its all; `k` 0 slide, 1 hinge
std::vector<Run> full_runs(const Recording& rec, int rod, int k, double v_conf, double a_conf,
                           const CalibrationConfig::Axis& c) {
  std::vector<Run> runs;
  Run run;
  auto flush = [&] {
    if (static_cast<int>(run.size()) >= c.min_cycles) runs.push_back(run);
    run.clear();
  };
  double start_distance = 0, run_target = 0;
  for (const CycleRecord& r : rec.cycles) {
    const double pos = r.rods[rod][k], vel = r.rods[rod][k + 2];
    const double target = r.commands[rod][k];
    const double speed_limit = r.commands[rod][k == 0 ? 2 : 4], accel_limit = r.commands[rod][k == 0 ? 3 : 5];
    const double to_go = target - pos;
    // still pushing: further from the target than the rod needs to brake
    const double brake = vel * vel / (2 * a_conf) + c.brake_margin;
    const bool asked_all = (r.flags & CycleRecord::kPlaying) && speed_limit >= v_conf && accel_limit >= a_conf;
    const bool towards = vel * to_go >= 0;
    const bool pushing = asked_all && towards && std::abs(to_go) > brake;
    // a target that moves (a Block following the ball) leads the rod at its
    // own speed, not the drive's: the run ends when the target moves
    if (!pushing || (!run.empty() && std::abs(target - run_target) > c.target_tolerance)) {
      flush();
      if (!pushing) continue;
    }
    if (run.empty()) {
      start_distance = std::abs(to_go);
      run_target = target;
    }
    if (start_distance < c.min_distance) continue;
    run.push_back({r.time, std::abs(vel)});
  }
  flush();
  return runs;
}

AxisLimitsFit fit_axis(const std::vector<Run>& runs, double v_conf, double a_conf, double huber, const char* what) {
  AxisLimitsFit f;
  f.runs = static_cast<int>(runs.size());
  if (runs.empty()) return f;
  double a = a_conf, vmax = v_conf;
  std::vector<double> deltas(runs.size(), 0.0);
  ceres::Problem problem;
  int n = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const Sample& s : runs[i]) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SpeedUpResidual, 1, 1, 1, 1>(
                                   new SpeedUpResidual{s.t - runs[i].front().t, runs[i].front().speed, s.speed}),
                               new ceres::HuberLoss(huber), &a, &vmax, &deltas[i]);
      ++n;
    }
  }
  problem.SetParameterLowerBound(&a, 0, 1e-3 * a_conf);
  problem.SetParameterLowerBound(&vmax, 0, 1e-3 * v_conf);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = 200;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const int dof = n - 2 - static_cast<int>(runs.size());
  const double sigma2 = dof > 0 ? 2.0 * summary.final_cost / dof : 0.0;
  double var_a = 0, var_v = 0;
  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{&a, &a}, {&vmax, &vmax}};
  const bool have_cov = covariance.Compute(blocks, &problem);
  if (have_cov) {
    covariance.GetCovarianceBlock(&a, &a, &var_a);
    covariance.GetCovarianceBlock(&vmax, &vmax, &var_v);
  }
  const double inf = std::numeric_limits<double>::infinity();
  const std::string data = std::to_string(runs.size()) + " " + what + " speed-ups, " + std::to_string(n) + " cycles";
  f.accel = {a, have_cov ? std::sqrt(var_a * sigma2) : inf, n, data};
  f.speed = {vmax, have_cov ? std::sqrt(var_v * sigma2) : inf, n, data};
  return f;
}

}  // namespace

DriveFit fit_drives(const std::vector<Recording>& recs, const TableConfig& table, const CalibrationConfig& config) {
  DriveFit fit;
  std::vector<Run> hinge_runs;
  for (int rod = 0; rod < kRodsPerTeam; ++rod) {
    const RodTypeConfig& rt = table.rods[static_cast<std::size_t>(rod)];
    std::vector<Run> runs;
    for (const Recording& rec : recs) {
      std::vector<Run> r = full_runs(rec, rod, 0, rt.slide_speed, rt.slide_accel, config.slide);
      runs.insert(runs.end(), r.begin(), r.end());
      r = full_runs(rec, rod, 1, table.rotary.speed, table.rotary.accel, config.hinge);
      hinge_runs.insert(hinge_runs.end(), r.begin(), r.end());
    }
    fit.slide[static_cast<std::size_t>(rod)] =
        fit_axis(runs, rt.slide_speed, rt.slide_accel, config.slide.loss_scale, "slide");
  }
  fit.hinge = fit_axis(hinge_runs, table.rotary.speed, table.rotary.accel, config.hinge.loss_scale, "hinge");
  return fit;
}

}  // namespace kicker
