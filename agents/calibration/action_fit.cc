#include "kicker/agents/calibration/action_fit.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "kicker/env/games/game_table.h"
#include "kicker/env/world/config_error.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace fs = std::filesystem;

namespace {

RecordedGame parse_game(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file.string() + ": not JSON (" + e.what() + ")");
  }
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw ConfigError(file.string() + ": key '" + key + "': missing (not an action game's JSON, kicker game --json)");
    return j[key];
  };
  RecordedGame g;
  g.file = file.string();
  const std::string name = need("game").get<std::string>();
  const std::optional<GameKind> kind = game_from_name(name);
  if (!kind) throw ConfigError(file.string() + ": key 'game': unknown game '" + name + "'");
  g.kind = *kind;
  const std::string rod = need("rod").get<std::string>();
  bool found = false;
  for (int r = 0; r < kRodsPerTeam; ++r)
    if (rod == rod_role_name(static_cast<RodRole>(r))) g.rod = static_cast<RodRole>(r), found = true;
  if (!found) throw ConfigError(file.string() + ": key 'rod': unknown rod '" + rod + "'");
  g.trials = need("trials").get<int>();
  g.successes = need("successes").get<int>();
  if (g.trials < 1 || g.successes < 0 || g.successes > g.trials)
    throw ConfigError(file.string() + ": key 'trials': " + std::to_string(g.successes) + " successes of " +
                      std::to_string(g.trials) + " trials");
  if (j.contains("seed")) g.seed = j["seed"].get<std::uint64_t>();
  return g;
}

// the rate's binomial variance over n trials, p kept off 0 and 1 by half a trial
double rate_variance(double p, int n) {
  const double h = 0.5 / n;
  p = std::clamp(p, h, 1 - h);
  return p * (1 - p) / n;
}

}  // namespace

std::vector<RecordedGame> load_recorded_games(const std::vector<fs::path>& paths) {
  std::vector<RecordedGame> out;
  for (const fs::path& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw ConfigError(p.string() + ": no *.json in the directory");
      for (const fs::path& f : files) out.push_back(parse_game(f));
    } else {
      out.push_back(parse_game(p));
    }
  }
  return out;
}

std::vector<RecordedGame> games_in_order(const std::vector<RecordedGame>& recorded,
                                         const std::vector<std::string>& games) {
  std::vector<RecordedGame> out;
  for (const std::string& name : games) {
    const std::optional<GameKind> kind = game_from_name(name);
    if (!kind) throw ConfigError("configs/calibration.json: key 'contacts.games': unknown game '" + name + "'");
    const RecordedGame* found = nullptr;
    for (const RecordedGame& g : recorded) {
      if (g.kind != *kind) continue;
      if (found)
        throw ConfigError(g.file + ": a second recording of " + name + " (the first " + found->file + ")");
      found = &g;
    }
    if (!found) throw ConfigError("kicker fit --games: no recording of the game " + name);
    out.push_back(*found);
  }
  return out;
}

ActionGameSim::ActionGameSim(fs::path config_dir, std::vector<FittedParam> base,
                             std::vector<CalibrationConfig::ContactParam> params)
    : config_dir_(std::move(config_dir)), base_(std::move(base)), params_(std::move(params)) {}

std::vector<FittedParam> ActionGameSim::with(const std::vector<double>& values) const {
  std::vector<FittedParam> out = base_;
  for (std::size_t i = 0; i < params_.size(); ++i) {
    const CalibrationConfig::ContactParam& p = params_[i];
    FittedParam f;
    f.name = p.name;
    f.file = p.file;
    f.key = p.key;
    f.index = p.index;
    f.value = values[i];
    out.push_back(f);
  }
  return out;
}

