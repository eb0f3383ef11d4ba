#include "kicker/agents/calibration/fit_overlay.h"

#include <cmath>
#include <map>
#include <sstream>

#include "kicker/env/world/config_error.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {
std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream s(key);
  for (std::string p; std::getline(s, p, '.');) parts.push_back(p);
  return parts;
}
}  // namespace

double config_value(const nlohmann::json& config, const std::string& key, int index) {
  const nlohmann::json* v = &config;
  for (const std::string& p : split(key)) {
    if (!v->is_object() || !v->contains(p)) throw ConfigError("no key '" + key + "' in the config");
    v = &(*v)[p];
  }
  if (index >= 0) {
    if (!v->is_array() || static_cast<int>(v->size()) <= index)
      throw ConfigError("key '" + key + "' has no element " + std::to_string(index));
    v = &(*v)[static_cast<std::size_t>(index)];
  }
  if (!v->is_number()) throw ConfigError("key '" + key + "' is not a number");
  return v->get<double>();
}

nlohmann::ordered_json fit_overlay(const std::vector<FittedParam>& params, const std::filesystem::path& config_dir) {
  nlohmann::ordered_json overlay = nlohmann::ordered_json::object();
  nlohmann::ordered_json notes = nlohmann::ordered_json::object();
  std::map<std::string, nlohmann::json> defaults;
  for (const FittedParam& p : params) {
    if (!defaults.count(p.file)) defaults[p.file] = JsonConfig::load(config_dir / p.file).json();
    // the change, as a merge patch down the key
    nlohmann::ordered_json* at = &overlay[p.file];
    const nlohmann::json* def = &defaults[p.file];
    const std::vector<std::string> parts = split(p.key);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      def = &def->at(parts[i]);
      at = &(*at)[parts[i]];
    }
    nlohmann::ordered_json value = p.integer ? nlohmann::ordered_json(static_cast<long long>(std::lround(p.value)))
                                             : nlohmann::ordered_json(p.value);
    if (p.index >= 0) {
      if (at->is_null()) *at = *def;
      (*at)[static_cast<std::size_t>(p.index)] = value;
    } else {
      *at = value;
    }
    const std::string note_key = p.key + (p.index >= 0 ? "[" + std::to_string(p.index) + "]" : "");
    notes[p.file][note_key] = {{"name", p.name},      {"value", p.value},       {"sigma", p.sigma},
                               {"integer", p.integer}, {"default", p.default_value}, {"measured", p.measured},
                               {"data", p.data}};
  }
  overlay["_fit"] = notes;
  return overlay;
}

}  // namespace kicker
