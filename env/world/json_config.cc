#include "kicker/env/world/json_config.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "kicker/env/world/config_overlay.h"

namespace kicker {

namespace {

// line and column of a byte offset, for parse errors
std::string line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

std::string type_name(const nlohmann::json& v) { return v.type_name(); }

// collects the dotted keys of every leaf and object member below `v`
void collect_keys(const nlohmann::json& v, const std::string& key, std::set<std::string>& out) {
  if (!v.is_object()) return;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!it.key().empty() && it.key()[0] == '_') continue;
    std::string k = key.empty() ? it.key() : key + "." + it.key();
    out.insert(k);
    collect_keys(it.value(), k, out);
  }
}

}  // namespace

JsonConfig JsonConfig::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ConfigError(file.string() + ": is a directory, not a config file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open config file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(file.string() + ": read error");
  JsonConfig doc = parse(text.str(), file);
  // the overlays of --overlay, in order; then the file is remembered as read
  for (const ConfigOverlay& o : active_overlays()) o.apply(file, *doc.json_);
  note_loaded_config(file, *doc.json_);
  return doc;
}

JsonConfig JsonConfig::parse(const std::string& text, const std::filesystem::path& file) {
  JsonConfig doc;
  doc.file_ = file;
  doc.used_ = std::make_shared<std::set<std::string>>();
  try {
    doc.json_ = std::make_shared<nlohmann::json>(nlohmann::json::parse(text));
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(file.string() + ": " + line_column(text, e.byte) +
                      ": malformed JSON (" + e.what() + ")");
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    // nlohmann names the offending token ("... parsing '1e400'"): find its line
    std::string what = e.what(), where;
    if (auto q = what.find('\''); q != std::string::npos) {
      auto q2 = what.find('\'', q + 1);
      std::string token = what.substr(q + 1, q2 == std::string::npos ? std::string::npos : q2 - q - 1);
      if (auto at = text.find(token); !token.empty() && at != std::string::npos)
        where = line_column(text, at + 1) + ": ";
    }
    throw ConfigError(file.string() + ": " + where + "invalid JSON (" + what + ")");
  }
  if (!doc.json_->is_object()) throw ConfigError(file.string() + ": expected a JSON object at top level");
  return doc;
}

void JsonConfig::finish() const {
  std::set<std::string> all;
  collect_keys(*json_, "", all);
  for (const std::string& k : all) {
    if (used_->count(k)) continue;
    // a member of an object that was read as a whole (e.g. an array) is fine;
    // a key whose parent was never read at all is reported at the parent
    throw ConfigError(file_.string() + ": key '" + k + "': unknown key (misspelt?)");
  }
}

std::string JsonConfig::Node::child_key(std::string_view name) const {
  return key_.empty() ? std::string(name) : key_ + "." + std::string(name);
}

void JsonConfig::Node::fail(std::string_view name, const std::string& what) const {
  std::string k = name.empty() ? key_ : child_key(name);
  throw ConfigError(doc_->file_.string() + ": key '" + k + "': " + what);
}

bool JsonConfig::Node::has(std::string_view name) const {
  return value_->is_object() && value_->contains(std::string(name));
}

const nlohmann::json& JsonConfig::Node::member(std::string_view name) const {
  if (!value_->is_object()) fail("", "expected an object, got " + type_name(*value_));
  auto it = value_->find(std::string(name));
  if (it == value_->end()) fail(name, "missing");
  doc_->mark(child_key(name));
  return *it;
}

JsonConfig::Node JsonConfig::Node::at(std::string_view name) const {
  const nlohmann::json& v = member(name);
  if (!v.is_object()) fail(name, "expected an object, got " + type_name(v));
  return Node(doc_, &v, child_key(name));
}

double JsonConfig::Node::number(std::string_view name, double lo, double hi) const {
  const nlohmann::json& v = member(name);
  if (!v.is_number()) fail(name, "expected a number, got " + type_name(v));
  double x = v.get<double>();
  if (!(x >= lo && x <= hi)) {
    std::ostringstream s;
    s << "value " << x << " is out of range [" << lo << ", " << hi << "]";
    fail(name, s.str());
  }
  return x;
}

double JsonConfig::Node::positive(std::string_view name) const {
  const nlohmann::json& v = member(name);
  if (!v.is_number()) fail(name, "expected a number, got " + type_name(v));
  double x = v.get<double>();
  if (!(x > 0.0) || !std::isfinite(x)) {
    std::ostringstream s;
    s << "value " << x << " must be positive";
    fail(name, s.str());
  }
  return x;
}

int JsonConfig::Node::integer(std::string_view name, int lo, int hi) const {
  const nlohmann::json& v = member(name);
  if (!v.is_number_integer()) fail(name, "expected an integer, got " + type_name(v));
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    fail(name, "value " + std::to_string(v.get<std::uint64_t>()) + " is out of range [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
  auto x = v.get<long long>();
  if (x < lo || x > hi)
    fail(name, "value " + std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
  return static_cast<int>(x);
}

std::uint64_t JsonConfig::Node::uint64(std::string_view name) const {
  const nlohmann::json& v = member(name);
  if (!v.is_number_unsigned()) fail(name, "expected a non-negative integer, got " + type_name(v));
  return v.get<std::uint64_t>();
}

bool JsonConfig::Node::boolean(std::string_view name) const {
  const nlohmann::json& v = member(name);
  if (!v.is_boolean()) fail(name, "expected true or false, got " + type_name(v));
  return v.get<bool>();
}

std::string JsonConfig::Node::string(std::string_view name) const {
  const nlohmann::json& v = member(name);
  if (!v.is_string()) fail(name, "expected a string, got " + type_name(v));
  return v.get<std::string>();
}

std::filesystem::path JsonConfig::Node::file_path(std::string_view name) const {
  std::filesystem::path p = string(name);
  if (p.empty()) fail(name, "empty path");
  if (p.is_relative()) p = doc_->file_.parent_path() / p;
  return p.lexically_normal();
}

}  // namespace kicker