std::vector<double> ActionGameSim::defaults() const {
  // the configs as the base overlay leaves them
  std::vector<ConfigOverlay> overlays = active_overlays();
  overlays.push_back(ConfigOverlay::parse(fit_overlay(base_, config_dir_).dump(), "the other fitted values"));
  ScopedOverlays scope(std::move(overlays));
  std::vector<double> out;
  for (const CalibrationConfig::ContactParam& p : params_)
    out.push_back(config_value(JsonConfig::load(config_dir_ / p.file).json(), p.key, p.index));
  return out;
}

std::vector<double> ActionGameSim::rates(const std::vector<double>& values, const std::vector<RecordedGame>& games,
                                         int trials, std::uint64_t seed) const {
  GameTableConfig tc;
  GameConfig gc;
  {
    std::vector<ConfigOverlay> overlays = active_overlays();
    overlays.push_back(ConfigOverlay::parse(fit_overlay(with(values), config_dir_).dump(), "the contact candidate"));
    ScopedOverlays scope(std::move(overlays));
    tc.sim = SimConfig::load(config_dir_ / "sim.json");
    tc.world = WorldModelConfig::load(config_dir_ / "world.json");
    tc.actions = ActionConfig::load(config_dir_ / "actions.json");
    gc = GameConfig::load(config_dir_ / "games.json");
  }
  std::vector<double> out;
  for (std::size_t k = 0; k < games.size(); ++k) {
    GameTable table(tc);
    GameOptions o;
    o.kind = games[k].kind;
    o.rod = games[k].rod;
    o.trials = trials;
    o.seed = seed + k;
    out.push_back(play_game(table, gc, o).rate());
  }
  return out;
}

double rate_mismatch(const std::vector<double>& simulated, const std::vector<RecordedGame>& recorded) {
  double sum = 0;
  for (std::size_t k = 0; k < recorded.size(); ++k) sum += std::abs(simulated[k] - recorded[k].rate());
  return sum;
}

namespace {

struct Objective {
  const ActionGameSim& sim;
  const std::vector<RecordedGame>& recorded;
  const CalibrationConfig::Contacts& config;
  const std::function<void(int, double, double)>& progress;
  std::map<std::vector<double>, std::vector<double>> cache;  // values → rates
  int evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_values;

  std::vector<double> values_of(const double* x) const {
    std::vector<double> v(config.params.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const CalibrationConfig::ContactParam& p = config.params[i];
      v[i] = p.lo + std::clamp(x[i], 0.0, 1.0) * (p.hi - p.lo);
    }
    return v;
  }
  const std::vector<double>& rates(const std::vector<double>& values) {
    auto it = cache.find(values);
    if (it != cache.end()) return it->second;
    std::vector<double> r = sim.rates(values, recorded, config.trials, config.seed);
    ++evaluations;
    const double m = rate_mismatch(r, recorded);
    if (m < best) best = m, best_values = values;
    if (progress) progress(evaluations, m, best);
    return cache.emplace(values, std::move(r)).first->second;
  }
  static double call(unsigned, const double* x, double*, void* self) {
    Objective& o = *static_cast<Objective*>(self);
    return rate_mismatch(o.rates(o.values_of(x)), o.recorded);
  }
};

}  // namespace

