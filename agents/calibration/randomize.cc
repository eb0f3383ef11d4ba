#include "kicker/agents/calibration/randomize.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kicker/env/world/config_error.h"

namespace kicker {

namespace {

// "contacts.ball_field.friction[2]" → key and index
void split_index(const std::string& note_key, std::string& key, int& index) {
  key = note_key;
  index = -1;
  if (auto open = note_key.find('['); open != std::string::npos && note_key.back() == ']') {
    key = note_key.substr(0, open);
    index = std::stoi(note_key.substr(open + 1, note_key.size() - open - 2));
  }
}

nlohmann::json* locate(nlohmann::json& overlay, const RandomizedParam& p) {
  nlohmann::json* v = &overlay[p.file];
  std::stringstream s(p.key);
  for (std::string part; std::getline(s, part, '.');) {
    if (!v->is_object() || !v->contains(part)) return nullptr;
    v = &(*v)[part];
  }
  if (p.index >= 0) {
    if (!v->is_array() || static_cast<int>(v->size()) <= p.index) return nullptr;
    v = &(*v)[static_cast<std::size_t>(p.index)];
  }
  return v->is_number() ? v : nullptr;
}

}  // namespace

RandomizeAcross parse_randomize_across(const std::string& name) {
  if (name == "fit") return RandomizeAcross::Fit;
  if (name == "tables") return RandomizeAcross::Tables;
  throw std::invalid_argument("'" + name + "' is neither \"fit\" nor \"tables\"");
}

std::vector<RandomizedParam> randomized_params(const ConfigOverlay& fit, RandomizeAcross across) {
  const nlohmann::json& j = fit.json();
  const std::string where = fit.file().string() + ": key '_fit";
  if (!j.contains("_fit") || !j["_fit"].is_object())
    throw ConfigError(fit.file().string() + ": key '_fit': missing (an overlay written by kicker fit has it)");
  std::vector<RandomizedParam> out;
  nlohmann::json copy = j;
  for (auto f = j["_fit"].begin(); f != j["_fit"].end(); ++f) {
    if (!f.value().is_object()) throw ConfigError(where + "." + f.key() + "': expected an object");
    for (auto k = f.value().begin(); k != f.value().end(); ++k) {
      const std::string at = where + "." + f.key() + "." + k.key() + "'";
      const nlohmann::json& n = k.value();
      if (!n.is_object() || !n.contains("value") || !n["value"].is_number() || !n.contains("sigma") ||
          !n["sigma"].is_number())
        throw ConfigError(at + ": expected {\"value\": number, \"sigma\": number, ...}");
      RandomizedParam p;
      p.file = f.key();
      try {
        split_index(k.key(), p.key, p.index);
      } catch (const std::exception&) {
        throw ConfigError(at + ": malformed element index");
      }
      p.value = n["value"].get<double>();
      p.sigma = n["sigma"].get<double>();
      p.integer = n.contains("integer") && n["integer"].is_boolean() && n["integer"].get<bool>();
      if (!std::isfinite(p.value) || !std::isfinite(p.sigma) || p.sigma < 0)
        throw ConfigError(at + ": value and sigma must be finite, sigma ≥ 0");
      if (across == RandomizeAcross::Tables) {
        if (!n.contains("default") || !n["default"].is_number() || !std::isfinite(n["default"].get<double>()))
          throw ConfigError(at + ": no finite \"default\" (drawing across tables needs the value the fit started from)");
        p.sigma = std::hypot(p.sigma, p.value - n["default"].get<double>());
      }
      if (!locate(copy, p)) throw ConfigError(at + ": the overlay sets no such number");
      out.push_back(p);
    }
  }
  return out;
}

ConfigOverlay draw_overlay(const ConfigOverlay& fit, const std::vector<RandomizedParam>& params, std::mt19937_64& rng,
                           double cut, double floor) {
  nlohmann::json j = fit.json();
  j.erase("_fit");
  for (const RandomizedParam& p : params) {
    std::normal_distribution<double> normal(0.0, 1.0);
    double z = normal(rng);
    z = std::clamp(z, -cut, cut);
    double v = p.value + z * p.sigma;
    if (p.value > 0) v = std::max(v, floor * p.value);  // physical values stay positive
    nlohmann::json* at = locate(j, p);
    if (p.integer) *at = static_cast<long long>(std::lround(v));
    else *at = v;
  }
  return ConfigOverlay::parse(j.dump(), fit.file());
}

void draw_accepted(const ConfigOverlay& fit, const std::vector<RandomizedParam>& params, std::mt19937_64& rng,
                   double cut, double floor, int attempts, const std::function<void(const ConfigOverlay&)>& accept) {
  for (int k = 1;; ++k) {
    try {
      accept(draw_overlay(fit, params, rng, cut, floor));
      return;
    } catch (const ConfigError& e) {
      if (k >= attempts)
        throw ConfigError(std::string(e.what()) + " (in each of " + std::to_string(attempts) + " tables drawn from " +
                          fit.file().string() + ")");
    }
  }
}

}  // namespace kicker
