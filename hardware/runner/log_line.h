// LogLine: one line of the run log (RunLog) as plain fixed-size data, so
// that the 20 ms cycle can build and queue it without touching the heap:
// the time, the type and up to kMaxFields fields, each a number, an integer,
// a bool, null, a text (truncated to kMaxText − 1 bytes) or up to 8 numbers
// (printed flat, or in groups: the rods' [slide, angle] pairs). Keys and
// the type are copied too (truncated to kMaxKey − 1 bytes). The writer
// thread turns it into JSON.
//
//   LogLine l(t, "decision");
//   l.text("state", state_name(s)).text("action", model.action_name(a));
//   log.push(l);
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace kicker {

struct LogField {
  static constexpr std::size_t kMaxKey = 24, kMaxText = 120, kMaxNumbers = 8;
  enum class Kind : std::uint8_t { Number, Integer, Bool, Null, Text, Numbers, Json };
  Kind kind = Kind::Null;
  std::array<char, kMaxKey> key{};
  double number = 0;
  long long integer = 0;  // Integer; Bool: 0 or 1
  std::uint8_t count = 0, group = 0;  // Numbers: values used; 0 flat, n: arrays of n
  std::array<double, kMaxNumbers> numbers{};
  std::array<char, kMaxText> text{};  // Text; Json: a JSON value as text
};

class LogLine {
 public:
  static constexpr std::size_t kMaxFields = 10;
  LogLine() = default;
  LogLine(double t, std::string_view type) : t_(t) { copy(type_, type); }

  LogLine& number(std::string_view key, double v) { return add(key, LogField::Kind::Number).set_number(v); }
  LogLine& integer(std::string_view key, long long v) { return add(key, LogField::Kind::Integer).set_integer(v); }
  LogLine& boolean(std::string_view key, bool v) { return add(key, LogField::Kind::Bool).set_integer(v ? 1 : 0); }
  LogLine& null(std::string_view key) { return add(key, LogField::Kind::Null); }
  LogLine& text(std::string_view key, std::string_view v) { return add(key, LogField::Kind::Text).set_text(v); }
  // a JSON value already written as text (what RunLog::write passes on)
  LogLine& json(std::string_view key, std::string_view v) { return add(key, LogField::Kind::Json).set_text(v); }
  LogLine& numbers(std::string_view key, std::span<const double> v, int group = 0) {
    add(key, LogField::Kind::Numbers);
    if (n_ == 0 || dropped_) return *this;
    LogField& f = fields_[n_ - 1];
    f.count = static_cast<std::uint8_t>(std::min(v.size(), LogField::kMaxNumbers));
    f.group = static_cast<std::uint8_t>(group);
    std::copy_n(v.begin(), f.count, f.numbers.begin());
    return *this;
  }

  double time() const { return t_; }
  const char* type() const { return type_.data(); }
  std::span<const LogField> fields() const { return {fields_.data(), n_}; }

 private:
  template <std::size_t N>
  static void copy(std::array<char, N>& to, std::string_view from) {
    const std::size_t n = std::min(from.size(), N - 1);
    std::copy_n(from.begin(), n, to.begin());
    to[n] = '\0';
  }
  // a field beyond kMaxFields is left out (dropped_ until the next add)
  LogLine& add(std::string_view key, LogField::Kind kind) {
    dropped_ = n_ >= kMaxFields;
    if (dropped_) return *this;
    LogField& f = fields_[n_++];
    f.kind = kind;
    copy(f.key, key);
    return *this;
  }
  LogLine& set_number(double v) {
    if (!dropped_) fields_[n_ - 1].number = v;
    return *this;
  }
  LogLine& set_integer(long long v) {
    if (!dropped_) fields_[n_ - 1].integer = v;
    return *this;
  }
  LogLine& set_text(std::string_view v) {
    if (!dropped_) copy(fields_[n_ - 1].text, v);
    return *this;
  }

  double t_ = 0;
  std::array<char, 16> type_{};
  std::array<LogField, kMaxFields> fields_{};
  std::size_t n_ = 0;
  bool dropped_ = false;
};

}  // namespace kicker
