#include "kicker/hardware/runner/cycle_recording.h"

#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/config_error.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/json_config.h"

namespace kicker {

CycleRecorder::CycleRecorder(const std::filesystem::path& dir, double period, double camera_latency, int chunk,
                             int chunks)
    : dir_(dir), chunk_(static_cast<std::size_t>(chunk < 1 ? 1 : chunk)) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the recording folder (" + ec.message() + ")");
  nlohmann::ordered_json meta = {{"_comment", "a kicker recording: cycles.bin holds one CycleRecord per control cycle "
                                              "(hardware/runner/cycle_recording.h)"},
                                 {"format", "kicker-cycles"},
                                 {"version", 1},
                                 {"period", period},
                                 {"camera_latency", camera_latency}};
  write_file_atomic(dir / "meta.json", meta.dump(2) + "\n");
  nlohmann::json configs = nlohmann::json::object();
  for (const auto& [path, doc] : loaded_configs()) configs[path] = doc;
  write_file_atomic(dir / "configs.json", configs.dump(1) + "\n");
  out_.open(dir / "cycles.bin.part", std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error((dir / "cycles.bin.part").string() + ": cannot open for writing");
  CycleFileHeader header;
  out_.write(reinterpret_cast<const char*>(&header), sizeof header);
  const std::size_t n = static_cast<std::size_t>(chunks < 2 ? 2 : chunks);
  pool_.assign(n, std::vector<CycleRecord>(chunk_));
  fill_.assign(n, 0);
  for (std::size_t i = 1; i < n; ++i) free_.push_back(i);
  free_.reserve(n);
  full_.reserve(n);
  current_ = 0;
  thread_ = std::thread([this] { writer(); });
}

CycleRecorder::~CycleRecorder() {
  try {
    close();
  } catch (...) {
  }
}

void CycleRecorder::record(const CycleRecord& r) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (closing_) return;
  if (!has_current_) {  // the writer is behind: take a chunk it has freed, or drop
    if (free_.empty()) {
      ++dropped_;
      return;
    }
    current_ = free_.back();
    free_.pop_back();
    has_current_ = true;
  }
  pool_[current_][fill_[current_]++] = r;
  ++recorded_;
  if (fill_[current_] == chunk_) {
    full_.push_back(current_);
    has_current_ = false;
    if (!free_.empty()) {
      current_ = free_.back();
      free_.pop_back();
      has_current_ = true;
    }
    lock.unlock();
    wake_.notify_one();
  }
}

void CycleRecorder::writer() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return closing_ || !full_.empty(); });
    while (!full_.empty()) {
      const std::size_t c = full_.front();
      full_.erase(full_.begin());
      lock.unlock();
      out_.write(reinterpret_cast<const char*>(pool_[c].data()),
                 static_cast<std::streamsize>(fill_[c] * sizeof(CycleRecord)));
      lock.lock();
      if (!out_ && error_.empty()) error_ = (dir_ / "cycles.bin.part").string() + ": write failed";
      fill_[c] = 0;
      free_.push_back(c);
    }
    if (closing_) return;
  }
}

