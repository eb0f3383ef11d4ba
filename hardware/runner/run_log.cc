#include "kicker/hardware/runner/run_log.h"

#include <stdexcept>
#include <string>

namespace kicker {

RunLog::RunLog(const std::filesystem::path& file, std::size_t queue_capacity)
    : file_(file), out_(file, std::ios::app), ring_(queue_capacity < 1 ? 1 : queue_capacity) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot open the run log for writing");
  thread_ = std::thread([this] { writer(); });
}

RunLog::~RunLog() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
  out_.flush();
}

bool RunLog::push(const LogLine& line) {
  {
    std::lock_guard lock(mutex_);
    if (size_ == ring_.size()) {
      dropped_.fetch_add(1);
      return false;
    }
    ring_[(head_ + size_) % ring_.size()] = line;
    ++size_;
  }
  pushed_.fetch_add(1);
  wake_.notify_one();
  return true;
}

void RunLog::write(double t, const char* type, const nlohmann::json& fields) {
  LogLine line(t, type);
  for (auto it = fields.begin(); it != fields.end(); ++it) {
    const nlohmann::json& v = it.value();
    if (v.is_number_integer()) {
      line.integer(it.key(), v.get<long long>());
    } else if (v.is_number()) {
      line.number(it.key(), v.get<double>());
    } else if (v.is_boolean()) {
      line.boolean(it.key(), v.get<bool>());
    } else if (v.is_null()) {
      line.null(it.key());
    } else if (v.is_string()) {
      line.text(it.key(), v.get_ref<const std::string&>());
    } else {
      const std::string text = v.dump();
      if (text.size() < LogField::kMaxText) {
        line.json(it.key(), text);
      } else {
        line.text(it.key(), "(a value too long for the run log)");
      }
    }
  }
  push(line);
}

void RunLog::flush() {
  // the writer flushes the file whenever it has written everything queued
  std::unique_lock lock(mutex_);
  drained_.wait(lock, [&] { return size_ == 0 && !writing_; });
}

void RunLog::format(const LogLine& line) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["t"] = line.time();
  j["type"] = line.type();
  for (const LogField& f : line.fields()) {
    nlohmann::ordered_json& v = j[f.key.data()];
    switch (f.kind) {
      case LogField::Kind::Number: v = f.number; break;
      case LogField::Kind::Integer: v = f.integer; break;
      case LogField::Kind::Bool: v = f.integer != 0; break;
      case LogField::Kind::Null: v = nullptr; break;
      case LogField::Kind::Text: v = f.text.data(); break;
      case LogField::Kind::Json: v = nlohmann::ordered_json::parse(f.text.data(), nullptr, false); break;
      case LogField::Kind::Numbers: {
        v = nlohmann::ordered_json::array();
        if (f.group == 0) {
          for (int k = 0; k < f.count; ++k) v.push_back(f.numbers[static_cast<std::size_t>(k)]);
        } else {
          for (int k = 0; k + f.group <= f.count; k += f.group) {
            nlohmann::ordered_json g = nlohmann::ordered_json::array();
            for (int m = 0; m < f.group; ++m) g.push_back(f.numbers[static_cast<std::size_t>(k + m)]);
            v.push_back(std::move(g));
          }
        }
        break;
      }
    }
  }
  out_ << j.dump() << '\n';
}

void RunLog::writer() {
  LogLine line;
  double last_t = 0;
  auto report_dropped = [&] {
    const std::uint64_t dropped = dropped_.load();
    if (dropped <= dropped_reported_) return;
    nlohmann::ordered_json d = {{"t", last_t}, {"type", "log_dropped"}, {"lines", dropped - dropped_reported_}};
    out_ << d.dump() << '\n';
    dropped_reported_ = dropped;
  };
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return size_ > 0 || stop_; });
    if (size_ == 0 && stop_) break;
    line = ring_[head_];
    head_ = (head_ + 1) % ring_.size();
    --size_;
    writing_ = true;
    lock.unlock();
    // (never the disk under the lock: push() must not wait for it)
    last_t = line.time();
    report_dropped();
    format(line);
    const bool idle = [&] {
      std::lock_guard l(mutex_);
      return size_ == 0;
    }();
    if (idle) out_.flush();
    lock.lock();
    writing_ = false;
    if (size_ == 0) drained_.notify_all();
  }
  report_dropped();
  out_.flush();
  drained_.notify_all();
}

}  // namespace kicker
