// CycleRecording: the raw per-cycle data a calibration fit needs (`kicker run
// --record DIR`, `kicker virtual-table --record DIR`), apart from the JSON run
// log: one fixed-size binary record per control cycle — the camera's ball
// and its frame's arrival, the encoders, the commands as written to the
// drives — in DIR/cycles.bin, with DIR/meta.json (period, the camera latency
// the runner assumed) and DIR/configs.json (every config file the command
// read, as read, overlays applied).
//
// CycleRecorder keeps the loop free of disk writes and allocations: record()
// copies into a preallocated chunk; full chunks go to a writer thread. The
// file is written as cycles.bin.part and renamed when the recorder closes, so
// an interrupted run leaves no half file under the final name.
//
//   CycleRecorder rec(dir, period, camera_latency);  runner.set_recorder(&rec);
//   ... runner.run(...) ...;  rec.close();
//   Recording r = Recording::load(dir);      // validated; errors name file and record
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace kicker {

// one control cycle; NaN marks what was not there (no new frame, ball unseen)
struct CycleRecord {
  double time = 0;         // s, the runner's clock when the cycle read its inputs
  double frame_time = 0;   // s, the arrival of the frame that showed `ball` (NaN: none new)
  double ball[2] = {0, 0}; // m, the camera's ball in the table frame (NaN: unseen)
  double rods[4][4] = {};  // per rod (RodRole): encoder slide (m), angle (rad), their velocities
  double commands[4][8] = {};  // per rod, as written: slide, angle, slide_speed, slide_accel,
                               // angle_speed, angle_accel, force_limit, torque_limit (inf kept)
  std::uint64_t flags = 0; // kPlaying: the Player's commands passed the supervisor
  static constexpr std::uint64_t kPlaying = 1;
};
static_assert(sizeof(CycleRecord) == 424, "the record's size is part of the file format");

class CycleRecorder {
 public:
  // creates DIR (and parents), writes meta.json and configs.json (the
  // configs read so far) and opens cycles.bin.part; throws std::runtime_error
  // naming the file when it cannot. `chunk` records per chunk, `chunks` in the pool.
  CycleRecorder(const std::filesystem::path& dir, double period, double camera_latency, int chunk = 500,
                int chunks = 8);
  ~CycleRecorder();  // close()s
  CycleRecorder(const CycleRecorder&) = delete;
  CycleRecorder& operator=(const CycleRecorder&) = delete;

  // called by the loop: a copy into the current chunk, no allocation
  void record(const CycleRecord& r);
  // writes what is left, syncs and renames cycles.bin.part to cycles.bin
  void close();
  std::int64_t recorded() const { return recorded_; }
  std::int64_t dropped() const { return dropped_; }  // no free chunk: the writer fell behind
  const std::filesystem::path& dir() const { return dir_; }

 private:
  void writer();
  std::filesystem::path dir_;
  std::ofstream out_;
  std::size_t chunk_;
  std::vector<std::vector<CycleRecord>> pool_;  // every chunk, allocated once
  std::vector<std::size_t> free_, full_;        // chunk indices
  std::vector<std::size_t> fill_;               // records in each chunk
  std::size_t current_ = 0;
  bool has_current_ = true;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool closing_ = false, closed_ = false;
  std::thread thread_;
  std::int64_t recorded_ = 0, dropped_ = 0;
  std::string error_;
};

// a recording read back
struct Recording {
  std::filesystem::path dir;
  double period = 0.02;          // s
  double camera_latency = 0;     // s, what the runner assumed
  nlohmann::json configs;        // path → the config as read
  std::vector<CycleRecord> cycles;
  std::size_t truncated_bytes = 0;  // an incomplete last record (an interrupted write), ignored

  // reads DIR/meta.json, DIR/configs.json and DIR/cycles.bin; every problem
  // (missing file, wrong format or version, a non-finite or backwards time,
  // an implausible position) is a ConfigError naming the file and the record
  static Recording load(const std::filesystem::path& dir);
  // the config whose path ends with `name` ("table.json"); ConfigError if none
  const nlohmann::json& config(const std::string& name) const;
};

// the on-disk header of cycles.bin
struct CycleFileHeader {
  char magic[8] = {'K', 'I', 'C', 'K', 'R', 'E', 'C', '\0'};
  std::uint32_t version = 1;
  std::uint32_t record_size = sizeof(CycleRecord);
};

}  // namespace kicker
