// CycleRecorder and Recording: every recorded cycle comes back bit for bit
// with the period, the camera latency and the configs read; the file appears
// under its final name only when the recorder closes; a damaged recording is
// refused with the file and the record at fault.
#include "kicker/hardware/runner/cycle_recording.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "kicker/env/world/config_error.h"

namespace kicker {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("kicker_cycle_recording_" + name + "_" + std::to_string(std::random_device{}()));
  fs::remove_all(p);
  return p;
}

CycleRecord record_at(int i) {
  CycleRecord r;
  r.time = 0.02 * i;
  r.frame_time = i % 3 ? r.time - 0.01 : std::numeric_limits<double>::quiet_NaN();
  r.ball[0] = 0.001 * (i % 1000);  // on the table for any i
  r.ball[1] = -0.3;
  for (int k = 0; k < 4; ++k) {
    r.rods[k][0] = 0.01 * k;
    r.rods[k][1] = 0.1 * i;
    r.commands[k][0] = 0.02 * k;
    r.commands[k][2] = std::numeric_limits<double>::infinity();
  }
  r.flags = CycleRecord::kPlaying;
  return r;
}

std::string error_of(const fs::path& dir) {
  try {
    Recording::load(dir);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CycleRecording, EveryCycleComesBackWithItsPeriodLatencyAndConfigs) {
  const fs::path dir = fresh_dir("round_trip");
  {
    // small chunks, enough of them for a loop far faster than 50 Hz
    CycleRecorder rec(dir, 0.02, 0.04, /*chunk=*/7, /*chunks=*/200);
    for (int i = 0; i < 1000; ++i) rec.record(record_at(i));
    EXPECT_FALSE(fs::exists(dir / "cycles.bin"));  // written under .part until closed
    rec.close();
    EXPECT_EQ(rec.recorded() + rec.dropped(), 1000);
    EXPECT_EQ(rec.dropped(), 0);
  }
  const Recording r = Recording::load(dir);
  EXPECT_DOUBLE_EQ(r.period, 0.02);
  EXPECT_DOUBLE_EQ(r.camera_latency, 0.04);
  EXPECT_TRUE(r.configs.is_object());
  ASSERT_EQ(r.cycles.size(), 1000u);
  for (int i = 0; i < 1000; ++i) {
    const CycleRecord want = record_at(i), &got = r.cycles[static_cast<std::size_t>(i)];
    EXPECT_EQ(got.time, want.time);
    EXPECT_EQ(std::isnan(got.frame_time), std::isnan(want.frame_time));
    EXPECT_EQ(got.ball[0], want.ball[0]);
    EXPECT_EQ(got.rods[3][1], want.rods[3][1]);
    EXPECT_EQ(got.commands[2][0], want.commands[2][0]);
    EXPECT_TRUE(std::isinf(got.commands[1][2]));
  }
  EXPECT_EQ(r.truncated_bytes, 0u);
  fs::remove_all(dir);
}

TEST(CycleRecording, AWriterThatFallsBehindDropsRecordsAndCountsThem) {
  const fs::path dir = fresh_dir("behind");
  std::int64_t recorded = 0;
  {
    CycleRecorder rec(dir, 0.02, 0.02, /*chunk=*/2, /*chunks=*/2);
    for (int i = 0; i < 5000; ++i) rec.record(record_at(i));
    rec.close();
    EXPECT_EQ(rec.recorded() + rec.dropped(), 5000);
    recorded = rec.recorded();
  }
  // what was kept is whole and in order
  const Recording r = Recording::load(dir);
  EXPECT_EQ(static_cast<std::int64_t>(r.cycles.size()), recorded);
  fs::remove_all(dir);
}

TEST(CycleRecording, AnIncompleteLastRecordIsLeftOutAndCounted) {
  const fs::path dir = fresh_dir("truncated");
  {
    CycleRecorder rec(dir, 0.02, 0.02);
    for (int i = 0; i < 10; ++i) rec.record(record_at(i));
  }
  fs::resize_file(dir / "cycles.bin", fs::file_size(dir / "cycles.bin") - 100);
  const Recording r = Recording::load(dir);
  EXPECT_EQ(r.cycles.size(), 9u);
  EXPECT_EQ(r.truncated_bytes, sizeof(CycleRecord) - 100);
  fs::remove_all(dir);
}

TEST(CycleRecording, ADamagedRecordingIsRefusedNamingFileAndRecord) {
  const fs::path dir = fresh_dir("damaged");
  {
    CycleRecorder rec(dir, 0.02, 0.02);
    for (int i = 0; i < 10; ++i) rec.record(record_at(i));
    CycleRecord back = record_at(2);  // time runs backwards at record 10
    rec.record(back);
  }
  std::string msg = error_of(dir);
  EXPECT_NE(msg.find("cycles.bin: record 10"), std::string::npos) << msg;

  // a foreign file in place of cycles.bin
  { std::ofstream(dir / "cycles.bin", std::ios::trunc) << "not a recording at all"; }
  msg = error_of(dir);
  EXPECT_NE(msg.find("not a kicker cycle file"), std::string::npos) << msg;

  // no meta.json: not a recording
  fs::remove(dir / "meta.json");
  msg = error_of(dir);
  EXPECT_NE(msg.find("meta.json"), std::string::npos) << msg;
  EXPECT_NE(error_of(dir / "absent").find("cannot open"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CycleRecording, ABallFarOutsideTheTableIsRefused) {
  const fs::path dir = fresh_dir("outside");
  {
    CycleRecorder rec(dir, 0.02, 0.02);
    CycleRecord r = record_at(0);
    r.ball[0] = 55.0;
    rec.record(r);
  }
  const std::string msg = error_of(dir);
  EXPECT_NE(msg.find("record 0: the ball is outside the table"), std::string::npos) << msg;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kicker
