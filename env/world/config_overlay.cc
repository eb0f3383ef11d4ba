#include "kicker/env/world/config_overlay.h"

#include <fstream>
#include <mutex>
#include <sstream>

#include "kicker/env/world/config_error.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

namespace {

std::mutex g_mutex;
std::vector<ConfigOverlay> g_active;
std::map<std::string, nlohmann::json> g_loaded;

// same JSON kind for the overlay's purpose (integers and floats are both numbers)
bool same_kind(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return !(a.is_number_integer() && !b.is_number_integer());
  return a.type() == b.type();
}

void patch(const std::filesystem::path& overlay, const std::string& key, const nlohmann::json& change,
           nlohmann::json& target) {
  for (auto it = change.begin(); it != change.end(); ++it) {
    const std::string k = key + "." + it.key();
    auto t = target.find(it.key());
    if (t == target.end())
      throw ConfigError(overlay.string() + ": key '" + k + "': the config has no such key (misspelt?)");
    const nlohmann::json& v = it.value();
    if (v.is_object()) {
      if (!t->is_object()) throw ConfigError(overlay.string() + ": key '" + k + "': the config's value is not an object");
      patch(overlay, k, v, *t);
      continue;
    }
    if (!same_kind(*t, v))
      throw ConfigError(overlay.string() + ": key '" + k + "': expected " + std::string(t->type_name()) +
                        (t->is_number_integer() ? " (an integer)" : "") + " like the config, got " + v.type_name());
    if (v.is_array()) {
      if (v.size() != t->size())
        throw ConfigError(overlay.string() + ": key '" + k + "': expected an array of " + std::to_string(t->size()) +
                          " like the config, got " + std::to_string(v.size()));
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!same_kind((*t)[i], v[i]))
          throw ConfigError(overlay.string() + ": key '" + k + "': element " + std::to_string(i) + " is " +
                            v[i].type_name() + ", the config's is " + (*t)[i].type_name());
    }
    *t = v;
  }
}

// does `file` end with the relative path `key`?
bool names(const std::filesystem::path& file, const std::string& key) {
  std::filesystem::path f = file.lexically_normal(), k = std::filesystem::path(key).lexically_normal();
  std::vector<std::filesystem::path> fs(f.begin(), f.end()), ks(k.begin(), k.end());
  if (ks.size() > fs.size()) return false;
  return std::equal(ks.rbegin(), ks.rend(), fs.rbegin());
}

}  // namespace

ConfigOverlay ConfigOverlay::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ConfigError(file.string() + ": is a directory, not an overlay file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open overlay file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file);
}

ConfigOverlay ConfigOverlay::parse(const std::string& text, const std::filesystem::path& file) {
  JsonConfig doc = JsonConfig::parse(text, file);  // syntax errors with their line
  ConfigOverlay o;
  o.file_ = file;
  o.json_ = doc.json();
  for (auto it = o.json_.begin(); it != o.json_.end(); ++it) {
    const std::string& k = it.key();
    if (!k.empty() && k[0] == '_') continue;
    std::filesystem::path p(k);
    bool up = false;
    for (const auto& part : p) up = up || part == "..";
    if (k.size() < 6 || k.substr(k.size() - 5) != ".json" || p.is_absolute() || up)
      throw ConfigError(file.string() + ": key '" + k + "': expected a config file named as under configs/ (e.g. \"table.json\")");
    if (!it.value().is_object())
      throw ConfigError(file.string() + ": key '" + k + "': expected an object of changes, got " + it.value().type_name());
  }
  return o;
}

const nlohmann::json* ConfigOverlay::entry_for(const std::filesystem::path& config_file) const {
  for (auto it = json_.begin(); it != json_.end(); ++it)
    if (!it.key().empty() && it.key()[0] != '_' && names(config_file, it.key())) return &it.value();
  return nullptr;
}

bool ConfigOverlay::apply(const std::filesystem::path& config_file, nlohmann::json& doc) const {
  for (auto it = json_.begin(); it != json_.end(); ++it) {
    if (it.key().empty() || it.key()[0] == '_' || !names(config_file, it.key())) continue;
    patch(file_, it.key(), it.value(), doc);
    return true;
  }
  return false;
}

void set_active_overlays(std::vector<ConfigOverlay> overlays) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_active = std::move(overlays);
}

std::vector<ConfigOverlay> active_overlays() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_active;
}

ScopedOverlays::ScopedOverlays(std::vector<ConfigOverlay> overlays) : saved_(active_overlays()) {
  set_active_overlays(std::move(overlays));
}
ScopedOverlays::~ScopedOverlays() { set_active_overlays(std::move(saved_)); }

std::map<std::string, nlohmann::json> loaded_configs() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_loaded;
}

void note_loaded_config(const std::filesystem::path& file, const nlohmann::json& doc) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_loaded[file.lexically_normal().string()] = doc;
}

}  // namespace kicker
