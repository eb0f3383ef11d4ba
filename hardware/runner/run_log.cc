#include "kicker/hardware/runner/run_log.h"

#include <stdexcept>

namespace kicker {

RunLog::RunLog(const std::filesystem::path& file, int flush_every)
    : file_(file), out_(file, std::ios::app), flush_every_(flush_every < 1 ? 1 : flush_every) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot open the run log for writing");
}

RunLog::~RunLog() { flush(); }

void RunLog::write(double t, const char* type, const nlohmann::json& fields) {
  nlohmann::ordered_json line = nlohmann::ordered_json::object();
  line["t"] = t;
  line["type"] = type;
  for (auto it = fields.begin(); it != fields.end(); ++it) line[it.key()] = it.value();
  out_ << line.dump() << '\n';
  if (++lines_ % flush_every_ == 0) flush();
}

void RunLog::flush() { out_.flush(); }

}  // namespace kicker
