#include "kicker/agents/calibration/drive_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <ceres/ceres.h>

#include "kicker/hardware/drives/trajectory.h"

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

// the speed of the setpoint the drive master interpolated (csp) at each
// record: its trapezoid with the command's limits clipped to the configured
// ones and the target clipped to the travel (`travel` < 0: none), restarted
// at the encoder whenever the drives were not following
std::vector<double> setpoint_speeds(const Recording& rec, int rod, int k, double v_conf, double a_conf,
                                    double travel) {
  std::vector<double> out(rec.cycles.size(), 0.0);
  MotionState sp{};
  bool following = false;
  for (std::size_t i = 0; i < rec.cycles.size(); ++i) {
    const CycleRecord& r = rec.cycles[i];
    if (!(r.flags & CycleRecord::kPlaying)) {
      following = false;
      continue;
    }
    if (!following) sp = {r.rods[rod][k], 0.0};
    following = true;
    double goal = r.commands[rod][k];
    if (travel >= 0) goal = std::clamp(goal, -travel, travel);
    const double vmax = std::min(std::abs(r.commands[rod][k == 0 ? 2 : 4]), v_conf);
    const double amax = std::min(std::abs(r.commands[rod][k == 0 ? 3 : 5]), a_conf);
    sp = trapezoid_step(sp, goal, vmax, amax, rec.period);
    out[i] = std::abs(sp.velocity);
  }
  return out;
}

// the runs of cycles in which one axis was asked its all; `k` 0 slide, 1 hinge
std::vector<Run> full_runs(const Recording& rec, int rod, int k, double v_conf, double a_conf, double travel,
                           const CalibrationConfig::Axis& c) {
  // the encoder's velocity at record i is the rod's at the previous SYNC,
  // moved by the setpoints of cycles up to i − 2: those must not slow down
  // (a master braking to its target with the configured limits slows the
  // rod before the rod's own braking distance is reached)
  const std::vector<double> sp = setpoint_speeds(rec, rod, k, v_conf, a_conf, travel);
  const double slack = 1e-6 * v_conf;
  auto setpoint_pushing = [&](std::size_t i) {
    if (i < 3) return false;
    return sp[i - 1] >= sp[i - 2] - slack && sp[i - 2] >= sp[i - 3] - slack;
  };
  std::vector<Run> runs;
  Run run;
  auto flush = [&] {
    if (static_cast<int>(run.size()) >= c.min_cycles) runs.push_back(run);
    run.clear();
  };
  double start_distance = 0, run_target = 0;
  for (std::size_t i = 0; i < rec.cycles.size(); ++i) {
    const CycleRecord& r = rec.cycles[i];
    const double pos = r.rods[rod][k], vel = r.rods[rod][k + 2];
    const double target = r.commands[rod][k];
    const double speed_limit = r.commands[rod][k == 0 ? 2 : 4], accel_limit = r.commands[rod][k == 0 ? 3 : 5];
    const double to_go = target - pos;
    // still pushing: further from the target than the rod needs to brake
    const double brake = vel * vel / (2 * a_conf) + c.brake_margin;
    const bool asked_all = (r.flags & CycleRecord::kPlaying) && speed_limit >= v_conf && accel_limit >= a_conf;
    const bool towards = vel * to_go >= 0;
    const bool pushing = asked_all && towards && std::abs(to_go) > brake && setpoint_pushing(i);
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

// one Ceres problem over the runs: (a, v_max) shared, one offset per run;
// with `ramp_only` v_max is held out of reach (no cruise: a pure speed-up)
struct AxisSolution {
  bool have_cov = false;
  double var_a = 0, var_v = 0, sigma2 = 0;
  int n = 0;
};
AxisSolution solve_axis(const std::vector<Run>& runs, double& a, double& vmax, std::vector<double>& deltas,
                        double a_conf, double v_conf, double huber, bool ramp_only) {
  AxisSolution out;
  ceres::Problem problem;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const Sample& s : runs[i]) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SpeedUpResidual, 1, 1, 1, 1>(
                                   new SpeedUpResidual{s.t - runs[i].front().t, runs[i].front().speed, s.speed}),
                               new ceres::HuberLoss(huber), &a, &vmax, &deltas[i]);
      ++out.n;
    }
  }
  problem.SetParameterLowerBound(&a, 0, 1e-3 * a_conf);
  if (ramp_only) {
    vmax = 1e3 * v_conf;
    problem.SetParameterBlockConstant(&vmax);
  } else {
    problem.SetParameterLowerBound(&vmax, 0, 1e-3 * v_conf);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = 200;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const int dof = out.n - (ramp_only ? 1 : 2) - static_cast<int>(runs.size());
  out.sigma2 = dof > 0 ? 2.0 * summary.final_cost / dof : 0.0;
  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{&a, &a}};
  if (!ramp_only) blocks.push_back({&vmax, &vmax});
  out.have_cov = covariance.Compute(blocks, &problem);
  if (out.have_cov) {
    covariance.GetCovarianceBlock(&a, &a, &out.var_a);
    if (!ramp_only) covariance.GetCovarianceBlock(&vmax, &vmax, &out.var_v);
  }
  return out;
}

