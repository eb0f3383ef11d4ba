#include "kicker/hardware/camera/calibrate.h"

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "kicker/env/world/config_error.h"
#include "kicker/env/world/paths.h"
#include "kicker/hardware/camera/ball_detector.h"
#include "kicker/hardware/camera/image_sequence_source.h"
#include "kicker/hardware/camera/open_frame_source.h"
#include "kicker/hardware/camera/v4l2_source.h"
#include "kicker/hardware/camera/video_file_source.h"

namespace kicker {

namespace {

// the next frame, waiting out timeouts of a live source (up to `tries`)
Frame next_frame(FrameSource& frames, const std::string& step, int settle) {
  std::optional<Frame> f;
  for (int got = 0, tries = 0; got <= settle; ++tries) {
    if (tries > 100 + settle)
      throw CalibrationError("calibration: no frame from the camera for " + step);
    f = frames.next();
    if (f) ++got;
    else if (frames.ended()) throw CalibrationError("calibration: the frames end before " + step);
  }
  return *f;
}

}  // namespace

Calibration calibrate_from_frames(FrameSource& frames, const CameraConfig& config, const CalibrationPrompt& prompt,
                                  int settle_frames) {
  BallDetector detector(config.detector);
  int width = 0, height = 0;
  if (config.detector.background.mode == BackgroundMode::Fixed) {
    cv::Mat bg = cv::imread(config.detector.background.file.string(), cv::IMREAD_COLOR);
    if (bg.empty()) throw CalibrationError(config.detector.background.file.string() + ": cannot read the background image");
    detector.background().set_fixed(bg);
  } else {
    if (prompt) prompt("empty", nullptr);
    for (int i = 0; i < config.detector.background.frames; ++i) {
      Frame f = next_frame(frames, "the background (empty table) frames", i == 0 ? settle_frames : 0);
      detector.background().learn(f.image);
    }
  }
  std::vector<MarkObservation> seen;
  for (const CalibrationMark& mark : config.calibration.marks) {
    if (prompt) prompt(mark.name, &mark);
    const std::string step = "mark " + mark.name;
    Frame f = next_frame(frames, step, settle_frames);
    width = f.image.cols, height = f.image.rows;
    std::optional<BallDetection> d = detector.detect(f.image);
    if (!d) throw CalibrationError("calibration: " + step + ": no ball found in its frame " + std::to_string(f.index));
    if (d->candidates > 1)
      throw CalibrationError("calibration: " + step + ": " + std::to_string(d->candidates) +
                             " ball-like blobs in its frame; only the ball may differ from the empty table");
    seen.push_back({mark.name, mark.table, d->pixel});
  }
  return compute_calibration(seen, config.intrinsics, width, height, config.calibration.max_rms);
}

namespace {

constexpr const char* kUsage =
    "usage: kicker calibrate [--config FILE] [--frames PATH | --video FILE | --device DEV] [--out FILE]\n"
    "Computes the camera-to-table homography from the ball laid on each mark of\n"
    "calibration.marks in turn, and saves it (default: calibration.file of the config).\n"
    "  --config FILE   camera config (default configs/camera.json)\n"
    "  --frames PATH   recorded frames: a folder of PNGs or a pattern like dir/%04d.png;\n"
    "                  first the empty table (detector.background.frames frames), then one per mark\n"
    "  --video FILE    the same sequence as a video file\n"
    "  --device DEV    a live V4L2 camera: asks for each step on the terminal (Enter to go on)\n"
    "                  (default: the config's source)\n"
    "  --out FILE      where to write the calibration JSON\n";

}  // namespace

int calibrate_main(int argc, char** argv, std::ostream& out, std::ostream& err) {
  std::map<std::string, std::string> opt;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    std::string name = a.rfind("--", 0) == 0 ? a.substr(2) : "", value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (i + 1 < argc) {
      value = argv[++i];
    }
    if ((name != "config" && name != "frames" && name != "video" && name != "device" && name != "out") ||
        value.empty()) {
      err << "kicker calibrate: bad argument '" << a << "'\n" << kUsage;
      return 2;
    }
    opt[name] = value;
  }
  if (opt.count("frames") + opt.count("video") + opt.count("device") > 1) {
    err << "kicker calibrate: give one of --frames, --video, --device\n";
    return 2;
  }
  try {
    CameraConfig config = CameraConfig::load(data_path(opt.count("config") ? opt["config"] : "configs/camera.json"));
    std::unique_ptr<FrameSource> source;
    bool live = false;
    if (opt.count("frames")) {
      source = std::make_unique<ImageSequenceSource>(opt["frames"], config.source.fps);
    } else if (opt.count("video")) {
      source = std::make_unique<VideoFileSource>(opt["video"], config.source.fps);
    } else {
      FrameSourceConfig s = config.source;
      if (opt.count("device")) {
        s.kind = SourceKind::Device;
        s.device = opt["device"];
      }
      live = s.kind == SourceKind::Device;
      source = open_frame_source(s);
    }
    CalibrationPrompt prompt;
    if (live) {
      prompt = [&](const std::string& step, const CalibrationMark* mark) {
        if (mark) out << "lay the ball on mark " << step << " (" << mark->table.x << ", " << mark->table.y << ") m";
        else out << "clear the table (no ball, rods still)";
        out << " and press Enter" << std::endl;
        std::string line;
        std::getline(std::cin, line);
      };
    }
    // a live camera's buffered frames predate the prompt: let a few pass
    Calibration c = calibrate_from_frames(*source, config, prompt, live ? 5 : 0);
    std::filesystem::path file = opt.count("out") ? std::filesystem::path(opt["out"]) : config.calibration.file;
    c.save(file);
    for (const MarkObservation& m : c.marks) {
      Vec2 p = c.to_table(m.pixel);
      out << "mark " << m.name << ": pixel (" << m.pixel.x << ", " << m.pixel.y << ") -> (" << p.x << ", " << p.y
          << ") m, error " << std::hypot(p.x - m.table.x, p.y - m.table.y) * 1000 << " mm\n";
    }
    out << "rms " << c.rms * 1000 << " mm, max " << c.max_error * 1000 << " mm over " << c.marks.size()
        << " marks; wrote " << file.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "kicker calibrate: " << e.what() << "\n";
    return 1;
  }
}

int calibrate_main(int argc, char** argv) { return calibrate_main(argc, argv, std::cout, std::cerr); }

}  // namespace kicker