void CycleRecorder::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    if (has_current_ && fill_[current_] > 0) full_.push_back(current_);
    has_current_ = false;
    closing_ = true;
  }
  wake_.notify_one();
  thread_.join();
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  const std::filesystem::path part = dir_ / "cycles.bin.part", file = dir_ / "cycles.bin";
  if (!ok || !error_.empty()) throw std::runtime_error(error_.empty() ? part.string() + ": write failed" : error_);
  // on disk before the rename, as write_file_atomic does
  if (int fd = ::open(part.c_str(), O_RDONLY); fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  std::error_code ec;
  std::filesystem::rename(part, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot rename the recording into place (" + ec.message() + ")");
}

namespace {

// a recorded value must be finite or NaN (absent), and positions plausible
void check_record(const std::filesystem::path& file, std::size_t i, const CycleRecord& r, double prev_time) {
  auto bad = [&](const std::string& what) {
    throw ConfigError(file.string() + ": record " + std::to_string(i) + ": " + what);
  };
  if (!std::isfinite(r.time)) bad("time is not a finite number");
  if (i > 0 && !(r.time > prev_time)) bad("time " + std::to_string(r.time) + " s does not follow the previous record's");
  if (!std::isnan(r.frame_time) && !std::isfinite(r.frame_time)) bad("frame_time is infinite");
  for (double b : r.ball)
    if (!std::isnan(b) && !(std::isfinite(b) && std::abs(b) < 2.0)) bad("the ball is outside the table (|x|, |y| < 2 m)");
  for (const auto& rod : r.rods)
    for (double v : rod)
      if (!std::isfinite(v)) bad("an encoder value is not a finite number");
  for (const auto& rod : r.commands)
    for (double v : rod)
      if (std::isnan(v)) bad("a command value is not a number");
}

}  // namespace

Recording Recording::load(const std::filesystem::path& dir) {
  Recording rec;
  rec.dir = dir;
  {
    JsonConfig meta = JsonConfig::parse(
        [&] {
          std::ifstream in(dir / "meta.json", std::ios::binary);
          if (!in) throw ConfigError((dir / "meta.json").string() + ": cannot open (not a kicker recording?)");
          return std::string(std::istreambuf_iterator<char>(in), {});
        }(),
        dir / "meta.json");
    JsonConfig::Node m = meta.root();
    if (m.string("format") != "kicker-cycles") m.fail("format", "expected \"kicker-cycles\"");
    if (m.integer("version", 1, 1000) != 1) m.fail("version", "this build reads version 1");
    rec.period = m.number("period", 1e-4, 1.0);
    rec.camera_latency = m.number("camera_latency", 0, 1.0);
    meta.finish();
  }
  {
    const std::filesystem::path f = dir / "configs.json";
    std::ifstream in(f, std::ios::binary);
    if (!in) throw ConfigError(f.string() + ": cannot open");
    JsonConfig doc = JsonConfig::parse(std::string(std::istreambuf_iterator<char>(in), {}), f);
    rec.configs = doc.json();
    for (auto it = rec.configs.begin(); it != rec.configs.end(); ++it)
      if (!it.value().is_object()) throw ConfigError(f.string() + ": key '" + it.key() + "': expected a config object");
  }
  const std::filesystem::path f = dir / "cycles.bin";
  std::ifstream in(f, std::ios::binary);
  if (!in) throw ConfigError(f.string() + ": cannot open");
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  CycleFileHeader want, got;
  if (bytes.size() < sizeof got) throw ConfigError(f.string() + ": too short for a header");
  std::memcpy(&got, bytes.data(), sizeof got);
  if (std::memcmp(got.magic, want.magic, sizeof want.magic) != 0) throw ConfigError(f.string() + ": not a kicker cycle file");
  if (got.version != want.version)
    throw ConfigError(f.string() + ": version " + std::to_string(got.version) + ", this build reads version 1");
  if (got.record_size != want.record_size)
    throw ConfigError(f.string() + ": records of " + std::to_string(got.record_size) + " bytes, expected " +
                      std::to_string(want.record_size));
  const std::size_t body = bytes.size() - sizeof got, n = body / sizeof(CycleRecord);
  rec.truncated_bytes = body % sizeof(CycleRecord);
  rec.cycles.resize(n);
  if (n) std::memcpy(rec.cycles.data(), bytes.data() + sizeof got, n * sizeof(CycleRecord));
  for (std::size_t i = 0; i < n; ++i) check_record(f, i, rec.cycles[i], i ? rec.cycles[i - 1].time : 0);
  return rec;
}

const nlohmann::json& Recording::config(const std::string& name) const {
  for (auto it = configs.begin(); it != configs.end(); ++it) {
    const std::string& k = it.key();
    if (k.size() >= name.size() && k.compare(k.size() - name.size(), name.size(), name) == 0 &&
        (k.size() == name.size() || k[k.size() - name.size() - 1] == '/'))
      return it.value();
  }
  throw ConfigError((dir / "configs.json").string() + ": the recording holds no " + name);
}

}  // namespace kicker
