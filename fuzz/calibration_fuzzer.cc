// Fuzz target: the camera calibration file (hardware/camera/calibration.h,
// what `kicker calibrate` writes and `kicker run --calibration` reads). A
// file that loads is used as the runner uses it (pixels to table
// positions); a bad one must be a ConfigError naming the file.
#include <cstdint>

#include "fuzz_util.h"
#include "kicker/hardware/camera/calibration.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kicker::fuzz::write_input("fuzzed_calibration.json", data, size);
  kicker::fuzz::expect_clean(file.string(), [&] {
    const kicker::Calibration c = kicker::Calibration::load(file);
    (void)c.to_table(cv::Point2d(c.width / 2.0, c.height / 2.0));
    for (const kicker::MarkObservation& m : c.marks) (void)c.to_table(m.pixel);
  });
  return 0;
}
