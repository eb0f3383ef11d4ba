// open_frame_source: the FrameSource that camera.json's source.kind names
// (device, video, images). The simulator's frames need the simulator:
// SimFrameSource (sim_frame_source.h), which this library does not link.
#pragma once

#include <memory>

#include "kicker/hardware/camera/camera_config.h"
#include "kicker/hardware/camera/frame_source.h"

namespace kicker {

// throws std::runtime_error when the source cannot be opened and
// std::invalid_argument for kind sim
std::unique_ptr<FrameSource> open_frame_source(const FrameSourceConfig& config);

}  // namespace kicker