AxisLimitsFit fit_axis(const std::vector<Run>& runs, double v_conf, double a_conf, double huber, int min_cruise,
                       const char* what, const char* unit) {
  AxisLimitsFit f;
  f.runs = static_cast<int>(runs.size());
  if (runs.empty()) return f;
  double a = a_conf, vmax = v_conf;
  std::vector<double> deltas(runs.size(), 0.0);
  AxisSolution sol = solve_axis(runs, a, vmax, deltas, a_conf, v_conf, huber, false);
  // the top speed shows only in cycles at it: a cruise
  double peak = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const Sample& s : runs[i]) {
      peak = std::max(peak, s.speed);
      if (runs[i].front().speed + deltas[i] + a * (s.t - runs[i].front().t) > vmax) ++f.cruise;
    }
  }
  f.peak = peak;
  const bool cruised = f.cruise >= min_cruise;
  // without a cruise the speed-ups give the acceleration alone
  if (!cruised) sol = solve_axis(runs, a, vmax, deltas, a_conf, v_conf, huber, true);
  const double inf = std::numeric_limits<double>::infinity();
  const std::string data =
      std::to_string(runs.size()) + " " + what + " speed-ups, " + std::to_string(sol.n) + " cycles";
  f.accel = {a, sol.have_cov ? std::sqrt(sol.var_a * sol.sigma2) : inf, sol.n, data};
  if (cruised) {
    f.speed = {vmax, sol.have_cov ? std::sqrt(sol.var_v * sol.sigma2) : inf, sol.n, data};
  } else {
    char b[160];
    std::snprintf(b, sizeof b, "no cruise (%d cycles at the fitted corner): the drive reached %.3g %s, a lower bound",
                  f.cruise, peak, unit);
    f.speed = {0, inf, 0, b};
  }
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
      std::vector<Run> r = full_runs(rec, rod, 0, rt.slide_speed, rt.slide_accel, rt.travel, config.slide);
      runs.insert(runs.end(), r.begin(), r.end());
      r = full_runs(rec, rod, 1, table.rotary.speed, table.rotary.accel, -1.0, config.hinge);
      hinge_runs.insert(hinge_runs.end(), r.begin(), r.end());
    }
    fit.slide[static_cast<std::size_t>(rod)] =
        fit_axis(runs, rt.slide_speed, rt.slide_accel, config.slide.loss_scale, config.slide.min_cruise_cycles,
                 "slide", "m/s");
  }
  fit.hinge = fit_axis(hinge_runs, table.rotary.speed, table.rotary.accel, config.hinge.loss_scale,
                       config.hinge.min_cruise_cycles, "hinge", "rad/s");
  return fit;
}

}  // namespace kicker
