// Calibrating the camera: the ball is laid on each mark of camera.json in
// turn (calibration.marks, between the rods) and the camera sees it there.
// A calibration run is a sequence of frames: first the empty table
// (detector.background.frames frames; none for a fixed background), then
// one frame per mark in the order of the marks. calibrate_main is the
// `kicker calibrate` command.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include "kicker/hardware/camera/calibration.h"
#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

// what the person at the table is asked before each step: "empty" before
// the background frames, then the mark's name; the default does nothing
// (recorded frames)
using CalibrationPrompt = std::function<void(const std::string& step, const CalibrationMark* mark)>;

// detects the ball on every mark and computes the homography; throws
// CalibrationError naming the mark whose frame is missing or shows no ball,
// and std::runtime_error when the source fails
Calibration calibrate_from_frames(FrameSource& frames, const CameraConfig& config,
                                  const CalibrationPrompt& prompt = {}, int settle_frames = 0);

// `kicker calibrate [--config FILE] [--frames PATH | --video FILE | --device DEV] [--out FILE]`:
// the arguments after the subcommand's name; prints the residuals, saves the
// calibration atomically; returns 0, 1 on a failed calibration, 2 on bad usage
int calibrate_main(int argc, char** argv, std::ostream& out, std::ostream& err);
int calibrate_main(int argc, char** argv);  // on std::cout, std::cerr

}  // namespace kicker
