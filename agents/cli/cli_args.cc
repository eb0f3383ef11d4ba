#include "cli_args.h"

#include <charconv>
#include <sstream>

namespace kicker::cli {

CliArgs::CliArgs(std::string command, std::string summary, std::vector<Option> options)
    : command_(std::move(command)), summary_(std::move(summary)), options_(std::move(options)) {}

const CliArgs::Option& CliArgs::option(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return o;
  throw UsageError("kicker " + command_ + ": unknown option --" + name + " (see --help)");
}

bool CliArgs::parse(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") return false;
    if (a.rfind("--", 0) != 0) throw UsageError("kicker " + command_ + ": unexpected argument '" + a + "'");
    std::string name = a.substr(2), value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      option(name);
    } else if (option(name).value_name.empty()) {
      value = "1";
    } else {
      if (i + 1 >= argc) throw UsageError("kicker " + command_ + ": --" + name + " needs a value");
      value = argv[++i];
    }
    values_[name] = value;
  }
  return true;
}

std::string CliArgs::help() const {
  std::ostringstream s;
  s << "usage: kicker " << command_ << " [options]\n\n" << summary_ << "\n\noptions:\n";
  for (const Option& o : options_) {
    std::string left = "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    s << "  " << left << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << o.help;
    if (!o.fallback.empty()) s << " (default: " << o.fallback << ")";
    s << "\n";
  }
  s << "  --overlay FILE            changes to the configs (kicker fit writes one); repeatable\n";
  s << "  --help                    this text\n";
  return s.str();
}

bool CliArgs::flag(const std::string& name) const {
  option(name);
  return values_.count(name) > 0;
}

bool CliArgs::has(const std::string& name) const {
  option(name);
  return values_.count(name) > 0 || !option(name).fallback.empty();
}

std::string CliArgs::str(const std::string& name) const {
  const Option& o = option(name);
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  if (o.fallback.empty()) throw UsageError("kicker " + command_ + ": --" + name + " is required");
  return o.fallback;
}

double CliArgs::number(const std::string& name) const {
  std::string v = str(name);
  try {
    std::size_t used = 0;
    double x = std::stod(v, &used);
    if (used == v.size()) return x;
  } catch (...) {
  }
  throw UsageError("kicker " + command_ + ": --" + name + " expects a number, got '" + v + "'");
}

std::int64_t CliArgs::integer(const std::string& name) const {
  std::string v = str(name);
  std::int64_t x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size())
    throw UsageError("kicker " + command_ + ": --" + name + " expects an integer, got '" + v + "'");
  return x;
}

std::uint64_t CliArgs::seed(const std::string& name) const {
  std::string v = str(name);
  std::uint64_t x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || p != v.data() + v.size())
    throw UsageError("kicker " + command_ + ": --" + name + " expects a non-negative integer, got '" + v + "'");
  return x;
}

}  // namespace kicker::cli
