#include "kicker/agents/calibration/wall_reference.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include <ceres/ceres.h>

#include "kicker/agents/calibration/figures_up.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/atomic_file.h"

namespace kicker {

SimConfig with_wall_damping(SimConfig c, double damping_ratio) {
  c.table.contacts.ball_wall.solref[1] = damping_ratio;
  c.model_file = generated_model_file(c.table);  // as SimConfig::load does for an overlaid table
  return c;
}

double simulated_wall_restitution(SimTable& sim, const CalibrationConfig& calibration, double normal_speed,
                                  double tangent_speed) {
  const TableConfig& t = sim.table();
  const double period = sim.config().control_period;
  const double r = t.ball.radius;
  const int cycles = static_cast<int>(std::lround(calibration.wall_reference.seconds / period));
  const int phases = calibration.wall_reference.phases;
  // rolling without slipping towards the +y wall: v = ω × r ẑ
  const Vec3 v{tangent_speed, normal_speed, 0};
  double sum = 0;
  int clean = 0;
  for (int k = 0; k < phases; ++k) {
    // the start moved by k/phases of a frame's travel, so the frames meet the wall at another phase
    const double y0 = 0.5 * t.field.width - r - calibration.wall_reference.y0 -
                      static_cast<double>(k) / phases * normal_speed * period;
    const RodCommands up = lift_figures(sim);
    sim.place_ball({0.0, y0, r}, v, {-v.y / r, v.x / r, 0});
    std::vector<BallFrame> track;
    for (int c = 0; c < cycles; ++c) {
      sim.write(up);
      const BallState b = sim.ball();
      track.push_back({sim.time(), b.position.x, b.position.y});
    }
    const std::vector<Bounce> b = side_wall_bounces(track, t, calibration.wall, period);
    if (b.empty()) continue;
    sum += b.front().normal_out / b.front().normal_in;
    ++clean;
  }
  return clean ? sum / clean : std::numeric_limits<double>::quiet_NaN();
}

double simulated_wall_restitution(const SimConfig& config, const CalibrationConfig& calibration, double normal_speed,
                                  double tangent_speed) {
  SimTable sim(config);
  return simulated_wall_restitution(sim, calibration, normal_speed, tangent_speed);
}

namespace {
// (simulated − measured mean restitution) / its σ, as a function of the damping ratio
struct RestitutionResidual {
  const SimConfig& config;
  const CalibrationConfig& calibration;
  const std::vector<Bounce>& bounces;
  double measured, sigma;
  bool operator()(const double* zeta, double* residual) const {
    SimTable sim(with_wall_damping(config, zeta[0]));  // one table for every bounce: each is played from a reset
    double sum = 0;
    for (const Bounce& b : bounces) {
      const double e = simulated_wall_restitution(sim, calibration, b.normal_in, b.tangent);
      if (!std::isfinite(e)) return false;
      sum += e;
    }
    residual[0] = (sum / static_cast<double>(bounces.size()) - measured) / sigma;
    return true;
  }
};
}  // namespace

Estimate wall_damping_ratio(const SimConfig& config, const CalibrationConfig& calibration, const WallFit& fit) {
  if (!fit.restitution.ok() || !(fit.restitution.sigma > 0)) return {};
  double zeta = config.table.contacts.ball_wall.solref[1];
  // the bounces simulated: at most wall_reference.bounces, evenly spread
  std::vector<Bounce> chosen;
  const std::size_t n = fit.used.size(), m = std::min<std::size_t>(n, static_cast<std::size_t>(calibration.wall_reference.bounces));
  double measured = 0;
  SimTable start(config);
  for (std::size_t k = 0; k < m; ++k) {
    // one the simulated table can repeat (a clean bounce at the start's damping ratio)
    const Bounce& b = fit.used[k * n / m];
    if (!std::isfinite(simulated_wall_restitution(start, calibration, b.normal_in, b.tangent))) continue;
    chosen.push_back(b);
    measured += b.normal_out / b.normal_in;
  }
  if (chosen.size() < 2) return {};
  measured /= static_cast<double>(chosen.size());
  // the chosen bounces' mean and its σ
  double ss = 0;
  for (const Bounce& b : chosen) ss += std::pow(b.normal_out / b.normal_in - measured, 2);
  const double sigma = std::sqrt(ss / static_cast<double>(chosen.size() - 1) / static_cast<double>(chosen.size()));
  if (!(sigma > 0)) return {};
  ceres::NumericDiffOptions diff;
  diff.relative_step_size = calibration.wall_reference.step;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::NumericDiffCostFunction<RestitutionResidual, ceres::CENTRAL, 1, 1>(
                               new RestitutionResidual{config, calibration, chosen, measured, sigma},
                               ceres::TAKE_OWNERSHIP, 1, diff),
                           nullptr, &zeta);
  problem.SetParameterLowerBound(&zeta, 0, 0.01);
  problem.SetParameterUpperBound(&zeta, 0, 2.0);
  ceres::Solver::Options options;
  options.max_num_iterations = 20;
  options.num_threads = 1;
  options.function_tolerance = 1e-4;
  options.logging_type = ceres::SILENT;  // no progress lines
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  // σ: the residual is in units of the restitution's σ, so the covariance is σ²
  double var = 0;
  ceres::Covariance::Options cov_options;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{&zeta, &zeta}};
  const bool ok = summary.IsSolutionUsable() && covariance.Compute(blocks, &problem) &&
                  covariance.GetCovarianceBlock(&zeta, &zeta, &var);
  if (!ok) return {};
  return {zeta, std::sqrt(var), static_cast<int>(chosen.size()),
          fit.restitution.data + "; " + std::to_string(chosen.size()) + " of them simulated"};
}

}  // namespace kicker