ContactFit fit_contacts(const ActionGameSim& sim, const std::vector<RecordedGame>& recorded,
                        const CalibrationConfig::Contacts& config,
                        const std::function<void(int, double, double)>& progress) {
  const std::size_t n = config.params.size();
  const int algorithm = nlopt_algorithm_from_string(config.algorithm.c_str());
  if (algorithm < 0)
    throw ConfigError("configs/calibration.json: key 'contacts.algorithm': '" + config.algorithm +
                      "' is no NLopt algorithm (e.g. LN_SBPLX, LN_NELDERMEAD, LN_BOBYQA, GN_DIRECT_L)");
  ContactFit fit;
  fit.start = sim.defaults();
  Objective obj{sim, recorded, config, progress, {}, 0, std::numeric_limits<double>::infinity(), {}};
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const CalibrationConfig::ContactParam& p = config.params[i];
    x[i] = std::clamp((fit.start[i] - p.lo) / (p.hi - p.lo), 0.0, 1.0);
  }
  fit.rates_start = obj.rates(obj.values_of(x.data()));
  fit.mismatch_start = rate_mismatch(fit.rates_start, recorded);

  nlopt::opt opt(static_cast<nlopt::algorithm>(algorithm), static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(config.initial_step);
  opt.set_maxeval(config.max_evaluations);
  if (config.xtol > 0) opt.set_xtol_abs(config.xtol);
  opt.set_min_objective(&Objective::call, &obj);
  double value = 0;
  try {
    const nlopt::result r = opt.optimize(x, value);
    fit.stop = nlopt_result_to_string(static_cast<nlopt_result>(r));
  } catch (const std::exception& e) {  // NLopt's failures (roundoff, forced stop): the best point so far stands
    fit.stop = std::string("stopped: ") + e.what();
  }
  const std::vector<double> best = obj.best_values;
  fit.rates_fitted = obj.rates(best);
  fit.mismatch_fitted = rate_mismatch(fit.rates_fitted, recorded);
  const int optimizer_evaluations = obj.evaluations;

  // the rates' sensitivity at the fit (central differences, the same seeds)
  const std::size_t g = recorded.size();
  Eigen::MatrixXd J(static_cast<Eigen::Index>(g), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const CalibrationConfig::ContactParam& p = config.params[i];
    const double h = config.sensitivity_step * (p.hi - p.lo);
    std::vector<double> up = best, down = best;
    up[i] = std::min(best[i] + h, p.hi);
    down[i] = std::max(best[i] - h, p.lo);
    const std::vector<double> ru = obj.rates(up), rd = obj.rates(down);
    for (std::size_t k = 0; k < g; ++k)
      J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = (ru[k] - rd[k]) / (up[i] - down[i]);
  }
  Eigen::VectorXd w(static_cast<Eigen::Index>(g));
  for (std::size_t k = 0; k < g; ++k)
    w(static_cast<Eigen::Index>(k)) = 1.0 / (rate_variance(recorded[k].rate(), recorded[k].trials) +
                                             rate_variance(fit.rates_fitted[k], config.trials));
  const Eigen::MatrixXd F = J.transpose() * w.asDiagonal() * J;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(s.size());
  const double tiny = 1e-9 * (s.size() ? s(0) : 0.0);
  for (Eigen::Index k = 0; k < s.size(); ++k)
    if (s(k) > tiny && s(k) > 0) inv(k) = 1.0 / s(k);
  const Eigen::MatrixXd cov = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();

  const int total_trials = config.trials * static_cast<int>(g);
  for (std::size_t i = 0; i < n; ++i) {
    const CalibrationConfig::ContactParam& p = config.params[i];
    const double half = 0.5 * (p.hi - p.lo);
    const double var = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    // a direction the games do not see (no sensitivity) has no curvature
    const bool seen = J.col(static_cast<Eigen::Index>(i)).cwiseAbs().maxCoeff() > 0 && var > 0;
    Estimate e;
    e.value = best[i];
    e.sigma = seen ? std::min(std::sqrt(var), half) : half;
    e.samples = total_trials;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%zu action games (%d recorded trials), %d simulated trials of each per evaluation, %d "
                  "evaluations (%s); σ %s",
                  g, [&] { int t = 0; for (const RecordedGame& r : recorded) t += r.trials; return t; }(),
                  config.trials, optimizer_evaluations, config.algorithm.c_str(),
                  !seen || std::sqrt(var) >= half ? "half the bounds' range: the games do not determine it"
                                                  : "from the rates' central differences and binomial variances");
    e.data = buf;
    fit.values.push_back(e);
  }
  fit.evaluations = obj.evaluations;
  return fit;
}

}  // namespace kicker
